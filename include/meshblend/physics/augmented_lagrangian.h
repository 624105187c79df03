#ifndef meshblend_physics_augmented_lagrangian_h
#define meshblend_physics_augmented_lagrangian_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/physics/dilatation_projection.h>
#include <meshblend/physics/projected_nitsche.h>

#include <mpi.h>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The B-bar system solved as the mixed (u, p) problem it condenses, by
     * the augmented Lagrangian (iterated penalty) method of Fortin and
     * Glowinski, so that lambda never multiplies an entry of the matrix.
     *
     * Why: B-bar's matrix A + lambda G (A the 2 mu eps:eps part, G = G_v^T
     * M^{-1} G_u the projected volumetric part) rounds each entry by
     * eps lambda |G|, a perturbation in every direction, also along the
     * divergence-free fields where the matrix is only as stiff as mu. Its
     * solution then carries an error of about (lambda / mu) cond(A) eps,
     * which iterative refinement cannot remove (it belongs to the assembled
     * matrix): at nu = 0.4999 the round-off floor of FEM Q2 on the
     * Timoshenko beam is 7e-9, above the discretisation error of its finer
     * levels. Here the pressure P = lambda Pi div u_h of each block (a cell,
     * or a B-bar patch) is a separate unknown, kept per block:
     *
     *   (A + r G) u_{k+1} = f - (1 - r / lambda) G_v^T P_k,
     *   P_{k+1}           = (1 - r / lambda) P_k + r D u_{k+1},
     *
     * with D = M^{-1} G_u (Pi div's coefficients), r = min(factor mu,
     * lambda). At the fixed point P = lambda D u and (A + lambda G) u = f:
     * the B-bar solution, whose rounding now enters through G_v^T P only,
     * in the range of the divergence, where the mixed problem damps it
     * (inf-sup); the matrix's own rounding is that of r / mu = factor. Each
     * update contracts the pressure error by about mu / (mu + r beta^2)
     * (beta the inf-sup constant of the pair), so a larger factor means
     * fewer solves and a larger round-off. The matrix is factorised (or
     * its AMG set up) once; each update costs a solve with it. Under
     * Nitsche a block's D and G_v are those of the corrected divergence
     * (physics/projected_nitsche.h), with a shift for the boundary data;
     * under the penalty its faces' lambda share is a second multiplier
     * (set_block_with_penalty_faces()).
     */
    class AugmentedLagrangian
    {
    public:
      /// Elasticity/Augmented Lagrangian *.
      struct Settings
      {
        /// Elasticity/Incompressibility solve = augmented Lagrangian.
        bool enabled = false;
        /// r / mu.
        double factor = 100;
        /// The residual |g(P) - P| / |g(P)| of the pressure update g at
        /// which the updates stop.
        double tolerance = 1e-10;
        /// More updates than this is an error.
        unsigned int max_updates = 200;
        /// The updates Anderson mixing remembers (0: the plain update).
        unsigned int acceleration = 10;

        /// Declares Elasticity/Incompressibility solve and Augmented
        /// Lagrangian * in the current subsection, with these defaults.
        static void
        declare_parameters(dealii::ParameterHandler &prm);
        /// Reads them.
        void
        parse_parameters(dealii::ParameterHandler &prm);
      };

      explicit AugmentedLagrangian(const Settings &settings);

      /// r of a block whose material has Lame's @p lambda and @p mu (lambda
      /// when not enabled).
      double
      penalty(double lambda, double mu) const;

      /// (When enabled; else nothing.) Room for @p n_blocks blocks (one per
      /// active cell: a block is stored at the index of its cell, or of its
      /// patch's first cell); every pressure back to 0.
      void
      reinit(unsigned int n_blocks);

      /**
       * Block @p i: its interleaved vector DoFs, D = M^{-1} G_u and G_v
       * (each n_basis x dofs.size()), and its material's lambda and r. Safe
       * from several threads for different @p i.
       */
      void
      set_block(unsigned int                                        i,
                const std::vector<dealii::types::global_dof_index> &dofs,
                const dealii::FullMatrix<double>                   &D,
                const dealii::FullMatrix<double>                   &G_v,
                double                                              lambda,
                double                                              r);

      /// set_block() with the D and G_v of the last projection of
      /// @p projection.
      template <int dim>
      void
      set_block(unsigned int                                        i,
                const std::vector<dealii::types::global_dof_index> &dofs,
                const DilatationProjection<dim>                    &projection,
                double                                              lambda,
                double                                              r)
      {
        set_block(i,
                  dofs,
                  projection.projected_trial_coefficients(),
                  projection.test_moment_matrix(),
                  lambda,
                  r);
      }

      /**
       * The same with a multiplier that is an affine function of u: g = (1 -
       * r / lambda) P + r (D u - @p shift). Nitsche's B-bar terms need it
       * (physics/projected_nitsche.h): D = X, G_v = Y and the shift x_g of
       * the CorrectedDivergence, whose lambda part lambda Y^T (X u - x_g) is
       * then held by the pressure as in the bulk.
       */
      void
      set_block(unsigned int                                        i,
                const std::vector<dealii::types::global_dof_index> &dofs,
                const dealii::FullMatrix<double>                   &D,
                const dealii::FullMatrix<double>                   &G_v,
                const std::vector<double>                          &shift,
                double                                              lambda,
                double                                              r);

      /**
       * A block with penalty faces: lambda's share of the penalty, lambda
       * gamma / h sum_r w_r(u - g) w_r(v) over the moments of the fixed
       * normal flux (@p faces, with w over the vector DoFs @p dofs, the
       * projection's first), is a second multiplier Phi = lambda s w(u - g)
       * per moment, stacked under the pressure: D [D; s w], G_v [G_v; w],
       * shift [0; s w(g)].
       */
      void
      set_block_with_penalty_faces(
        unsigned int                                        i,
        const std::vector<dealii::types::global_dof_index> &dofs,
        const dealii::FullMatrix<double>                   &D,
        const dealii::FullMatrix<double>                   &G_v,
        const DirichletFaceMoments                         &faces,
        double                                              lambda,
        double                                              r);

      /**
       * The pressure updates around the solves of the assembled matrix (the
       * right-hand side @p rhs without pressure; constraints @p
       * constraints; the rank's DoFs @p owned, those its blocks read @p
       * relevant): each distributes the constraints of the last solution,
       * updates the pressures, and gives the next right-hand side, until the
       * update's residual is at most the tolerance. Empty when not
       * enabled.
       */
      LinearAlgebra::NextRightHandSide
      outer_iteration(const dealii::AffineConstraints<double>     &constraints,
                      const dealii::TrilinosWrappers::MPI::Vector &rhs,
                      const dealii::IndexSet                      &owned,
                      const dealii::IndexSet                      &relevant,
                      MPI_Comm                                     comm);

      /**
       * One update from the solution @p u (constraints distributed, every
       * DoF of the rank's blocks readable): g = (1 - r / lambda) P + r D u
       * per block, P <- Anderson's mix of it with the last updates, and
       * -(1 - r / lambda) G_v^T P added into @p correction through
       * @p constraints (compress it after). Returns the residual
       * |g - P| / |g| over all ranks of @p comm, 0 where every block has
       * r = lambda (the solve was then B-bar's).
       */
      double
      update(const dealii::TrilinosWrappers::MPI::Vector &u,
             const dealii::AffineConstraints<double>     &constraints,
             dealii::TrilinosWrappers::MPI::Vector       &correction,
             MPI_Comm                                     comm);

      const Settings &
      settings() const
      {
        return parameters;
      }

    private:
      struct Block
      {
        std::vector<dealii::types::global_dof_index> dofs;
        dealii::FullMatrix<double>                   D, G_v;
        /// Subtracted from D u (empty: none).
        std::vector<double> shift;
        double              lambda = 0, r = 0;
        /// Where its pressures start in the rank's pressure vector.
        std::size_t offset = 0;
      };

      /// 1 - r / lambda of @p b.
      static double
      keep_factor(const Block &b);

      /// The next pressure from the plain update @p g of the current one,
      /// by Anderson mixing over the last updates; |g - P| / |g| into
      /// @p residual.
      std::vector<double>
      accelerated(const std::vector<double> &g,
                  MPI_Comm                   comm,
                  double                    &residual);

      Settings           parameters;
      std::vector<Block> blocks;
      /// The pressures of the rank's blocks, one after the other.
      std::vector<double> pressure;
      /// The last residual f = g - P and update g, and the differences of
      /// the last ones (Anderson's history).
      std::vector<double>              last_f, last_g;
      std::vector<std::vector<double>> history_f, history_g;
    };
  } // namespace Physics
} // namespace meshblend

#endif
