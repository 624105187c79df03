#include <deal.II/base/quadrature_lib.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/linear_algebra/checkerboard_quotient.h>
#include <meshblend/physics/steady_problem.h>
#include <meshblend/spaces/checkerboard.h>

#include <exception>
#include <iostream>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    SteadyProblem<dim>::SteadyProblem(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const SteadySettings                  &settings,
      const unsigned int                     n_components)
        : triangulation(triangulation)
        , space(space)
        , settings(settings)
        , n_components(n_components)
        , n_q_cell(
            settings.quadrature_points > 0 ? settings.quadrature_points
            : settings.vci
              ? quadrature_points_with_vci(space.default_quadrature_points(),
                                           space.degree())
              : space.default_quadrature_points())
        , partition(triangulation, settings.mpi_communicator)
    {}



    template <int dim>
    void
    SteadyProblem<dim>::set_up_and_assemble(dealii::TimerOutput &timer)
    {
      {
        dealii::TimerOutput::Scope t(timer, "setup");
        integration.initialize(triangulation,
                               space,
                               settings.integration,
                               n_q_cell);
        setup_system();
      }
      if (settings.vci)
        {
          dealii::TimerOutput::Scope t(timer, "vci");
          integration.keep_shape_data(settings.kept_shape_data_bytes);
          vci.initialize(triangulation,
                         space,
                         n_q_cell,
                         std::clamp(space.degree(), 1u, 2u),
                         &partition,
                         &integration,
                         settings.threads);
        }
      dealii::TimerOutput::Scope t(timer, "assembly");
      assemble_system();
      // The solve needs the memory more.
      integration.release_shape_data();
    }



    template <int dim>
    void
    SteadyProblem<dim>::solve()
    {
      dealii::TrilinosWrappers::MPI::Vector x(system_rhs);
      x                 = 0;
      auto solver       = settings.solver_for(system_matrix.m());
      solver.components = n_components;
      solver.dimension  = dim;
      results.solver    = LinearAlgebra::solve(
        system_matrix, x, system_rhs, solver, outer_iteration());
      constraints.distribute(x);
      solution_vector.reinit(owned_dofs, read_dofs(), partition.comm());
      solution_vector = x;
    }



    template <int dim>
    void
    SteadyProblem<dim>::measure_checkerboard()
    {
      // Not measured on a distributed mesh, which every rank knows alike:
      // the quotient is collective.
      if (Base::is_distributed(triangulation))
        return;
      // The pattern on every component of each scalar DoF; 0 on the
      // constrained rows (their unit diagonal says nothing of the
      // functions), on rows beyond the space's (multipliers) and, where
      // there are particles, on the FE rows: the checkerboard is FE_Q's
      // highest mode, and a hybrid's band would hide its particles' lack.
      const dealii::types::global_dof_index n_scalar = space.n_dofs();
      const bool particles_only = space.n_fe_dofs() < n_scalar;
      const auto measured       = [&](const dealii::types::global_dof_index i) {
        return i < n_components * n_scalar && !constraints.is_constrained(i) &&
               !(particles_only && space.is_fe_dof(i / n_components));
      };
      dealii::IndexSet scalars(n_scalar);
      for (const auto i : owned_dofs)
        if (i < n_components * n_scalar)
          scalars.add_index(i / n_components);
      scalars.compress();
      // A rank that owns no DoF takes part with an empty pattern.
      const auto signs =
        Spaces::checkerboard_signs(triangulation, space, scalars);
      dealii::TrilinosWrappers::MPI::Vector pattern(system_rhs);
      pattern = 0;
      for (const auto i : owned_dofs)
        if (measured(i))
          pattern(i) = signs[scalars.index_within_set(i / n_components)];
      pattern.compress(dealii::VectorOperation::insert);
      results.solver.checkerboard_quotient =
        LinearAlgebra::checkerboard_quotient(system_matrix, pattern);
    }



    template <int dim>
    dealii::IndexSet
    SteadyProblem<dim>::read_dofs() const
    {
      if (Base::is_distributed(triangulation))
        return dof_distribution.relevant();
      return dealii::complete_index_set(dof_distribution.owned().size());
    }



    template <int dim>
    PointCouplings<dim> &
    SteadyProblem<dim>::point_couplings()
    {
      const bool applies = couplings_by_points && !settings.vci;
      if (!couplings || couplings_apply != applies)
        couplings = std::make_unique<PointCouplings<dim>>(space,
                                                          integration,
                                                          n_components,
                                                          applies);
      couplings_apply = applies;
      return *couplings;
    }



    template <int dim>
    ErrorNorms
    SteadyProblem<dim>::integrate_errors(const ErrorIntegrand<dim> &integrand)
    {
      const auto norms =
        Physics::integrate_errors(triangulation,
                                  space,
                                  partition,
                                  settings.threads,
                                  n_components,
                                  solution_vector,
                                  dealii::QGauss<dim>(n_q_cell + 2),
                                  dealii::QGauss<dim - 1>(8),
                                  integrand);
      norms.store_in(results);
      return norms;
    }



    template <int dim>
    void
    SteadyProblem<dim>::timed(
      const std::function<void(dealii::TimerOutput &)> &phases)
    {
      // An exception must not leave through the timer: deal.II's
      // TimerOutput then prints a banner about skipped MPI synchronisation
      // before the program's own message. Keep it, let the timer go, and
      // rethrow.
      std::exception_ptr failure;
      {
        dealii::TimerOutput timer(MPI_COMM_WORLD,
                                  std::cout,
                                  dealii::TimerOutput::never,
                                  dealii::TimerOutput::wall_times);
        try
          {
            phases(timer);
            record_seconds(timer, space.phase_seconds(), results);
          }
        catch (...)
          {
            failure = std::current_exception();
          }
      }
      if (failure)
        std::rethrow_exception(failure);
    }



    template <int dim>
    SolveResults
    SteadyProblem<dim>::assemble_only()
    {
      timed([this](dealii::TimerOutput &timer) { set_up_and_assemble(timer); });
      return results;
    }



    template <int dim>
    SolveResults
    SteadyProblem<dim>::run()
    {
      timed([this](dealii::TimerOutput &timer) {
        set_up_and_assemble(timer);
        {
          dealii::TimerOutput::Scope t(timer, "solve");
          solve();
        }
        {
          dealii::TimerOutput::Scope t(timer, "diagnostics");
          measure_checkerboard();
        }
        dealii::TimerOutput::Scope t(timer, "errors");
        compute_errors();
      });
      return results;
    }



    template class SteadyProblem<1>;
    template class SteadyProblem<2>;
    template class SteadyProblem<3>;
  } // namespace Physics
} // namespace meshblend
