#ifndef meshblend_physics_elasticity_problem_h
#define meshblend_physics_elasticity_problem_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>
#include <deal.II/base/symmetric_tensor.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/solve_results.h>
#include <meshblend/physics/variationally_consistent_integration.h>
#include <meshblend/spaces/approximation_space.h>

#include <map>
#include <set>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// Isotropic elastic constants of one material.
    struct ElasticMaterial
    {
      double youngs_modulus = 1;
      double poisson_ratio  = 0.3;
    };

    /**
     * Small-strain isotropic linear elasticity (the seed's eq. 58 at rest):
     * -div sigma(u) = b in Omega, u_c = g_c on the constrained components of
     * the Dirichlet parts, sigma(u) n = t on the traction parts. In 2D plane
     * strain or plane stress. Vector functions have dim components; null
     * means zero. Pointers are not owned.
     */
    template <int dim>
    struct ElasticityData
    {
      ElasticMaterial                                       material;
      std::map<dealii::types::material_id, ElasticMaterial> per_material;
      bool                         plane_stress = false;
      const dealii::Function<dim> *body_force   = nullptr;
      const dealii::Function<dim> *dirichlet    = nullptr;
      const dealii::Function<dim> *traction     = nullptr;
      /// Exact displacement (values and gradients) for errors.
      const dealii::Function<dim> *exact = nullptr;
      /// The traction of the exact solution, sigma(u) n, on the traction
      /// parts (instead of @p traction): for manufactured and benchmark
      /// solutions whose boundary loads are their own stresses.
      bool traction_from_exact = false;
      /// Dirichlet parts and which components they fix (all: clamped; one:
      /// a symmetry or roller condition).
      std::map<dealii::types::boundary_id, std::vector<bool>> dirichlet_parts;
      std::set<dealii::types::boundary_id>                    traction_ids;
    };

    struct ElasticitySettings
    {
      /// constraints (FE, hybrid), penalty or nitsche (EFG); multipliers
      /// are not implemented for elasticity.
      DirichletMethod method = DirichletMethod::constraints;
      /// beta of the penalty term beta E / h and of symmetric Nitsche.
      Boundary::WeakDirichletSettings weak_dirichlet;
      /// Variationally consistent integration to the space's degree for
      /// the test gradients (see DiffusionSettings::vci); the integration
      /// constraint is the same per gradient component, so the scalar
      /// corrections serve every displacement component.
      bool         vci               = false;
      unsigned int quadrature_points = 0;
      /// Assembly threads (see DiffusionSettings::threads).
      unsigned int threads = 0;
      /// The ranks that share the work (see
      /// DiffusionSettings::mpi_communicator).
      MPI_Comm                      mpi_communicator = MPI_COMM_WORLD;
      LinearAlgebra::SolverSettings solver;
    };

    /**
     * Linear elasticity on any scalar approximation space, with dim DoFs per
     * scalar DoF (FE node or particle), numbered [dim * i + c]; Dirichlet
     * data as constraints on those of the space's boundary DoFs (exact, in
     * FEM and the hybrid) or by penalty or symmetric Nitsche terms.
     */
    template <int dim>
    class ElasticityProblem
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      ElasticityProblem(const dealii::Triangulation<dim>      &triangulation,
                        const Spaces::ApproximationSpace<dim> &space,
                        const ElasticityData<dim>             &data,
                        const ElasticitySettings              &settings);

      SolveResults
      run();

      /// Interleaved coefficients [dim * i + c].
      const dealii::Vector<double> &
      solution() const
      {
        return solution_vector;
      }

      /// Lame's lambda (plane-stress corrected) and mu of a material.
      std::pair<double, double>
      lame(dealii::types::material_id m) const;

      /// sigma of a displacement gradient in material @p m.
      dealii::SymmetricTensor<2, dim>
      stress(const dealii::Tensor<2, dim> &grad_u,
             dealii::types::material_id    m) const;

    private:
      void
      setup_system();
      void
      assemble_system();
      void
      solve();
      void
      compute_errors();

      const dealii::Triangulation<dim>      &triangulation;
      const Spaces::ApproximationSpace<dim> &space;
      ElasticityData<dim>                    data;
      ElasticitySettings                     settings;
      unsigned int                           n_q_cell;

      dealii::AffineConstraints<double>       constraints;
      dealii::TrilinosWrappers::SparseMatrix  system_matrix;
      dealii::TrilinosWrappers::MPI::Vector   system_rhs;
      dealii::Vector<double>                  solution_vector;
      VariationallyConsistentIntegration<dim> vci;
      LinearAlgebra::CellPartition            partition;
      LinearAlgebra::DofDistribution          dof_distribution;
      dealii::IndexSet                        owned_dofs;
      SolveResults                            results;
    };
  } // namespace Physics
} // namespace meshblend

#endif
