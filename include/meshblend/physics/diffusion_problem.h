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
#include <meshblend/boundary/face_multipliers.h>
#include <meshblend/boundary/weak_dirichlet_settings.h>
#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/physics/solve_results.h>
#include <meshblend/physics/steady_problem.h>
#include <meshblend/physics/steady_settings.h>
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

    /// The settings of a diffusion problem: those of every steady problem.
    struct DiffusionSettings : SteadySettings
    {};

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
    } // namespace internal

    template <int dim>
    class DiffusionProblem : public SteadyProblem<dim>
    {
    public:
      using cell_iterator = typename SteadyProblem<dim>::cell_iterator;

      DiffusionProblem(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const DiffusionData<dim>              &data,
                       const DiffusionSettings               &settings);


    private:
      /// Constraints, multipliers (one per Dirichlet face) and the matrix.
      void
      setup_system() override;
      void
      assemble_system() override;
      /// The local systems of @p cell and its boundary faces (one
      /// WorkStream worker call).
      void
      assemble_cell(const cell_iterator            &cell,
                    internal::AssemblyScratch<dim> &scratch,
                    LocalSystems                   &systems) const;
      /// The penalty, Nitsche, multiplier and Neumann terms of @p cell's
      /// boundary faces, one local system each (boundary/face_terms.h).
      void
      assemble_faces(const cell_iterator        &cell,
                     Spaces::CellShapeData<dim> &fd,
                     LocalSystems               &systems) const;
      /// The least-squares stabilisation of nodal integration at the
      /// particle points of @p cd (which hold second derivatives).
      void
      add_least_squares(const cell_iterator              &cell,
                        const Spaces::CellShapeData<dim> &cd,
                        LocalSystems::Part               &part) const;
      void
      compute_errors() override;

      double
      kappa(const dealii::Point<dim> &x, dealii::types::material_id m) const;
      double
      reaction(const dealii::Point<dim> &x, dealii::types::material_id m) const;
      bool
      is_dirichlet(dealii::types::boundary_id id) const;

      using SteadyProblem<dim>::triangulation;
      using SteadyProblem<dim>::space;
      using SteadyProblem<dim>::settings;
      using SteadyProblem<dim>::n_q_cell;
      using SteadyProblem<dim>::constraints;
      using SteadyProblem<dim>::system_matrix;
      using SteadyProblem<dim>::system_rhs;
      using SteadyProblem<dim>::solution_vector;
      using SteadyProblem<dim>::vci;
      using SteadyProblem<dim>::integration;
      using SteadyProblem<dim>::partition;
      using SteadyProblem<dim>::dof_distribution;
      using SteadyProblem<dim>::owned_dofs;
      using SteadyProblem<dim>::results;

      DiffusionData<dim> data;
      /// One multiplier per Dirichlet face (DirichletMethod::lagrange).
      Boundary::FaceMultipliers<dim> multipliers;
    };
  } // namespace Physics
} // namespace meshblend

#endif
