#ifndef meshblend_physics_steady_settings_h
#define meshblend_physics_steady_settings_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/types.h>

#include <meshblend/boundary/dirichlet_method.h>
#include <meshblend/boundary/weak_dirichlet_settings.h>
#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/physics/cell_integration.h>

#include <cstddef>

namespace meshblend
{
  namespace Physics
  {
    using Boundary::DirichletMethod;

    /// How a steady problem (diffusion, elasticity) is discretised and
    /// solved, whatever its equation.
    struct SteadySettings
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
      /// How the meshfree cells are integrated (CellIntegration); FE cells
      /// keep Gauss points.
      IntegrationSettings integration;
      /// Assembly threads: 1 runs the cell loop serially; any other value
      /// runs it through WorkStream on deal.II's thread pool (all cores,
      /// or DEAL_II_NUM_THREADS).
      unsigned int threads = 0;
      /// With VCI: the bytes of VCI's shape data kept for the assembly
      /// (CellIntegration::keep_shape_data); 0 keeps none.
      std::size_t kept_shape_data_bytes = std::size_t(1024) << 20;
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

      /// The linear solver for a system of @p n_rows rows: Solver/Type,
      /// but "auto" takes the direct solver for the indefinite system of
      /// Lagrange multipliers, and GMRES replaces CG where VCI makes the
      /// matrix non-symmetric.
      LinearAlgebra::SolverSettings
      solver_for(dealii::types::global_dof_index n_rows) const;
    };
  } // namespace Physics
} // namespace meshblend

#endif
