#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/linear_algebra/partition_by_cost.h>
#include <meshblend/spaces/hybrid_space.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

using namespace meshblend;

namespace
{
  unsigned long long
  largest(const std::vector<unsigned long long> &costs)
  {
    return *std::max_element(costs.begin(), costs.end());
  }

  unsigned long long
  total(const std::vector<unsigned long long> &costs)
  {
    return std::accumulate(costs.begin(), costs.end(), 0ull);
  }
} // namespace

// On three ranks (mpi.distributed.partition_by_cost; on one, as unit.*,
// it checks that a serial mesh and its space are left alone): a hybrid whose FE
// band runs along one side of a rectangle, so that p4est's partition by cell
// count gives the ranks on that side the cheap cells. After partition_by_cost()
// the largest rank's cost is within two cell families' cost of the mean
// (p4est cuts its space-filling curve at the weighted quantiles, each cut
// moved to a boundary between families of sibling cells, which deal.II
// keeps together: 4 cells in 2D), the space built again has the serial
// hybrid's zones and DoFs, and the partition by cell count was above that
// bound, so the check can fail.
TEST(PartitionByCost, P4estBalancesTheHybridsCostOverTheRanks)
{
  const MPI_Comm     comm    = MPI_COMM_WORLD;
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  dealii::Triangulation<2> coarse;
  dealii::GridGenerator::subdivided_hyper_rectangle(
    coarse, {6, 2}, dealii::Point<2>(0, 0), dealii::Point<2>(3, 1), true);
  dealii::GridTools::distort_random(0.2, coarse, true, 3);
  dealii::Triangulation<2> serial;
  serial.copy_triangulation(coarse);
  serial.refine_global(4);
  auto mesh = LinearAlgebra::make_triangulation<2>(
    comm, LinearAlgebra::ParallelMesh::distributed);
  mesh->copy_triangulation(coarse);
  mesh->refine_global(4);
  // The program's distributed mesh repartitions when asked (by cell count
  // here, as SceneMesh::refine does after each refinement).
  if (auto *distributed =
        dynamic_cast<dealii::parallel::distributed::Triangulation<2> *>(
          mesh.get()))
    distributed->repartition();

  Spaces::HybridSettings settings;
  settings.n_fe_layers = 6;
  // Boundary 0 is the side x = 0 (colorized rectangle).
  const auto make_space = [&]() {
    return std::unique_ptr<Spaces::ApproximationSpace<2>>(
      std::make_unique<Spaces::HybridSpace<2>>(
        *mesh, std::set<dealii::types::boundary_id>{0}, settings));
  };
  const Spaces::HybridSpace<2> reference(serial, {0}, settings);
  auto                         space = make_space();
  const auto by_cell_count = LinearAlgebra::cost_per_rank(*mesh, *space);

  const auto *before = space.get();
  LinearAlgebra::partition_by_cost<2>(*mesh, space, make_space);
  const auto by_cost = LinearAlgebra::cost_per_rank(*mesh, *space);
  if (n_ranks == 1)
    {
      // A serial mesh: nothing to balance, the space is kept.
      EXPECT_TRUE(by_cost.empty());
      EXPECT_EQ(space.get(), before);
      return;
    }
  ASSERT_EQ(by_cost.size(), n_ranks);
  EXPECT_EQ(total(by_cost), total(by_cell_count));
  EXPECT_EQ(space->n_dofs(), reference.n_dofs());
  EXPECT_EQ(dynamic_cast<const Spaces::HybridSpace<2> &>(*space).zone_counts(),
            reference.zone_counts());

  unsigned int most = 0;
  for (const auto &cell : serial.active_cell_iterators())
    most = std::max(most, LinearAlgebra::cell_cost(reference, cell));
  const double mean = double(total(by_cost)) / n_ranks;
  const double bound =
    mean + 2. * dealii::GeometryInfo<2>::max_children_per_cell * most;
  EXPECT_LE(largest(by_cost), bound)
    << "largest rank cost " << largest(by_cost) << ", mean " << mean;
  EXPECT_GT(largest(by_cell_count), bound)
    << "the partition by cell count is already balanced: the test would "
       "not see a missing weight";
  if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    std::cout << "largest rank cost / mean: by cell count "
              << largest(by_cell_count) / mean << ", by cost "
              << largest(by_cost) / mean << '\n';
}
