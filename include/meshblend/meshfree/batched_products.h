#ifndef meshblend_meshfree_batched_products_h
#define meshblend_meshfree_batched_products_h

#include <cstddef>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * The kernels of the cell-batched MLS evaluation, where the
     * shape-function time goes: the weights of all particles at a point,
     * their transpose, the moment sums of every point of a cell at once,
     * and the combination of the particles' basis with every point's
     * coefficients. They are plain loops over arrays, in a unit that
     * includes neither deal.II nor Eigen, so that it can be compiled for the
     * build machine's vector width (CMake options MESHBLEND_NATIVE_PRODUCTS
     * and MESHBLEND_PRODUCTS_EXTRA_FLAGS) without sharing an inline function
     * or a layout with another unit.
     *
     * Every output is a sum over its inner index in increasing order,
     * starting from zero, one product and one addition per term: the loops
     * are vectorized across independent outputs, never by reordering a
     * sum, and contraction into FMAs is off in that unit. So the results
     * are the same bits with any vector width, and the same bits as a
     * point-by-point loop in that order (the unit tests compare with one).
     *
     * Usage, for sums[p * n_rows + r] = sum over k of
     * products[p * n + k] * weights[k * n_rows + r]:
     * @code
     * BatchedProducts::moment_sums(n_pairs, n, n_rows,
     *                              products, weights, sums);
     * @endcode
     */
    namespace BatchedProducts
    {
      /// The kernel profiles whose loops vectorize (not the Gaussian).
      enum class WeightProfile
      {
        cubic_spline,
        quartic_spline,
        wendland_c2
      };

      /**
       * w_k and, with @p gradients, dw_k/dx_d at @p x (dim coordinates) for
       * the n particles of @p positions and @p radii ([d * n + k]) on ball
       * supports, into @p weights ([0 * n + k] and [(1 + d) * n + k], with
       * room for two more rows of scratch); returns the count of w_k > 0.
       * @p d2f_at_zero is f''(0), the limit of f'(r)/r at the centre. The
       * arithmetic is that of Kernel::evaluate(), operation for operation
       * (ball_weights.h gives it a Kernel's interface).
       */
      std::size_t
      ball_weights(WeightProfile       profile,
                   unsigned int        dim,
                   bool                gradients,
                   const double *const x,
                   std::size_t         n,
                   const double *const positions,
                   const double *const radii,
                   double              d2f_at_zero,
                   double *const       weights);

      /// The row count must be a multiple of this (pad with zero rows).
      constexpr std::size_t row_block = 16;

      /**
       * out[k * n_padded + r] = in[r * n + k] for r < n_rows and k < n, and
       * zero for n_rows <= r < n_padded: the weights of every point, as the
       * kernel loops write them, in the layout moment_sums() reads.
       */
      void
      transpose(std::size_t         n_rows,
                std::size_t         n,
                const double *const in,
                std::size_t         n_padded,
                double *const       out);

      /**
       * sums[p * n_rows + r] = sum over k < n of products[p * n + k] *
       * weights[k * n_rows + r], for p < n_pairs and r < n_rows.
       * @p n_rows must be a multiple of row_block.
       */
      void
      moment_sums(std::size_t         n_pairs,
                  std::size_t         n,
                  std::size_t         n_rows,
                  const double *const products,
                  const double *const weights,
                  double *const       sums);

      /**
       * out[r * n + k] = sum over a < m of coefficients[r * m + a] *
       * basis[a * n + k], for r < n_rows and k < n.
       */
      void
      combine(std::size_t         n_rows,
              std::size_t         m,
              std::size_t         n,
              const double *const coefficients,
              const double *const basis,
              double *const       out);
    } // namespace BatchedProducts
  }   // namespace Meshfree
} // namespace meshblend

#endif
