#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/linear_algebra/local_constraints.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/wave_problem.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>
#include <meshblend/time/critical_time_step.h>
#include <meshblend/time/leap_frog.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// The DoFs of this rank's own cells.
  template <int dim>
  unsigned int
  n_dofs_of_own_cells(const dealii::Triangulation<dim>      &tria,
                      const Spaces::ApproximationSpace<dim> &space)
  {
    std::set<dealii::types::global_dof_index>    dofs;
    std::vector<dealii::types::global_dof_index> cell_dofs;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          space.get_dof_indices(cell, cell_dofs);
          dofs.insert(cell_dofs.begin(), cell_dofs.end());
        }
    return dofs.size();
  }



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
    held     = problem.solution().trilinos_vector().MyLength();
    relevant = n_dofs_of_own_cells(tria, space);
    EXPECT_EQ(problem.solution().size(), space.n_dofs());
    return results;
  }



  /// What a wave run on @p tria gives: the projection's error, the
  /// critical step, and after 100 steps of @p dt (none for dt = 0) the
  /// energy, the L2 error against the initial displacement and the
  /// distance moved from the initial state (in the mass norm).
  struct WaveOutcome
  {
    double projection_error = 0, lambda_max = 0, early_lambda_max = 0,
           energy = 0, distance = 0, moved = 0;
  };

  WaveOutcome
  run_wave(const dealii::Triangulation<2> &tria,
           const MPI_Comm                  comm,
           const Physics::MassMatrix       mass,
           const double                    dt)
  {
    const test_support::SinCosPlusXY exact;
    Spaces::HybridSettings           hybrid;
    const Spaces::HybridSpace<2>     space(tria, {0}, hybrid);
    Physics::WaveData<2>             data;
    data.fixed_ids = {0};
    Physics::WaveSettings settings;
    settings.mass             = mass;
    settings.mpi_communicator = comm;
    const Physics::WaveProblem<2> wave(tria, space, data, settings);

    WaveOutcome       outcome;
    Time::StateVector u, v;
    wave.initialize_vector(v);
    wave.project(exact, u);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    // A rank's states hold its own DoFs, every DoF once over the ranks;
    // the readers' copy adds the ghosts of its own cells and no others.
    EXPECT_EQ(dealii::Utilities::MPI::sum(u.locally_owned_size(), comm),
              u.size());
    if (n_ranks > 1)
      {
        EXPECT_LT(u.locally_owned_size(), u.size());
      }
    EXPECT_EQ(wave.ghosted(u).trilinos_vector().MyLength(),
              static_cast<int>(n_ranks > 1 ? n_dofs_of_own_cells(tria, space)
                                           : space.n_dofs()));
    outcome.projection_error = wave.l2_error(u, exact);
    outcome.lambda_max       = Time::critical_time_step(wave).lambda_max;
    // Stopped after a few iterations, far from converged: the estimate then
    // depends on the start vector as much as on the system.
    outcome.early_lambda_max = Time::critical_time_step(wave, 0, 4).lambda_max;

    if (dt == 0)
      return outcome;
    const Time::StateVector u0 = u;
    Time::LeapFrogSettings  steps;
    steps.time_step = dt;
    steps.end_time  = 100 * dt;
    Time::LeapFrog(wave, steps)
      .run(u, v, [&](const Time::EnergyRecord &r, const auto &, const auto &) {
        outcome.energy = r.total();
        return true;
      });
    outcome.distance        = wave.l2_error(u, exact);
    Time::StateVector moved = u;
    moved -= u0;
    outcome.moved = std::sqrt(wave.mass_product(moved, moved));
    return outcome;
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



// The wave equation on a distributed mesh: each rank's states hold its own
// DoFs (the time loop and the critical step's Lanczos vectors never hold a
// vector of global length), and the projection, the critical step and 100
// leap-frog steps give what one process gives, with the consistent and
// the lumped mass. The DoF numberings differ, so the sums' round-off does:
// 1e-10 relative is far above it (these systems are small), for the
// critical step too: its Lanczos start vector is drawn per DoF from where
// the DoF sits, not from its number, so both runs start from the same
// function and stop at the same iterate (even one stopped after four
// iterations, far from converged, agrees). The steps use the serial run's
// dt on both.
TEST(DistributedSolution, WaveStatesHoldTheRanksOwnDoFs)
{
  const MPI_Comm                                  comm = MPI_COMM_WORLD;
  dealii::Triangulation<2>                        serial;
  dealii::parallel::distributed::Triangulation<2> mesh(comm);
  test_support::distorted_square_twins(3, 3, serial, mesh);
  for (const auto mass :
       {Physics::MassMatrix::consistent, Physics::MassMatrix::lumped})
    {
      const auto   probe     = run_wave(serial, MPI_COMM_SELF, mass, 0);
      const double dt        = 0.5 * 2 / std::sqrt(probe.lambda_max);
      const auto   reference = run_wave(serial, MPI_COMM_SELF, mass, dt);
      const auto   results   = run_wave(mesh, comm, mass, dt);
      EXPECT_NEAR(results.projection_error,
                  reference.projection_error,
                  1e-10 * reference.projection_error);
      EXPECT_NEAR(results.lambda_max,
                  reference.lambda_max,
                  1e-10 * reference.lambda_max);
      EXPECT_NEAR(results.early_lambda_max,
                  reference.early_lambda_max,
                  1e-10 * reference.early_lambda_max);
      EXPECT_LT(reference.early_lambda_max, 0.999 * reference.lambda_max);
      EXPECT_NEAR(results.energy, reference.energy, 1e-10 * reference.energy);
      EXPECT_NEAR(results.distance,
                  reference.distance,
                  1e-10 * reference.distance);
      EXPECT_NEAR(results.moved, reference.moved, 1e-10 * reference.moved);
      // The state has moved: the comparison after the steps is not the
      // projection's again.
      EXPECT_GT(reference.moved, 1e-2 * reference.distance);
    }
}



// On a distributed mesh the constraints store the lines of the DoFs of the
// rank's own cells only (not an array as long as the largest boundary DoF
// number), and they hold every boundary line of those DoFs that
// constraints without local lines get on the same mesh, with the same
// values: FEM (deal.II's interpolation skips the lines it cannot store)
// and the hybrid (which adds its own).
TEST(DistributedSolution, ConstraintsStoreTheLinesOfTheRanksOwnCells)
{
  const MPI_Comm                                  comm = MPI_COMM_WORLD;
  dealii::Triangulation<2>                        serial;
  dealii::parallel::distributed::Triangulation<2> mesh(comm);
  test_support::distorted_square_twins(3, 3, serial, mesh);
  const test_support::SinCosPlusXY g;
  const Spaces::FESpace<2>         fem(mesh, 1);
  const Spaces::HybridSpace<2>     hybrid(mesh, {0}, Spaces::HybridSettings());
  const LinearAlgebra::CellPartition partition(mesh, comm);
  for (const Spaces::ApproximationSpace<2> *space :
       {static_cast<const Spaces::ApproximationSpace<2> *>(&fem),
        static_cast<const Spaces::ApproximationSpace<2> *>(&hybrid)})
    {
      dealii::AffineConstraints<double> every_line, local;
      space->make_dirichlet_constraints({0}, g, every_line);
      every_line.close();
      LinearAlgebra::prepare_constraints(mesh, *space, partition, 1, local);
      space->make_dirichlet_constraints({0}, g, local);
      local.close();

      const auto own = n_dofs_of_own_cells(mesh, *space);
      EXPECT_EQ(local.get_local_lines().n_elements(), own) << space->name();
      std::set<dealii::types::global_dof_index>    expected;
      std::vector<dealii::types::global_dof_index> dofs;
      for (const auto &cell : mesh.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            space->get_dof_indices(cell, dofs);
            for (const auto i : dofs)
              if (every_line.is_constrained(i))
                expected.insert(i);
          }
      EXPECT_GT(expected.size(), 0u) << space->name();
      EXPECT_EQ(local.n_constraints(), expected.size()) << space->name();
      for (const auto i : expected)
        {
          ASSERT_TRUE(local.is_constrained(i)) << space->name() << " " << i;
          EXPECT_EQ(local.get_inhomogeneity(i),
                    every_line.get_inhomogeneity(i));
        }
    }
}
