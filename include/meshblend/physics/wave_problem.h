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
     * On several ranks the matrices are distributed like the steady
     * problems' (LinearAlgebra::DofDistribution): each rank assembles its
     * own cells, and every product runs on the distributed matrices. So do
     * the states, the lumped mass and the projections' right-hand sides: a
     * rank holds the entries of its own DoFs, and the readers (error
     * integral, VTU, probes) a ghosted copy, ghosted(), that holds the
     * DoFs of the rank's cells on a distributed mesh (every DoF otherwise).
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
      initialize_vector(Time::StateVector &x) const override;
      void
      apply(const Time::StateVector &x, Time::StateVector &y) const override;
      double
      mass_product(const Time::StateVector &v,
                   const Time::StateVector &w) const override;
      double
      stiffness_product(const Time::StateVector &u,
                        const Time::StateVector &w) const override;
      bool
      is_symmetric() const override
      {
        return true;
      }
      /// Conservative smoothing with the weights w_ij = |M_ij| (i != j) of
      /// the mass matrix, as one product with that matrix, so that each
      /// rank smooths its own rows (on any mesh and number of ranks).
      void
      smooth(double alpha, Time::StateVector &velocity) const override;
      bool
      is_fixed(const dealii::types::global_dof_index i) const override
      {
        return constraints.is_constrained(i);
      }
      /// Where each owned DoF sits (in single precision, so that the same
      /// point computed on another cell names the same DoF), and whether
      /// it is an FE DoF or a particle's (the bridging hybrid has both at
      /// one point).
      std::vector<std::uint64_t>
      dof_names() const override;

      /// The L2 projection of @p f (consistent mass), zero on fixed parts.
      void
      project(const dealii::Function<dim> &f,
              Time::StateVector           &coefficients) const;
      /// @p x with the ghost entries the readers need: the DoFs of the
      /// rank's cells on a distributed mesh, every DoF otherwise (a rank of
      /// a shared mesh writes every particle; a probe may lie anywhere).
      Time::StateVector
      ghosted(const Time::StateVector &x) const;
      /// ||u_h - u||_L2 with @p exact at its current time.
      double
      l2_error(const Time::StateVector     &coefficients,
               const dealii::Function<dim> &exact) const;

    private:
      /// Constraints on the fixed parts, the two matrices' sparsity, their
      /// assembly, the lumped mass and the factored consistent one.
      void
      assemble();
      /// M and K cell by cell (the shared cell loop, in cell order), and the
      /// row sums of M before the fixed DoFs are eliminated (the owned rows).
      void
      assemble_matrices(dealii::TrilinosWrappers::MPI::Vector &row_sums);
      /// The least-squares stiffness of nodal integration at the particle
      /// points of @p cd (which hold second derivatives) into @p K.
      void
      add_least_squares(const Spaces::CellShapeData<dim> &cd,
                        dealii::FullMatrix<double>       &K) const;
      /// The row-sum lumped mass and its inverse (zero on fixed DoFs);
      /// refuses a row sum that is not positive, on every rank.
      void
      make_lumped_mass(const dealii::TrilinosWrappers::MPI::Vector &row_sums);
      /// Whether the ranks share the matrices.
      bool
      distributed() const
      {
        return partition.size() > 1;
      }
      /// Sets the fixed entries of @p y, a state of this system, to zero.
      void
      zero_fixed(Time::StateVector &y) const;

      const dealii::Triangulation<dim>      &triangulation;
      const Spaces::ApproximationSpace<dim> &space;
      WaveData<dim>                          data;
      WaveSettings                           settings;
      unsigned int                           n_q;
      /// The points of each cell for the mass, the stiffness and the
      /// projections.
      CellIntegration<dim> integration;

      dealii::AffineConstraints<double>      constraints;
      dealii::TrilinosWrappers::SparseMatrix mass, stiffness;
      /// The lumped mass and its inverse on the owned DoFs (zero on fixed).
      dealii::TrilinosWrappers::MPI::Vector lumped_mass, lumped_inverse;
      /// The positions, among the owned entries, of the fixed DoFs.
      std::vector<unsigned int>                               fixed_positions;
      dealii::SolverControl                                   direct_control;
      std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> mass_solver;
      /// A zero state: the layout (and map) of every state and work vector.
      Time::StateVector                             layout;
      mutable dealii::TrilinosWrappers::MPI::Vector rhs;
      /// |M| off the diagonal, and its row sums over the free DoFs: the
      /// weights of conservative smoothing (made at its first step).
      mutable std::unique_ptr<dealii::TrilinosWrappers::SparseMatrix>
                                     smoothing_weights;
      mutable Time::StateVector      smoothing_sums;
      LinearAlgebra::CellPartition   partition;
      LinearAlgebra::DofDistribution dof_distribution;
      mutable Time::StateVector      product;
    };
  } // namespace Physics
} // namespace meshblend

#endif
