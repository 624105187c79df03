#include <meshblend/meshfree/batched_products.h>

#include <cassert>
#include <type_traits>

namespace meshblend
{
  namespace Meshfree
  {
    namespace BatchedProducts
    {
      namespace
      {
        // One vector register of doubles, operated on element by element
        // (GCC's vector extension), and as many pairs per block as leave
        // the sums in registers: 32 registers of 8 with AVX-512, 16 of 4
        // with AVX, 16 of 2 with the baseline SSE2.
#if defined(__AVX512F__)
        constexpr std::size_t lanes        = 8;
        constexpr std::size_t pair_block   = 6;
        constexpr std::size_t combine_rows = 4;
#elif defined(__AVX__)
        constexpr std::size_t lanes        = 4;
        constexpr std::size_t pair_block   = 3;
        constexpr std::size_t combine_rows = 2;
#else
        constexpr std::size_t lanes        = 2;
        constexpr std::size_t pair_block   = 1;
        constexpr std::size_t combine_rows = 1;
#endif
        typedef double Lanes __attribute__((vector_size(lanes * sizeof(double)),
                                            aligned(sizeof(double)),
                                            may_alias));
        static_assert(row_block % lanes == 0, "whole lanes per row block");

        /// Unaligned loads and stores (the type's alignment is a double's).
        inline Lanes
        load(const double *const p)
        {
          return *reinterpret_cast<const Lanes *>(p);
        }

        inline void
        store(double *const p, const Lanes &v)
        {
          *reinterpret_cast<Lanes *>(p) = v;
        }

        /// The profile f(q) and f'(q) of @p type for q < 1, written without
        /// branches (selects) so that a loop over particles vectorizes; the
        /// same polynomials as Kernel::profile().
        template <WeightProfile type>
        inline void
        profile_inside(const double q, double &f, double &df)
        {
          if constexpr (type == WeightProfile::cubic_spline)
            {
              const double s = 2 * q, t = 2 - s;
              const bool   inner = s <= 1;
              f  = inner ? 2. / 3. - s * s + 0.5 * s * s * s : t * t * t / 6;
              df = inner ? 2 * (-2 * s + 1.5 * s * s) : 2 * (-0.5 * t * t);
            }
          else if constexpr (type == WeightProfile::quartic_spline)
            {
              f  = 1 - 6 * q * q + 8 * q * q * q - 3 * q * q * q * q;
              df = -12 * q + 24 * q * q - 12 * q * q * q;
            }
          else if constexpr (type == WeightProfile::wendland_c2)
            {
              const double t = 1 - q;
              f              = t * t * t * t * (4 * q + 1);
              df             = -20 * q * t * t * t;
            }
        }



        /// BatchedProducts::ball_weights() for one profile and dimension.
        template <unsigned int dim, WeightProfile type, bool gradients>
        std::size_t
        profile_weights(const double *const x,
                        const std::size_t   n,
                        const double *const positions,
                        const double *const radii,
                        const double        d2f_at_zero,
                        double *const       weights)
        {
          double *__restrict__ value = weights;
          double *__restrict__ r2    = weights + (1 + dim) * n;
          double *__restrict__ dfr   = weights + (2 + dim) * n;
          for (std::size_t k = 0; k < n; ++k)
            r2[k] = 0;
          // y_d = (x_d - x_jd) / r_jd, kept in the gradient rows meanwhile.
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double *__restrict__ position = positions + d * n;
              const double *__restrict__ radius   = radii + d * n;
              double *__restrict__ y              = weights + (1 + d) * n;
              const double xd                     = x[d];
              for (std::size_t k = 0; k < n; ++k)
                {
                  y[k] = (xd - position[k]) / radius[k];
                  r2[k] += y[k] * y[k];
                }
            }
          for (std::size_t k = 0; k < n; ++k)
            {
              const double r      = __builtin_sqrt(r2[k]);
              const bool   inside = r < 1;
              double       f, df;
              profile_inside<type>(r, f, df);
              value[k] = inside ? f : 0.;
              dfr[k]   = inside ? (r < 1e-10 ? d2f_at_zero : df / r) : 0.;
            }
          std::size_t covering = 0;
          for (std::size_t k = 0; k < n; ++k)
            covering += value[k] > 0;
          if constexpr (gradients)
            for (unsigned int d = 0; d < dim; ++d)
              {
                const double *__restrict__ radius = radii + d * n;
                double *__restrict__ y            = weights + (1 + d) * n;
                for (std::size_t k = 0; k < n; ++k)
                  y[k] = dfr[k] * y[k] / radius[k];
              }
          return covering;
        }



        constexpr std::size_t block_lanes = row_block / lanes;

        /**
         * The one blocked product both sums use: R rows of C (row_block
         * wide, stride ldc) = sum over k < K of A(r, k) B(k, :), with A row
         * major (stride lda) and B row_block wide (stride ldb). The sums
         * stay in registers over k, and every element sums over k in order,
         * so the result is that of the plain loop whatever the lane count.
         */
        template <std::size_t R>
        inline void
        block_product(const std::size_t K,
                      const double *__restrict__ A,
                      const std::size_t lda,
                      const double *__restrict__ B,
                      const std::size_t ldb,
                      double *__restrict__ C,
                      const std::size_t ldc)
        {
          Lanes acc[R][block_lanes];
#pragma GCC unroll 8
          for (std::size_t r = 0; r < R; ++r)
#pragma GCC unroll 8
            for (std::size_t l = 0; l < block_lanes; ++l)
              acc[r][l] = Lanes{};
          for (std::size_t k = 0; k < K; ++k)
            {
              Lanes b[block_lanes];
#pragma GCC unroll 8
              for (std::size_t l = 0; l < block_lanes; ++l)
                b[l] = load(B + k * ldb + l * lanes);
#pragma GCC unroll 8
              for (std::size_t r = 0; r < R; ++r)
                {
                  const double c = A[r * lda + k];
#pragma GCC unroll 8
                  for (std::size_t l = 0; l < block_lanes; ++l)
                    acc[r][l] += c * b[l];
                }
            }
#pragma GCC unroll 8
          for (std::size_t r = 0; r < R; ++r)
#pragma GCC unroll 8
            for (std::size_t l = 0; l < block_lanes; ++l)
              store(C + r * ldc + l * lanes, acc[r][l]);
        }
      } // namespace



      std::size_t
      ball_weights(const WeightProfile profile,
                   const unsigned int  dim,
                   const bool          gradients,
                   const double *const x,
                   const std::size_t   n,
                   const double *const positions,
                   const double *const radii,
                   const double        d2f_at_zero,
                   double *const       weights)
      {
        const auto run = [&](auto type, auto d) -> std::size_t {
          constexpr WeightProfile t    = decltype(type)::value;
          constexpr unsigned int  dims = decltype(d)::value;
          return gradients ? profile_weights<dims, t, true>(
                               x, n, positions, radii, d2f_at_zero, weights)
                           : profile_weights<dims, t, false>(
                               x, n, positions, radii, d2f_at_zero, weights);
        };
        const auto run_dim = [&](auto type) -> std::size_t {
          switch (dim)
            {
              case 1:
                return run(type, std::integral_constant<unsigned int, 1>());
              case 2:
                return run(type, std::integral_constant<unsigned int, 2>());
              default:
                return run(type, std::integral_constant<unsigned int, 3>());
            }
        };
        using WP = WeightProfile;
        switch (profile)
          {
            case WP::cubic_spline:
              return run_dim(std::integral_constant<WP, WP::cubic_spline>());
            case WP::quartic_spline:
              return run_dim(std::integral_constant<WP, WP::quartic_spline>());
            default:
              return run_dim(std::integral_constant<WP, WP::wendland_c2>());
          }
      }



      void
      transpose(const std::size_t   n_rows,
                const std::size_t   n,
                const double *const in,
                const std::size_t   n_padded,
                double *const       out)
      {
        // Tiles of tile x tile, so that the rows read and written stay in
        // the first-level cache.
        constexpr std::size_t tile = 8;
        for (std::size_t rb = 0; rb < n_rows; rb += tile)
          {
            const std::size_t r_end = rb + tile < n_rows ? rb + tile : n_rows;
            for (std::size_t kb = 0; kb < n; kb += tile)
              {
                const std::size_t k_end = kb + tile < n ? kb + tile : n;
                for (std::size_t k = kb; k < k_end; ++k)
                  for (std::size_t r = rb; r < r_end; ++r)
                    out[k * n_padded + r] = in[r * n + k];
              }
          }
        for (std::size_t k = 0; k < n; ++k)
          for (std::size_t r = n_rows; r < n_padded; ++r)
            out[k * n_padded + r] = 0;
      }



      void
      moment_sums(const std::size_t   n_pairs,
                  const std::size_t   n,
                  const std::size_t   n_rows,
                  const double *const products,
                  const double *const weights,
                  double *const       sums)
      {
        assert(n_rows % row_block == 0);
        for (std::size_t rb = 0; rb < n_rows; rb += row_block)
          for (std::size_t pb = 0; pb < n_pairs; pb += pair_block)
            {
              const double *const p = products + pb * n;
              const double *const w = weights + rb;
              double *const       s = sums + pb * n_rows + rb;
              switch (n_pairs - pb < pair_block ? n_pairs - pb : pair_block)
                {
                  case 1:
                    block_product<1>(n, p, n, w, n_rows, s, n_rows);
                    break;
                  case 2:
                    block_product<2>(n, p, n, w, n_rows, s, n_rows);
                    break;
                  case 3:
                    block_product<3>(n, p, n, w, n_rows, s, n_rows);
                    break;
                  case 4:
                    block_product<4>(n, p, n, w, n_rows, s, n_rows);
                    break;
                  case 5:
                    block_product<5>(n, p, n, w, n_rows, s, n_rows);
                    break;
                  default:
                    block_product<pair_block>(n, p, n, w, n_rows, s, n_rows);
                }
            }
      }



      void
      combine(const std::size_t   n_rows,
              const std::size_t   m,
              const std::size_t   n,
              const double *const coefficients,
              const double *const basis,
              double *const       out)
      {
        const std::size_t n_full = n - n % row_block;
        std::size_t       r      = 0;
        for (; r + combine_rows <= n_rows; r += combine_rows)
          for (std::size_t k = 0; k < n_full; k += row_block)
            block_product<combine_rows>(
              m, coefficients + r * m, m, basis + k, n, out + r * n + k, n);
        for (; r < n_rows; ++r)
          for (std::size_t k = 0; k < n_full; k += row_block)
            block_product<1>(
              m, coefficients + r * m, m, basis + k, n, out + r * n + k, n);
        // The particles beyond the last whole block.
        for (r = 0; r < n_rows; ++r)
          for (std::size_t k = n_full; k < n; ++k)
            {
              double sum = 0;
              for (std::size_t a = 0; a < m; ++a)
                sum += coefficients[r * m + a] * basis[a * n + k];
              out[r * n + k] = sum;
            }
      }
    } // namespace BatchedProducts
  }   // namespace Meshfree
} // namespace meshblend
