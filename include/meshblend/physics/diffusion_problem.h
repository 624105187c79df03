#ifndef meshblend_physics_diffusion_problem_h
#define meshblend_physics_diffusion_problem_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/boundary/dirichlet_method.h>
#include <meshblend/boundary/weak_dirichlet_settings.h>
#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/physics/solve_results.h>
#include <meshblend/physics/variationally_consistent_integration.h>
#include <meshblend/spaces/approximation_space.h>

#include <map>
#include <set>
#include <string>

namespace meshblend
{
  namespace Physics
  {
    /**
     * -div(kappa grad u) + c u = f in Omega, u = g on Gamma_D,
     * kappa du/dn = h on Gamma_N. Pointers are not owned; null means zero
     * (c, f, h) or one (kappa). kappa and c are the function's value times
     * the factor of the cell's material id (gmsh physical region) where a
     * factor is given. @p exact, when given, must provide values and
     * gradients, and errors are computed against it.
     */
    template <int dim>
    struct DiffusionData
    {
      const dealii::Function<dim>                 *kappa     = nullptr;
      const dealii::Function<dim>                 *reaction  = nullptr;
      const dealii::Function<dim>                 *source    = nullptr;
      const dealii::Function<dim>                 *dirichlet = nullptr;
      const dealii::Function<dim>                 *neumann   = nullptr;
      const dealii::Function<dim>                 *exact     = nullptr;
      std::set<dealii::types::boundary_id>         dirichlet_ids;
      std::set<dealii::types::boundary_id>         neumann_ids;
      std::map<dealii::types::material_id, double> kappa_per_material;
      std::map<dealii::types::material_id, double> reaction_per_material;
    };

    /// Kept here for the equations' settings (defined in boundary/).
    using Boundary::dirichlet_method_from_string;
    using Boundary::DirichletMethod;

    struct DiffusionSettings
    {
      DirichletMethod method = DirichletMethod::constraints;
      /// beta of the penalty and Nitsche terms.
      Boundary::WeakDirichletSettings weak_dirichlet;
      /**
       * Variationally consistent integration (Chen, Hillman & Ruter 2013) to
       * the degree of the space (linear for degree 1, quadratic for degree 2
       * and above): corrected test gradients that make the patch test of
       * that degree exact on any background cells and keep the optimal rate
       * on fine levels (see VariationallyConsistentIntegration).
       * Petrov-Galerkin (the matrix is not symmetric): solved directly or
       * with GMRES. With constraints, penalty or Nitsche; not with
       * multipliers.
       */
      bool vci = false;
      /// Gauss points per direction on cells; 0: the space's default.
      unsigned int quadrature_points = 0;
      /// Assembly threads: 1 runs the cell loop serially; any other value
      /// runs it through WorkStream on deal.II's thread pool (all cores,
      /// or DEAL_II_NUM_THREADS).
      unsigned int threads = 0;
      /**
       * The ranks that share the work. Every rank holds the whole mesh and
       * particle cloud; each assembles and integrates the errors on its
       * cells (LinearAlgebra::CellPartition: the subdomain ids of a
       * parallel::shared triangulation), owns the matrix rows of the DoFs
       * that sit in them, holds the rows of its ghost layer
       * (LinearAlgebra::DofDistribution), and gets the whole solution back.
       */
      MPI_Comm                      mpi_communicator = MPI_COMM_WORLD;
      LinearAlgebra::SolverSettings solver;
    };

    /// Errors, sizes and costs of one diffusion solve.
    using DiffusionResults = SolveResults;

    /**
     * The diffusion problem on any approximation space, in the shape of
     * deal.II's step-6: setup_system, assemble_system, solve, compute_errors.
     */
    namespace internal
    {
      template <int dim>
      struct AssemblyScratch;
      struct AssemblyCopy;
    } // namespace internal

    template <int dim>
    class DiffusionProblem
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      DiffusionProblem(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const DiffusionData<dim>              &data,
                       const DiffusionSettings               &settings);

      /// Sets up, assembles, solves and (with an exact solution) measures.
      DiffusionResults
      run();

      /**
       * Sets up and assembles (with VCI where asked) but does not solve:
       * for benchmarks of the assembly. The seconds of the phases are in
       * the results.
       */
      DiffusionResults
      assemble_only();

      /// The coefficient vector (FE DoF values or particle parameters).
      const dealii::Vector<double> &
      solution() const
      {
        return solution_vector;
      }

    private:
      /// setup_system(), the VCI corrections if asked, assemble_system(),
      /// each timed in @p timer.
      void
      set_up_and_assemble(dealii::TimerOutput &timer);
      void
      setup_system();
      void
      assemble_system();
      /// The local systems of @p cell and its boundary faces (one
      /// WorkStream worker call).
      void
      assemble_cell(const cell_iterator            &cell,
                    internal::AssemblyScratch<dim> &scratch,
                    internal::AssemblyCopy         &copy) const;
      void
      solve();
      void
      compute_errors();

      double
      kappa(const dealii::Point<dim> &x, dealii::types::material_id m) const;
      double
      reaction(const dealii::Point<dim> &x, dealii::types::material_id m) const;
      bool
      is_dirichlet(dealii::types::boundary_id id) const;

      const dealii::Triangulation<dim>      &triangulation;
      const Spaces::ApproximationSpace<dim> &space;
      DiffusionData<dim>                     data;
      DiffusionSettings                      settings;
      unsigned int                           n_q_cell;

      dealii::AffineConstraints<double>       constraints;
      dealii::TrilinosWrappers::SparseMatrix  system_matrix;
      dealii::TrilinosWrappers::MPI::Vector   system_rhs;
      dealii::Vector<double>                  solution_vector;
      VariationallyConsistentIntegration<dim> vci;
      /// The first multiplier index of every cell's Dirichlet faces.
      std::vector<dealii::types::global_dof_index> first_multiplier;
      /// This rank's cells, and the matrix rows it owns.
      LinearAlgebra::CellPartition   partition;
      LinearAlgebra::DofDistribution dof_distribution;
      dealii::IndexSet               owned_dofs;
      DiffusionResults               results;
    };
  } // namespace Physics
} // namespace meshblend

#endif
