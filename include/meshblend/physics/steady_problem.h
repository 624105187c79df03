#ifndef meshblend_physics_steady_problem_h
#define meshblend_physics_steady_problem_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/base/cell_loop.h>
#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/memory.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/linear_algebra/local_to_global.h>
#include <meshblend/physics/cell_integration.h>
#include <meshblend/physics/error_integrator.h>
#include <meshblend/physics/local_systems.h>
#include <meshblend/physics/point_couplings.h>
#include <meshblend/physics/solve_results.h>
#include <meshblend/physics/steady_settings.h>
#include <meshblend/physics/variationally_consistent_integration.h>
#include <meshblend/spaces/approximation_space.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * What every steady problem on an approximation space shares, in the
     * order of deal.II's step-6: the quadrature choice, the constraints, the
     * DoF distribution and the matrix, the VCI corrections, the solve (with
     * the solver the settings choose), and run(), which times the phases
     * setup, vci, assembly, solve and errors in the same way for every
     * equation. An equation derives from it and supplies setup_system()
     * (its constraints and cell systems, then distribute_dofs()),
     * assemble_system() and compute_errors().
     */
    template <int dim>
    class SteadyProblem
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      virtual ~SteadyProblem() = default;

      /// Sets up, assembles, solves and (with an exact solution) measures.
      SolveResults
      run();

      /**
       * Sets up and assembles (with VCI where asked) but does not solve:
       * the assembly benchmark's and the stiffness spectrum's entry point.
       */
      SolveResults
      assemble_only();

      /// The assembled matrix (after run() or assemble_only()).
      const dealii::TrilinosWrappers::SparseMatrix &
      matrix() const
      {
        return system_matrix;
      }

      /**
       * The coefficient vector (FE DoF values or particle parameters;
       * vector problems interleave the components, [n_components * i + c]),
       * ghosted: a rank reads the DoFs of its own cells (all of them in
       * serial and on a shared mesh, where rank 0 writes every particle
       * and a probe may lie anywhere; on a distributed mesh only those, so
       * that no rank holds the whole vector).
       */
      const dealii::TrilinosWrappers::MPI::Vector &
      solution() const
      {
        return solution_vector;
      }

    protected:
      /// @p n_components unknowns per scalar DoF of @p space.
      SteadyProblem(const dealii::Triangulation<dim>      &triangulation,
                    const Spaces::ApproximationSpace<dim> &space,
                    const SteadySettings                  &settings,
                    unsigned int                           n_components);

      virtual void
      setup_system() = 0;
      virtual void
      assemble_system() = 0;
      virtual void
      compute_errors() = 0;

      /// Runs @p phases with a phase timer, then records the seconds of
      /// each in the results; an exception reaches the caller cleanly.
      void
      timed(const std::function<void(dealii::TimerOutput &)> &phases);

      /// setup_system(), the VCI corrections if asked, assemble_system(),
      /// each timed in @p timer.
      void
      set_up_and_assemble(dealii::TimerOutput &timer);

      /**
       * With the constraints made: the rows of each rank (those of the DoFs
       * in its cells, n_components per scalar DoF, and @p n_rows minus
       * those after them, homed at the cells @p extra_homes), the sparsity
       * from @p cell_systems (see LinearAlgebra::DofDistribution), the
       * matrix, the vectors and the sizes in the results.
       */
      template <typename CellSystems>
      void
      distribute_dofs(dealii::types::global_dof_index  n_rows,
                      const std::vector<unsigned int> &extra_homes,
                      const CellSystems               &cell_systems);

      /**
       * The sparsity of the cell systems from the assembly rule's points
       * (PointCouplings): not with VCI, whose gradient corrections live on
       * the whole cell, nor where a problem couples whole cells
       * (couplings_by_points false, read at each call). Call it after
       * the integration scheme is set up.
       */
      PointCouplings<dim> &
      point_couplings();

      /**
       * The assembly loop of every steady problem: @p worker(cell, scratch,
       * systems) fills the local systems of one of this rank's cells; they
       * are added to the matrix and right side, with the constraints, in
       * cell order (whatever the number of threads). Then the matrix is
       * compressed and the space's moment-matrix quality recorded.
       */
      template <typename Scratch, typename Worker>
      void
      assemble_cells(const Worker &worker, const Scratch &scratch);

      /**
       * The error integral of @p integrand against the solution, at
       * n_q_cell + 2 Gauss points per direction in the cells (more than
       * assembly, so that the error of the quadrature stays below the
       * error measured: within 0.1 % of a rule four points finer, unit
       * test ErrorQuadrature) and 8 on the faces (the same points for every
       * method, so that boundary errors compare point by point); the norms
       * are stored in the results.
       */
      ErrorNorms
      integrate_errors(const ErrorIntegrand<dim> &integrand);

      /// Solves with the solver the settings choose for this matrix,
      /// distributes the constraints and gives every rank the coefficients
      /// it reads (see solution()).
      void
      solve();

      /// An outer iteration around the solves with the assembled matrix
      /// (the augmented Lagrangian's pressure updates); none by default.
      virtual LinearAlgebra::NextRightHandSide
      outer_iteration()
      {
        return {};
      }

      /// The solver diagnostic of the matrix after the solve:
      /// results.solver.checkerboard_quotient (not on a distributed mesh).
      void
      measure_checkerboard();

      /// The DoFs whose coefficients this rank reads (see solution()).
      dealii::IndexSet
      read_dofs() const;

      const dealii::Triangulation<dim>       &triangulation;
      const Spaces::ApproximationSpace<dim>  &space;
      SteadySettings                          settings;
      const unsigned int                      n_components;
      unsigned int                            n_q_cell;
      dealii::AffineConstraints<double>       constraints;
      dealii::TrilinosWrappers::SparseMatrix  system_matrix;
      dealii::TrilinosWrappers::MPI::Vector   system_rhs;
      dealii::TrilinosWrappers::MPI::Vector   solution_vector;
      VariationallyConsistentIntegration<dim> vci;
      /// The points of each cell in assembly (Gauss, nodal, stress points
      /// or smoothed domains), set up with the system.
      CellIntegration<dim> integration;
      /// This rank's cells, and the matrix rows it owns.
      LinearAlgebra::CellPartition   partition;
      LinearAlgebra::DofDistribution dof_distribution;
      dealii::IndexSet               owned_dofs;
      SolveResults                   results;
      /// Whether the local systems couple only functions that share a
      /// point (see point_couplings()); a term that couples a whole cell
      /// (a projection) sets it false.
      bool couplings_by_points = true;

    private:
      std::unique_ptr<PointCouplings<dim>> couplings;
      /// Whether @p couplings was made to apply (rebuilt when that changes).
      bool couplings_apply = false;
    };



    template <int dim>
    template <typename CellSystems>
    void
    SteadyProblem<dim>::distribute_dofs(
      const dealii::types::global_dof_index n_rows,
      const std::vector<unsigned int>      &extra_homes,
      const CellSystems                    &cell_systems)
    {
      // On several ranks: rows by the rank of each DoF's cell, sparsity
      // from this rank's cells (LinearAlgebra::DofDistribution).
      dof_distribution.reinit(
        triangulation, space, partition, n_components, extra_homes);
      owned_dofs = dof_distribution.owned();
      if (partition.size() > 1)
        {
          dof_distribution.counts_per_rank(results.owned_dofs_per_rank,
                                           results.ghost_dofs_per_rank);
          results.distributed_mesh = Base::is_distributed(triangulation);
        }
      dof_distribution.make_matrix(triangulation,
                                   constraints,
                                   cell_systems,
                                   system_matrix);
      IO::release_freed_memory(); // the pattern's rows, before the solver
      system_rhs.reinit(owned_dofs, partition.comm());
      solution_vector.reinit(owned_dofs, read_dofs(), partition.comm());
      results.n_dofs  = n_rows;
      results.n_cells = triangulation.n_global_active_cells();
      results.h       = 0;
      // A distributed mesh knows its own and its ghost cells only.
      for (const auto &cell : triangulation.active_cell_iterators())
        if (!cell->is_artificial())
          results.h = std::max(results.h, cell->diameter());
      if (Base::is_distributed(triangulation))
        results.h = dealii::Utilities::MPI::max(results.h, partition.comm());
    }



    template <int dim>
    template <typename Scratch, typename Worker>
    void
    SteadyProblem<dim>::assemble_cells(const Worker  &worker,
                                       const Scratch &scratch)
    {
      IO::Progress progress("  assembly", triangulation.n_active_cells());
      unsigned int done = 0;
      LinearAlgebra::LocalToGlobal adder;
      const auto                   copier = [&](const LocalSystems &systems) {
        for (unsigned int p = 0; p < systems.n_parts; ++p)
          adder.add(constraints,
                    systems.parts[p].A,
                    systems.parts[p].b,
                    systems.parts[p].dofs,
                    system_matrix,
                    system_rhs);
        progress.update(++done);
      };
      const auto own_cells =
        [&](const cell_iterator &cell, Scratch &s, LocalSystems &systems) {
          systems.n_parts = 0;
          if (partition.is_mine(cell->active_cell_index()))
            worker(cell, s, systems);
        };
      Base::run_cell_loop(triangulation,
                          settings.threads,
                          own_cells,
                          copier,
                          scratch,
                          LocalSystems());
      system_matrix.compress(dealii::VectorOperation::add);
      system_rhs.compress(dealii::VectorOperation::add);
      record_space_quality(space.max_condition_number(),
                           space.min_covering_particles(),
                           partition.comm(),
                           results);
    }
  } // namespace Physics
} // namespace meshblend

#endif
