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
#include <meshblend/physics/augmented_lagrangian.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/dilatation_patches.h>
#include <meshblend/physics/dilatation_projection.h>
#include <meshblend/physics/solve_results.h>
#include <meshblend/physics/steady_problem.h>
#include <meshblend/physics/variationally_consistent_integration.h>
#include <meshblend/spaces/approximation_space.h>

#include <map>
#include <set>
#include <utility>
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
      /// The B-bar remedy for locking (physics/dilatation_projection.h):
      /// lambda meets the projection of div u onto P_{p-1} on each cell,
      /// or on each family of sibling cells (physics/dilatation_patches.h).
      bool projected_dilatation = false;
      /// With B-bar, the condensed incompatible modes on Q1 cells
      /// (physics/incompatible_modes.h) in place of the projection there,
      /// so that Q1 cells can bend.
      bool incompatible_modes = false;
      /// With B-bar, the system solved as its mixed (u, p) problem by
      /// pressure updates (physics/augmented_lagrangian.h), so that lambda
      /// does not enter the matrix.
      AugmentedLagrangian::Settings augmented_lagrangian;
      /// Dirichlet parts and which components they fix (all: clamped; one:
      /// a symmetry or roller condition).
      std::map<dealii::types::boundary_id, std::vector<bool>> dirichlet_parts;
      std::set<dealii::types::boundary_id>                    traction_ids;

      /// Lame's lambda (plane-stress corrected) and mu of material @p m.
      std::pair<double, double>
      lame(dealii::types::material_id m) const;

      /// sigma of a displacement gradient in material @p m.
      dealii::SymmetricTensor<2, dim>
      stress(const dealii::Tensor<2, dim> &grad_u,
             dealii::types::material_id    m) const;
    };

    /// The settings of an elasticity problem: those of every steady problem
    /// (Lagrange multipliers are not implemented for elasticity; VCI
    /// corrects the test gradients per component with the scalar
    /// corrections, since the integration constraint is the same for each).
    struct ElasticitySettings : SteadySettings
    {};

    /**
     * Linear elasticity on any scalar approximation space, with dim DoFs per
     * scalar DoF (FE node or particle), numbered [dim * i + c]; Dirichlet
     * data as constraints on those of the space's boundary DoFs (exact, in
     * FEM and the hybrid) or by penalty or symmetric Nitsche terms.
     */
    template <int dim>
    class ElasticityProblem : public SteadyProblem<dim>
    {
    public:
      using cell_iterator = typename SteadyProblem<dim>::cell_iterator;

      ElasticityProblem(const dealii::Triangulation<dim>      &triangulation,
                        const Spaces::ApproximationSpace<dim> &space,
                        const ElasticityData<dim>             &data,
                        const ElasticitySettings              &settings);

      /// Lame's lambda (plane-stress corrected) and mu of a material.
      std::pair<double, double>
      lame(dealii::types::material_id m) const
      {
        return data.lame(m);
      }

      /// sigma of a displacement gradient in material @p m.
      dealii::SymmetricTensor<2, dim>
      stress(const dealii::Tensor<2, dim> &grad_u,
             dealii::types::material_id    m) const
      {
        return data.stress(grad_u, m);
      }

    private:
      /// The scalar space's constraints lifted to the components, and the
      /// matrix with dim rows per node.
      void
      setup_system() override;
      void
      assemble_system() override;
      /// The penalty, Nitsche and traction terms of @p cell's boundary
      /// faces, one local system each (boundary/face_terms.h); with B-bar,
      /// the Nitsche terms use the cell's @p projection of div u (over the
      /// functions of @p cd) so that they are those of the projected
      /// operator.
      void
      assemble_faces(
        const cell_iterator                                &cell,
        const std::vector<dealii::types::global_dof_index> &projected_dofs,
        const DilatationProjection<dim>                    *projection,
        Spaces::CellShapeData<dim>                         &fd,
        LocalSystems                                       &systems) const;
      /// The moments of the weak Dirichlet faces of @p cells (one, or a
      /// patch with the projection @p projection over @p projected_dofs).
      DirichletFaceMoments
      dirichlet_face_moments(
        const std::vector<cell_iterator>                   &cells,
        const std::vector<dealii::types::global_dof_index> &projected_dofs,
        const DilatationProjection<dim>                    &projection,
        Spaces::CellShapeData<dim>                         &fd) const;
      /// B-bar's volumetric term of @p cell's block: into its @p part, or
      /// (at a Nitsche face, or for the designated cell of a @p patch) a
      /// system of its own; and the augmented Lagrangian's block.
      void
      add_volumetric_block(
        const cell_iterator                                &cell,
        const std::vector<dealii::types::global_dof_index> &cell_dofs,
        const PatchShapeData<dim>                          *patch,
        LocalSystems::Part                                 &part,
        const DilatationProjection<dim>                    &projection,
        Spaces::CellShapeData<dim>                         &fd,
        double                                              lambda,
        double                                              r,
        LocalSystems                                       &systems);
      /// The weak Dirichlet faces of the problem (for the pressure's
      /// correction at Nitsche faces, physics/projected_nitsche.h).
      DirichletFaces<dim>
      dirichlet_faces() const;
      /// B-bar's block @p index (one cell, or a patch, with the functions
      /// @p projected_dofs, interleaved @p vector_dofs): the augmented
      /// Lagrangian's block, and under Nitsche at a Dirichlet face the
      /// block's whole lambda part (the bulk and the completed square of
      /// the faces, physics/projected_nitsche.h, at @p r) as a local system
      /// of @p systems. False where the caller adds the plain volumetric
      /// term (nothing added to @p systems).
      bool
      add_projected_block(
        unsigned int                                        index,
        const std::vector<cell_iterator>                   &cells,
        const std::vector<dealii::types::global_dof_index> &projected_dofs,
        const std::vector<dealii::types::global_dof_index> &vector_dofs,
        const DilatationProjection<dim>                    &projection,
        Spaces::CellShapeData<dim>                         &fd,
        double                                              lambda,
        double                                              r,
        LocalSystems                                       &systems);
      /// Refuses a partition that splits a B-bar patch between ranks.
      void
      check_patches_on_one_rank() const;
      /// The couplings of the B-bar patch that @p cell assembles (every
      /// pair of its functions), through the sparsity's @p add.
      template <typename Add>
      void
      add_patch_couplings(
        const cell_iterator                          &cell,
        std::vector<dealii::types::global_dof_index> &scalar_dofs,
        std::vector<dealii::types::global_dof_index> &vector_dofs,
        const Add                                    &add) const;
      void
      compute_errors() override;
      /// With the augmented Lagrangian, its pressure updates: each gives
      /// the next right-hand side from the last solution.
      LinearAlgebra::NextRightHandSide
      outer_iteration() override;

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

      ElasticityData<dim> data;
      /// Where B-bar projects over families of cells.
      DilatationPatches<dim> patches;
      /// The pressures and blocks of the augmented Lagrangian (unused
      /// without it).
      AugmentedLagrangian augmented;
    };
  } // namespace Physics
} // namespace meshblend

#endif
