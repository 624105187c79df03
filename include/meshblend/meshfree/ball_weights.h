#ifndef meshblend_meshfree_ball_weights_h
#define meshblend_meshfree_ball_weights_h

#include <deal.II/base/config.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/point.h>

#include <meshblend/meshfree/batched_products.h>
#include <meshblend/meshfree/kernel.h>

#include <cstddef>

namespace meshblend
{
  namespace Meshfree
  {
    /// BatchedProducts::ball_weights() for the profile of @p kernel (ball
    /// supports; not the Gaussian, whose exp() does not vectorize there).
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
      using WP   = BatchedProducts::WeightProfile;
      WP profile = WP::cubic_spline;
      switch (kernel.type())
        {
          case KernelType::cubic_spline:
            profile = WP::cubic_spline;
            break;
          case KernelType::quartic_spline:
            profile = WP::quartic_spline;
            break;
          case KernelType::wendland_c2:
            profile = WP::wendland_c2;
            break;
          default:
            Assert(false, dealii::ExcInternalError());
        }
      double coordinates[dim];
      for (unsigned int d = 0; d < dim; ++d)
        coordinates[d] = x[d];
      return BatchedProducts::ball_weights(profile,
                                           dim,
                                           gradients,
                                           coordinates,
                                           n,
                                           positions,
                                           radii,
                                           d2f_at_zero,
                                           weights);
    }
  } // namespace Meshfree
} // namespace meshblend

#endif
