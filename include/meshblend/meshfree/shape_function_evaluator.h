#ifndef meshblend_meshfree_shape_function_evaluator_h
#define meshblend_meshfree_shape_function_evaluator_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/meshfree/polynomial_basis.h>

#include <string>
#include <vector>

namespace meshblend
{
  namespace Meshfree
  {
    /// How the particle shape functions are corrected (DESIGN §2).
    enum class Correction
    {
      /// Moving least squares (EFG): basis shifted to a fixed centre per
      /// batch (the cell centre), weights w_j.
      mls,
      /// Reproducing kernel (RKPM, seed eqs. 47-57): basis shifted to each
      /// evaluation point, weights V_j w_j. Equal volumes give the MLS
      /// functions.
      rkpm
    };

    Correction
    correction_from_string(const std::string &name);
    std::string
    to_string(Correction c);

    /// What reinit() computes.
    enum EvaluationFlags : unsigned int
    {
      values    = 1,
      gradients = 2,
      hessians  = 4
    };

    /**
     * The part of the approximation that another basis (the FE band of the
     * hybrid) already provides at the evaluation points: node positions x_i
     * and, per point q, N_i(x_q) and its derivatives. The evaluator removes
     * sum_i N_i P(x_i) from the right-hand side b(x) of the moment equations
     * so that FE plus particles reproduce the basis together (DESIGN §2).
     */
    template <int dim>
    struct ReproducedPart
    {
      std::vector<dealii::Point<dim>> node_positions;
      /// Indexed [q * n_nodes + i].
      std::vector<double>                 values;
      std::vector<dealii::Tensor<1, dim>> gradients;
      std::vector<dealii::Tensor<2, dim>> hessians;
    };

    /**
     * MLS/RKPM shape functions psi_j with gradients and Hessians for a batch
     * of points (those of one cell) against one list of particles (those
     * whose supports meet the cell). Results are dense, like FEValues:
     * value(q, k) is psi of the k-th listed particle at point q, zero where
     * its support does not reach.
     *
     * Per point: M = sum_j w_j P_j P_j^T with P_j = P((x_j - x_c)/rho),
     * M alpha = b, psi_j = w_j P_j^T alpha; derivatives by differentiating
     * M alpha = b (seed eqs. 41-46). Where b vanishes (points that the
     * reproduced part covers completely) nothing is factorised and psi = 0.
     *
     * @code
     * ShapeFunctionEvaluator<2> eval(cloud, kernel, {Correction::mls, 1});
     * eval.reinit(points, search.particles_meeting(box), centre, h,
     *             values | gradients);
     * double u = 0;
     * for (unsigned k = 0; k < eval.n_particles(); ++k)
     *   u += eval.value(0, k) * u_j[eval.particle_indices()[k]];
     * @endcode
     */
    template <int dim>
    class ShapeFunctionEvaluator
    {
    public:
      struct AdditionalData
      {
        AdditionalData(Correction   correction               = Correction::mls,
                       unsigned int degree                   = 1,
                       double       min_reciprocal_condition = 1e-10)
            : correction(correction)
            , degree(degree)
            , min_reciprocal_condition(min_reciprocal_condition)
        {}
        Correction   correction;
        unsigned int degree;
        /// M is called singular below this reciprocal condition number.
        double min_reciprocal_condition;
      };

      ShapeFunctionEvaluator(const ParticleCloud<dim> &cloud,
                             const Kernel<dim>        &kernel,
                             const AdditionalData     &data);

      /**
       * Evaluates all listed particles' shape functions at all @p points.
       * @p centre and @p scale define the basis coordinates
       * y = (x - centre)/scale (RKPM uses each point as its own centre);
       * a non-positive @p scale means the largest support radius among
       * @p particles. @p reproduced may be null (plain MLS/RKPM).
       *
       * Throws ExcSingularMomentMatrix where M cannot be inverted.
       */
      void
      reinit(const std::vector<dealii::Point<dim>> &points,
             const std::vector<unsigned int>       &particles,
             const dealii::Point<dim>              &centre,
             double                                 scale,
             unsigned int                           flags,
             const ReproducedPart<dim>             *reproduced = nullptr);

      /// Text added to error messages (e.g. the cell and its zone).
      void
      set_context(const std::string &text)
      {
        context = text;
      }

      unsigned int
      n_points() const
      {
        return n_q;
      }
      unsigned int
      n_particles() const
      {
        return particle_ids.size();
      }
      const std::vector<unsigned int> &
      particle_indices() const
      {
        return particle_ids;
      }
      const PolynomialBasis<dim> &
      basis() const
      {
        return poly;
      }

      double
      value(unsigned int q, unsigned int k) const
      {
        return psi[q * particle_ids.size() + k];
      }
      const dealii::Tensor<1, dim> &
      gradient(unsigned int q, unsigned int k) const
      {
        return grad_psi[q * particle_ids.size() + k];
      }
      /// The values at point q, one per listed particle, contiguous.
      const double *
      values_at(unsigned int q) const
      {
        return psi.data() + q * particle_ids.size();
      }
      /// The gradients at point q, one per listed particle, contiguous.
      const dealii::Tensor<1, dim> *
      gradients_at(unsigned int q) const
      {
        return grad_psi.data() + q * particle_ids.size();
      }
      const dealii::Tensor<2, dim> &
      hessian(unsigned int q, unsigned int k) const
      {
        return hess_psi[q * particle_ids.size() + k];
      }
      /// True where b(x_q) = 0, so that every psi vanishes at point q.
      bool
      vanishes(unsigned int q) const
      {
        return point_vanishes[q];
      }
      /// Number of particles with w_j(x_q) > 0.
      unsigned int
      n_covering(unsigned int q) const
      {
        return covering[q];
      }

      /// Largest condition estimate 1/rcond(M) met since construction.
      double
      max_condition_number() const
      {
        return worst_condition;
      }
      /// Smallest covering count met at a point that needed M.
      unsigned int
      min_covering_count() const
      {
        return fewest_covering;
      }

    private:
      /// The dense systems of one point (Eigen types, defined in the source).
      struct PointSystem;

      /// p((x_j - c) / scale) of every particle into p_particles.
      void
      fill_particle_basis(const dealii::Point<dim> &c, double inv_scale);
      /// b(x) and its derivatives, minus the reproduced FE part; false
      /// where that leaves nothing (every psi vanishes at the point).
      bool
      target_basis(unsigned int               q,
                   const dealii::Point<dim>  &x,
                   const dealii::Point<dim>  &c,
                   double                     scale,
                   bool                       want_gradients,
                   bool                       want_hessians,
                   const ReproducedPart<dim> *reproduced,
                   PointSystem               &s) const;
      /// The weights at @p x and the moment matrix with its derivatives;
      /// returns the number of particles covering @p x.
      unsigned int
      moment_matrices(const dealii::Point<dim> &x,
                      bool                      want_gradients,
                      bool                      want_hessians,
                      PointSystem              &s);
      /// LDLT of M; throws ExcSingularMomentMatrix where M is singular or
      /// covered by fewer particles than basis terms.
      void
      factor_moment_matrix(const dealii::Point<dim> &x,
                           unsigned int              n_cover,
                           PointSystem              &s);
      /// alpha = M^-1 b (and derivatives), then psi_j = w_j p_j . alpha at
      /// point @p q.
      void
      combine(unsigned int q,
              bool         want_gradients,
              bool         want_hessians,
              PointSystem &s);

      /**
       * The batched path of reinit() for MLS on ball supports without
       * second derivatives (EFG and the hybrid's assembly, VCI and errors),
       * all points of the cell at once: the particles' data in
       * structure-of-arrays form, the weights of all particles at a point in
       * one loop that vectorizes, the moment matrices of every point as one
       * product of the weights with the basis products p_a p_c, and the
       * shape functions of every point as one product of the coefficients
       * with the basis (BatchedProducts); per point, the factorization and
       * the solves in Eigen's fixed-size types where the basis has 3, 4, 6
       * or 10 terms. The results are those of the general path up to
       * round-off.
       */
      void
      prepare_batch();
      /// reinit() for the batched path, after prepare_batch().
      void
      batched_reinit(const std::vector<dealii::Point<dim>> &points,
                     const dealii::Point<dim>              &centre,
                     double                                 scale,
                     bool                                   want_gradients,
                     const ReproducedPart<dim>             *reproduced);
      /// The target basis and the weights of every point, by point.
      void
      batched_weights(const std::vector<dealii::Point<dim>> &points,
                      const dealii::Point<dim>              &centre,
                      double                                 scale,
                      bool                                   want_gradients,
                      const ReproducedPart<dim>             *reproduced);
      /// alpha and dalpha_d of point @p q from the moment sums (rows
      /// @p stride apart); throws ExcSingularMomentMatrix where M is
      /// singular.
      void
      batched_coefficients(const dealii::Point<dim> &x,
                           unsigned int              q,
                           unsigned int              n_columns,
                           std::size_t               stride);
      /// psi and its gradient from the weights and P alpha.
      void
      batched_shape_functions(bool want_gradients);

      const ParticleCloud<dim> &cloud;
      const Kernel<dim>        &kernel;
      AdditionalData            data;
      PolynomialBasis<dim>      poly;
      std::string               context;

      unsigned int                        n_q = 0;
      std::vector<unsigned int>           particle_ids;
      std::vector<double>                 psi;
      std::vector<dealii::Tensor<1, dim>> grad_psi;
      std::vector<dealii::Tensor<2, dim>> hess_psi;
      std::vector<bool>                   point_vanishes;
      std::vector<unsigned int>           covering;

      // Scratch, sized once per reinit and reused (no allocation per point).
      std::vector<double>                 w;
      std::vector<dealii::Tensor<1, dim>> dw;
      std::vector<dealii::Tensor<2, dim>> d2w;
      std::vector<double>                 p_particles;
      // The batched path's scratch: positions and radii [d * n + k], the
      // basis [a * n + k], the basis products [pair * n + k] (pairs a >= c),
      // one point's weights [0 * n + k] with their gradients
      // [(1 + d) * n + k] (and two rows of scratch); then by rows
      // r = q * columns + column (column 0 the values, 1 + d the
      // derivatives) the weights [r * n + k] and [k * rows + r] (rows
      // padded), the target basis [r * m + a], the moment sums
      // [pair * rows + r], the coefficients [r * m + a] and P alpha
      // [r * n + k].
      std::vector<double> batch_positions, batch_radii, batch_basis,
        batch_products, batch_weights, batch_point_weights, batch_targets,
        batch_cell_weights, batch_sums, batch_coefficients, batch_combined;

      double       worst_condition = 0;
      unsigned int fewest_covering = static_cast<unsigned int>(-1);
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
