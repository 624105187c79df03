#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/spaces/hybrid_space.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// The hybrid's errors on @p tria, and in @p held the number of
  /// coefficients this rank holds, in @p relevant those of its own cells.
  Physics::SolveResults
  solve(const dealii::Triangulation<2> &tria,
        const MPI_Comm                  comm,
        const bool                      vci,
        const unsigned int              degree,
        unsigned int                   &held,
        unsigned int                   &relevant)
  {
    const test_support::SinCosPlusXY       exact;
    const test_support::SinCosPlusXYSource source;
    Spaces::HybridSettings                 hybrid;
    hybrid.degree = degree;
    const Spaces::HybridSpace<2> space(tria, {0}, hybrid);
    Physics::DiffusionData<2>    data;
    data.source        = &source;
    data.dirichlet     = &exact;
    data.exact         = &exact;
    data.dirichlet_ids = {0};
    Physics::DiffusionSettings settings;
    settings.solver.type      = "direct";
    settings.vci              = vci;
    settings.mpi_communicator = comm;
    Physics::DiffusionProblem<2> problem(tria, space, data, settings);
    const auto                   results = problem.run();
    held = problem.solution().trilinos_vector().MyLength();
    std::set<dealii::types::global_dof_index>    dofs;
    std::vector<dealii::types::global_dof_index> cell_dofs;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          space.get_dof_indices(cell, cell_dofs);
          dofs.insert(cell_dofs.begin(), cell_dofs.end());
        }
    relevant = dofs.size();
    EXPECT_EQ(problem.solution().size(), space.n_dofs());
    return results;
  }
} // namespace

// On any number of ranks (ctest runs this on one, and mpi.distributed.
// solution_per_rank on three): on a distributed mesh a rank holds the
// coefficients of the DoFs of its own cells and no others (owned and
// ghost), which is all that the error integral, the VTU output and the
// probes read, and its errors are the serial run's. Without VCI, with
// linear VCI, and with the quadratic VCI of degree 2, whose monomials the
// ranks must centre alike.
TEST(DistributedSolution, EachRankHoldsTheCoefficientsOfItsOwnCells)
{
  const MPI_Comm                                  comm = MPI_COMM_WORLD;
  dealii::Triangulation<2>                        serial;
  dealii::parallel::distributed::Triangulation<2> mesh(comm);
  test_support::distorted_square_twins(3, 3, serial, mesh);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);

  for (const auto &[vci, degree] : std::vector<std::pair<bool, unsigned int>>{
         {false, 1}, {true, 1}, {true, 2}})
    {
      unsigned int held = 0, relevant = 0, serial_held = 0, serial_relevant = 0;
      const auto   reference =
        solve(serial, MPI_COMM_SELF, vci, degree, serial_held, serial_relevant);
      const auto results = solve(mesh, comm, vci, degree, held, relevant);
      EXPECT_EQ(serial_held, reference.n_dofs);
      EXPECT_EQ(held, relevant) << "VCI " << vci;
      if (n_ranks > 1)
        {
          EXPECT_LT(held, results.n_dofs) << "VCI " << vci;
        }
      EXPECT_NEAR(results.l2, reference.l2, 1e-10 * reference.l2);
      EXPECT_NEAR(results.h1, reference.h1, 1e-10 * reference.h1);
      EXPECT_NEAR(results.boundary_max,
                  reference.boundary_max,
                  1e-10 * reference.boundary_max + 1e-14);
    }
}
