#ifndef meshblend_meshfree_ball_weights_h
#define meshblend_meshfree_ball_weights_h

#include <deal.II/base/config.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/point.h>

#include <meshblend/meshfree/kernel.h>

#include <cmath>
#include <cstddef>
#include <type_traits>

namespace meshblend
{
  namespace Meshfree
  {
    /// The profile f(q) and f'(q) of @p type for q < 1, written without
    /// branches (selects) so that a loop over particles vectorizes; the
    /// same polynomials as Kernel::profile().
    template <KernelType type>
    inline void
    profile_inside(const double q, double &f, double &df)
    {
      if constexpr (type == KernelType::cubic_spline)
        {
          const double s = 2 * q, t = 2 - s;
          const bool   inner = s <= 1;
          f  = inner ? 2. / 3. - s * s + 0.5 * s * s * s : t * t * t / 6;
          df = inner ? 2 * (-2 * s + 1.5 * s * s) : 2 * (-0.5 * t * t);
        }
      else if constexpr (type == KernelType::quartic_spline)
        {
          f  = 1 - 6 * q * q + 8 * q * q * q - 3 * q * q * q * q;
          df = -12 * q + 24 * q * q - 12 * q * q * q;
        }
      else if constexpr (type == KernelType::wendland_c2)
        {
          const double t = 1 - q;
          f              = t * t * t * t * (4 * q + 1);
          df             = -20 * q * t * t * t;
        }
    }



    /**
     * w_k and, with @p gradients, dw_k/dx_d at @p x for the n particles of
     * @p positions and @p radii ([d * n + k]) on ball supports, into
     * @p weights ([0 * n + k] and [(1 + d) * n + k], with room for two
     * more rows of scratch); the count of w_k > 0. @p d2f_at_zero is
     * f''(0), the limit of f'(r)/r at the centre. Each loop runs over the
     * particles with contiguous accesses only, so that it vectorizes; the
     * arithmetic is that of Kernel::evaluate(), operation for operation.
     */
    template <int dim, KernelType type, bool gradients>
    unsigned int
    ball_weights(const dealii::Point<dim> &x,
                 const std::size_t         n,
                 const double *const       positions,
                 const double *const       radii,
                 const double              d2f_at_zero,
                 double *const             weights)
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
          const double r      = std::sqrt(r2[k]);
          const bool   inside = r < 1;
          double       f, df;
          profile_inside<type>(r, f, df);
          value[k] = inside ? f : 0.;
          dfr[k]   = inside ? (r < 1e-10 ? d2f_at_zero : df / r) : 0.;
        }
      unsigned int covering = 0;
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


    /// ball_weights() for the profile of @p kernel (ball supports; not the
    /// Gaussian, whose exp() does not vectorize here).
    template <int dim>
    inline unsigned int
    ball_weights(const Kernel<dim>        &kernel,
                 const bool                gradients,
                 const dealii::Point<dim> &x,
                 const std::size_t         n,
                 const double *const       positions,
                 const double *const       radii,
                 double *const             weights)
    {
      double f, df, d2f_at_zero;
      kernel.profile(0, f, df, d2f_at_zero);
      const auto run = [&](auto type) -> unsigned int {
        constexpr KernelType t = decltype(type)::value;
        return gradients ? ball_weights<dim, t, true>(
                             x, n, positions, radii, d2f_at_zero, weights)
                         : ball_weights<dim, t, false>(
                             x, n, positions, radii, d2f_at_zero, weights);
      };
      using KT = KernelType;
      switch (kernel.type())
        {
          case KT::cubic_spline:
            return run(std::integral_constant<KT, KT::cubic_spline>());
          case KT::quartic_spline:
            return run(std::integral_constant<KT, KT::quartic_spline>());
          case KT::wendland_c2:
            return run(std::integral_constant<KT, KT::wendland_c2>());
          default:
            Assert(false, dealii::ExcInternalError());
            return 0;
        }
    }
  } // namespace Meshfree
} // namespace meshblend

#endif
