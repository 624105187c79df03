#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/spaces/distributed_particles.h>
#include <meshblend/spaces/vertex_particles.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <tuple>
#include <vector>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  bool
  meets(const dealii::BoundingBox<2> &a, const dealii::BoundingBox<2> &b)
  {
    for (unsigned int d = 0; d < 2; ++d)
      if (a.lower_bound(d) > b.upper_bound(d) ||
          a.upper_bound(d) < b.lower_bound(d))
        return false;
    return true;
  }
} // namespace

// On any number of ranks (ctest runs this on one, and mpi.distributed.
// particles on three): the own particles of all ranks are the serial
// vertex particles, with the same supports and volumes and the indices
// 0 ... N-1 once each, and a rank holds every particle whose support meets
// one of its own cells, so its cells' shape functions are the serial ones.
// Unperturbed, and perturbed by 0.3 of the spacing with the draws by
// position: each rank moves its own particles as the serial cloud moves
// them. With Particles/Refinement 1 the particles are those of the mesh
// refined once more: the serial path refines a copy, each rank refines its
// part of the distributed mesh (Spaces::refined_copy).
class DistributedParticlesPerturbed
    : public ::testing::TestWithParam<std::tuple<double, unsigned int>>
{};

TEST_P(DistributedParticlesPerturbed,
       OwnParticlesAreTheSerialOnesAndGhostsCoverEveryCell)
{
  using Mesh = dealii::parallel::distributed::Triangulation<2>;
  const MPI_Comm           comm = MPI_COMM_WORLD;
  dealii::Triangulation<2> serial;
  Mesh                     mesh(comm,
            dealii::Triangulation<2>::none,
            Mesh::no_automatic_repartitioning);
  test_support::distorted_square_twins(4, 3, serial, mesh);
  mesh.repartition();

  const double             dilation     = 2.5;
  const double             perturbation = std::get<0>(GetParam());
  const unsigned int       refinement   = std::get<1>(GetParam());
  const unsigned int       seed         = 7;
  dealii::Triangulation<2> serial_particles;
  serial_particles.copy_triangulation(serial);
  serial_particles.refine_global(refinement);
  const auto reference =
    Spaces::vertex_particles(serial_particles,
                             dilation,
                             perturbation,
                             seed,
                             {},
                             false,
                             Spaces::PerturbationDraws::position);
  const auto refined =
    refinement > 0 ? Spaces::refined_copy(mesh, refinement) : nullptr;
  const auto held =
    Spaces::distributed_vertex_particles(refined ? *refined : mesh,
                                         dilation,
                                         false,
                                         comm,
                                         {},
                                         perturbation,
                                         seed,
                                         &mesh);
  if (perturbation > 0)
    {
      // The perturbation moved the interior particles off the vertices.
      unsigned int moved = 0;
      for (unsigned int j = 0; j < reference.size(); ++j)
        moved += std::none_of(serial_particles.get_vertices().begin(),
                              serial_particles.get_vertices().end(),
                              [&](const auto &v) {
                                return v == reference.position(j);
                              });
      EXPECT_GT(moved, reference.size() / 2);
    }
  ASSERT_EQ(held.n_global, reference.size());
  ASSERT_EQ(held.global_index.size(), held.cloud.size());
  std::map<std::array<double, 2>, unsigned int> serial_index;
  for (unsigned int j = 0; j < reference.size(); ++j)
    serial_index[{{reference.position(j)[0], reference.position(j)[1]}}] = j;

  // Every held particle (own or ghost) is a serial one, with its support
  // and (to the round-off of a sum in another order) its volume.
  for (unsigned int j = 0; j < held.cloud.size(); ++j)
    {
      const auto &x  = held.cloud.position(j);
      const auto  it = serial_index.find({{x[0], x[1]}});
      ASSERT_NE(it, serial_index.end()) << "particle at " << x;
      EXPECT_EQ(held.cloud.radii(j), reference.radii(it->second));
      EXPECT_NEAR(held.cloud.volume(j),
                  reference.volume(it->second),
                  1e-14 * reference.volume(it->second));
    }

  // The own particles of all ranks: each serial particle once, indices
  // 0 ... N-1 once each.
  std::vector<double> own;
  for (unsigned int j = 0; j < held.n_owned; ++j)
    {
      own.push_back(held.global_index[j]);
      own.push_back(held.cloud.position(j)[0]);
      own.push_back(held.cloud.position(j)[1]);
      EXPECT_TRUE(held.owned.is_element(held.global_index[j]));
    }
  std::vector<unsigned int> index_seen(reference.size(), 0),
    particle_seen(reference.size(), 0);
  for (const auto &part : dealii::Utilities::MPI::all_gather(comm, own))
    for (unsigned int k = 0; k + 3 <= part.size(); k += 3)
      {
        ++index_seen.at(static_cast<unsigned int>(part[k]));
        ++particle_seen.at(serial_index.at({{part[k + 1], part[k + 2]}}));
      }
  for (unsigned int j = 0; j < reference.size(); ++j)
    {
      EXPECT_EQ(index_seen[j], 1u) << "index " << j;
      EXPECT_EQ(particle_seen[j], 1u) << "particle " << reference.position(j);
    }

  // Each own cell meets the same particles as in the serial cloud.
  for (const auto &cell : mesh.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        const auto   box      = Spaces::particle_query_box<2>(cell);
        unsigned int n_serial = 0;
        unsigned int n_held   = 0;
        for (unsigned int j = 0; j < reference.size(); ++j)
          n_serial += meets(reference.support_box(j), box);
        for (unsigned int j = 0; j < held.cloud.size(); ++j)
          n_held += meets(held.cloud.support_box(j), box);
        EXPECT_EQ(n_held, n_serial) << "cell " << cell->id().to_string();
      }
}

INSTANTIATE_TEST_SUITE_P(DistributedParticles,
                         DistributedParticlesPerturbed,
                         ::testing::Combine(::testing::Values(0., 0.3),
                                            ::testing::Values(0u, 1u)));

// A mesh that repartitions by itself on refinement (p4est's default) moves
// the refined copy's cells to other ranks when its own partition was
// weighted: the copy is refused on every rank, not used with zones it
// cannot see. (On one rank there is nothing to move.)
TEST(DistributedParticlesRefinedCopy, RefusesAnotherPartition)
{
  const MPI_Comm comm = MPI_COMM_WORLD;
  if (dealii::Utilities::MPI::n_mpi_processes(comm) == 1)
    GTEST_SKIP() << "one rank: every partition is the same";
  dealii::Triangulation<2>                        serial;
  dealii::parallel::distributed::Triangulation<2> mesh(comm);
  test_support::distorted_square_twins(4, 3, serial, mesh);
  {
    const boost::signals2::scoped_connection weights =
      mesh.signals.weight.connect([](const auto &cell, const auto) {
        return cell->center()[0] < 0.3 ? 50u : 1u;
      });
    mesh.repartition();
  }
  EXPECT_THROW(Spaces::refined_copy(mesh, 1), dealii::ExceptionBase);
}
