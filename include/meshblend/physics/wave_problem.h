#ifndef meshblend_physics_wave_problem_h
#define meshblend_physics_wave_problem_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/physics/cell_integration.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/time/semi_discrete_wave.h>

#include <memory>
#include <set>
#include <string>

namespace meshblend
{
  namespace Physics
  {
    enum class MassMatrix
    {
      /// M_ij = int phi_i phi_j: one direct solve per step (factored once).
      consistent,
      /// Row sums of the consistent one on the diagonal (refused when a row
      /// sum is not positive, which happens for some higher-order spaces).
      lumped
    };

    MassMatrix
    mass_matrix_from_string(const std::string &name);

    /**
     * u_tt = div(c^2 grad u) in Omega, u = 0 on the fixed parts, c^2 du/dn = 0
     * on the free rest of the boundary. @p speed null means c = 1.
     */
    template <int dim>
    struct WaveData
    {
      const dealii::Function<dim>         *speed = nullptr;
      std::set<dealii::types::boundary_id> fixed_ids;
    };

    struct WaveSettings
    {
      MassMatrix   mass              = MassMatrix::consistent;
      unsigned int quadrature_points = 0; ///< 0: the space's default
      /// How the meshfree cells are integrated (FE cells keep Gauss).
      IntegrationSettings integration;
      /// The ranks that share the matrices (each assembles its own cells).
      MPI_Comm mpi_communicator = MPI_COMM_WORLD;
    };

    /**
     * The Galerkin semi-discrete wave equation M u'' + K u = 0 on any
     * approximation space (FEM, hybrid; DESIGN §0): fixed parts are exact
     * homogeneous constraints, so the space must have boundary DoFs there.
     * The matrices are assembled once in the constructor; apply() is then
     * one product with K and one solve with the factored M (or a diagonal
     * scaling for the lumped mass).
     *
     * On a parallel triangulation shared by several ranks the matrices
     * are distributed like the steady problems'
     * (LinearAlgebra::DofDistribution): each rank assembles its own cells, and
     * every product runs on the distributed matrices. The state vectors stay
     * whole on every rank, so the time loop runs unchanged on all of them.
     */
    template <int dim>
    class WaveProblem : public Time::SemiDiscreteWave
    {
    public:
      WaveProblem(const dealii::Triangulation<dim>      &triangulation,
                  const Spaces::ApproximationSpace<dim> &space,
                  const WaveData<dim>                   &data,
                  const WaveSettings                    &settings);

      std::string
      name() const override;
      unsigned int
      size() const override;
      void
      apply(const dealii::Vector<double> &x,
            dealii::Vector<double>       &y) const override;
      double
      mass_product(const dealii::Vector<double> &v,
                   const dealii::Vector<double> &w) const override;
      double
      stiffness_product(const dealii::Vector<double> &u,
                        const dealii::Vector<double> &w) const override;
      double
      norm(const dealii::Vector<double> &x) const override;
      bool
      is_symmetric() const override
      {
        return true;
      }
      const Neighbours &
      neighbours() const override;
      const std::vector<bool> &
      fixed() const override
      {
        return fixed_dofs;
      }

      /// The L2 projection of @p f (consistent mass), zero on fixed parts.
      void
      project(const dealii::Function<dim> &f,
              dealii::Vector<double>      &coefficients) const;
      /// ||u_h - u||_L2 with @p exact at its current time.
      double
      l2_error(const dealii::Vector<double> &coefficients,
               const dealii::Function<dim>  &exact) const;

    private:
      /// Constraints on the fixed parts, the two matrices' sparsity, their
      /// assembly, the lumped mass and the factored consistent one.
      void
      assemble();
      /// M and K cell by cell (the shared cell loop, in cell order), and the
      /// row sums of M before the fixed DoFs are eliminated.
      void
      assemble_matrices(dealii::Vector<double> &row_sums);
      /// The least-squares stiffness of nodal integration at the particle
      /// points of @p cd (which hold second derivatives) into @p K.
      void
      add_least_squares(const Spaces::CellShapeData<dim> &cd,
                        dealii::FullMatrix<double>       &K) const;
      /// The inverse of the row-sum lumped mass; refuses a row sum that is
      /// not positive.
      void
      make_lumped_inverse(const dealii::Vector<double> &row_sums);
      /// Whether the ranks share the matrices.
      bool
      distributed() const
      {
        return partition.size() > 1;
      }
      /// Whether the mesh is distributed: then a rank's vectors hold the
      /// entries of the DoFs on its own cells only, and sums over DoFs run
      /// over the owned ones and over the ranks.
      bool
      distributed_mesh() const
      {
        return Base::is_distributed(triangulation);
      }
      /// sum_i f(i) over the DoFs (on a distributed mesh: the owned ones of
      /// every rank).
      template <typename Term>
      double
      sum_over_dofs(const Term &f) const;
      /// This rank's entries of @p x into @p y.
      void
      scatter(const dealii::Vector<double>          &x,
              dealii::TrilinosWrappers::MPI::Vector &y) const;

      const dealii::Triangulation<dim>      &triangulation;
      const Spaces::ApproximationSpace<dim> &space;
      WaveData<dim>                          data;
      WaveSettings                           settings;
      unsigned int                           n_q;
      /// The points of each cell for the mass, the stiffness and the
      /// projections.
      CellIntegration<dim> integration;

      dealii::AffineConstraints<double>                       constraints;
      dealii::TrilinosWrappers::SparseMatrix                  mass, stiffness;
      dealii::Vector<double>                                  lumped_inverse;
      std::vector<bool>                                       fixed_dofs;
      dealii::SolverControl                                   direct_control;
      std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> mass_solver;
      mutable dealii::TrilinosWrappers::MPI::Vector           rhs, result;
      mutable std::unique_ptr<Neighbours>                     graph;
      LinearAlgebra::CellPartition                            partition;
      LinearAlgebra::DofDistribution                          dof_distribution;
      mutable dealii::TrilinosWrappers::MPI::Vector           x_owned, y_owned;
    };
  } // namespace Physics
} // namespace meshblend

#endif
