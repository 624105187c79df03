#ifndef meshblend_meshfree_kernel_h
#define meshblend_meshfree_kernel_h

#include <deal.II/base/config.h>

#include <deal.II/base/tensor.h>

#include <string>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * The radial profile f(q), q in [0, 1], of a compactly supported weight.
     * All profiles are rescaled so that the support ends at q = 1, whatever
     * the kernel's classical smoothing length.
     */
    enum class KernelType
    {
      /// Cubic B-spline (seed eq. 13 with s = 2q; the r^3 coefficient is 1/2,
      /// the value that makes the spline C2).
      cubic_spline,
      /// Quartic spline 1 - 6q^2 + 8q^3 - 3q^4 (C2, Belytschko's EFG weight).
      quartic_spline,
      /// Gaussian exp(-(r/h)^2) (seed eq. 12) truncated at r = 3h and shifted
      /// to vanish there, so that it is continuous at the support edge.
      gaussian,
      /// Wendland C2: (1 - q)^4 (4q + 1).
      wendland_c2
    };

    /**
     * The shape of a particle's support. A ball with unequal radii per
     * direction is an ellipsoid; a box is the tensor product of 1D profiles,
     * the natural choice for stretched particle layouts.
     */
    enum class SupportShape
    {
      ball,
      box
    };

    /// "cubic spline", "quartic spline", "gaussian", "wendland c2".
    KernelType
    kernel_type_from_string(const std::string &name);
    std::string
    to_string(KernelType type);
    /// "ball" or "box".
    SupportShape
    support_shape_from_string(const std::string &name);
    std::string
    to_string(SupportShape shape);
    /// The names accepted by kernel_type_from_string(), '|'-separated, for
    /// dealii::Patterns::Selection.
    std::string
    kernel_type_names();

    /// Value and derivatives of a weight at one point.
    template <int dim>
    struct KernelValue
    {
      double                 value = 0;
      dealii::Tensor<1, dim> gradient;
      dealii::Tensor<2, dim> hessian;
    };

    /**
     * A weight function w(x) = W(x - x_j; r_j) with compact support of
     * half-widths r_j (one per direction), its gradient and its Hessian with
     * respect to x.
     *
     * @code
     * Meshfree::Kernel<2> kernel(KernelType::cubic_spline, SupportShape::ball);
     * const auto w = kernel.evaluate(x - x_j, radii_j, true, false);
     * @endcode
     */
    template <int dim>
    class Kernel
    {
    public:
      Kernel(KernelType type, SupportShape shape);

      KernelType
      type() const
      {
        return kernel_type;
      }
      SupportShape
      shape() const
      {
        return support_shape;
      }

      /// The radial profile f(q) and its first two derivatives; zero for q
      /// >= 1.
      void
      profile(double q, double &f, double &df, double &d2f) const;

      /**
       * The weight at offset @p d = x - x_j for a support of half-widths
       * @p radii, with the gradient and the Hessian when asked for.
       */
      KernelValue<dim>
      evaluate(const dealii::Tensor<1, dim> &d,
               const dealii::Tensor<1, dim> &radii,
               bool                          with_gradient,
               bool                          with_hessian) const;

      /// The weight only (the fast path of evaluate()).
      double
      value(const dealii::Tensor<1, dim> &d,
            const dealii::Tensor<1, dim> &radii) const;

      /// Whether x - x_j = @p d lies strictly inside the support.
      bool
      covers(const dealii::Tensor<1, dim> &d,
             const dealii::Tensor<1, dim> &radii) const;

      /**
       * The integral of the weight over its support, so that w / integral is
       * a normalised SPH kernel (integral one, seed eq. 5).
       */
      double
      integral(const dealii::Tensor<1, dim> &radii) const;

    private:
      KernelType   kernel_type;
      SupportShape support_shape;
      /// f''(0), the limit of f'(q)/q as q -> 0 (the Hessian at the centre).
      double d2f_at_zero;
      /// int_0^1 f(q) q^(dim-1) dq and int_0^1 f(q) dq.
      double radial_moment;
      double line_integral;
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
