#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/meshfree/kernel.h>

#include <cmath>

namespace meshblend
{
  namespace Meshfree
  {
    namespace
    {
      /// The Gaussian is exp(-(r/h)^2) with support radius 3h.
      constexpr double gaussian_cutoff = 3.0;

      void
      radial_profile(const KernelType type,
                     const double     q,
                     double          &f,
                     double          &df,
                     double          &d2f)
      {
        f = df = d2f = 0;
        if (q >= 1.0)
          return;
        switch (type)
          {
            case KernelType::cubic_spline:
              {
                // s = 2q in [0, 2): 2/3 - s^2 + s^3/2, then (2 - s)^3 / 6.
                const double s = 2 * q;
                if (s <= 1)
                  {
                    f   = 2. / 3. - s * s + 0.5 * s * s * s;
                    df  = 2 * (-2 * s + 1.5 * s * s);
                    d2f = 4 * (-2 + 3 * s);
                  }
                else
                  {
                    const double t = 2 - s;
                    f              = t * t * t / 6;
                    df             = 2 * (-0.5 * t * t);
                    d2f            = 4 * t;
                  }
                break;
              }
            case KernelType::quartic_spline:
              f   = 1 - 6 * q * q + 8 * q * q * q - 3 * q * q * q * q;
              df  = -12 * q + 24 * q * q - 12 * q * q * q;
              d2f = -12 + 48 * q - 36 * q * q;
              break;
            case KernelType::gaussian:
              {
                const double a     = gaussian_cutoff * gaussian_cutoff;
                const double floor = std::exp(-a);
                const double e     = std::exp(-a * q * q);
                const double c     = 1 / (1 - floor);
                f                  = c * (e - floor);
                df                 = c * (-2 * a * q * e);
                d2f                = c * (-2 * a + 4 * a * a * q * q) * e;
                break;
              }
            case KernelType::wendland_c2:
              {
                const double t = 1 - q;
                f              = t * t * t * t * (4 * q + 1);
                df             = -20 * q * t * t * t;
                d2f            = -20 * t * t * (1 - 4 * q);
                break;
              }
          }
      }
    } // namespace



    KernelType
    kernel_type_from_string(const std::string &name)
    {
      if (name == "cubic spline")
        return KernelType::cubic_spline;
      if (name == "quartic spline")
        return KernelType::quartic_spline;
      if (name == "gaussian")
        return KernelType::gaussian;
      if (name == "wendland c2")
        return KernelType::wendland_c2;
      AssertThrow(false,
                  dealii::ExcMessage("Unknown kernel '" + name +
                                     "'; use one of " + kernel_type_names()));
      return KernelType::cubic_spline;
    }



    std::string
    kernel_type_names()
    {
      return "cubic spline|quartic spline|gaussian|wendland c2";
    }



    std::string
    to_string(const KernelType type)
    {
      switch (type)
        {
          case KernelType::cubic_spline:
            return "cubic spline";
          case KernelType::quartic_spline:
            return "quartic spline";
          case KernelType::gaussian:
            return "gaussian";
          case KernelType::wendland_c2:
            return "wendland c2";
        }
      return "";
    }



    SupportShape
    support_shape_from_string(const std::string &name)
    {
      if (name == "ball")
        return SupportShape::ball;
      if (name == "box")
        return SupportShape::box;
      AssertThrow(false,
                  dealii::ExcMessage("Unknown support shape '" + name +
                                     "'; use ball or box"));
      return SupportShape::ball;
    }



    std::string
    to_string(const SupportShape shape)
    {
      return shape == SupportShape::ball ? "ball" : "box";
    }



    template <int dim>
    Kernel<dim>::Kernel(const KernelType type, const SupportShape shape)
        : kernel_type(type)
        , support_shape(shape)
    {
      double f, df;
      radial_profile(type, 0, f, df, d2f_at_zero);

      // Moments of the profile by a Gauss rule split at q = 1/2, where the
      // cubic spline changes its polynomial piece.
      const dealii::QGauss<1> gauss(12);
      radial_moment = line_integral = 0;
      for (const double a : {0.0, 0.5})
        for (unsigned int i = 0; i < gauss.size(); ++i)
          {
            const double q = a + 0.5 * gauss.point(i)[0];
            double       g, dg, d2g;
            radial_profile(type, q, g, dg, d2g);
            radial_moment += 0.5 * gauss.weight(i) * g * std::pow(q, dim - 1);
            line_integral += 0.5 * gauss.weight(i) * g;
          }
    }



    template <int dim>
    void
    Kernel<dim>::profile(const double q,
                         double      &f,
                         double      &df,
                         double      &d2f) const
    {
      radial_profile(kernel_type, q, f, df, d2f);
    }



    template <int dim>
    bool
    Kernel<dim>::covers(const dealii::Tensor<1, dim> &d,
                        const dealii::Tensor<1, dim> &radii) const
    {
      if (support_shape == SupportShape::box)
        {
          for (unsigned int k = 0; k < dim; ++k)
            if (std::abs(d[k]) >= radii[k])
              return false;
          return true;
        }
      double r2 = 0;
      for (unsigned int k = 0; k < dim; ++k)
        r2 += (d[k] / radii[k]) * (d[k] / radii[k]);
      return r2 < 1;
    }



    template <int dim>
    double
    Kernel<dim>::value(const dealii::Tensor<1, dim> &d,
                       const dealii::Tensor<1, dim> &radii) const
    {
      double f, df, d2f;
      if (support_shape == SupportShape::box)
        {
          double w = 1;
          for (unsigned int k = 0; k < dim; ++k)
            {
              radial_profile(
                kernel_type, std::abs(d[k]) / radii[k], f, df, d2f);
              w *= f;
            }
          return w;
        }
      double r2 = 0;
      for (unsigned int k = 0; k < dim; ++k)
        r2 += (d[k] / radii[k]) * (d[k] / radii[k]);
      if (r2 >= 1)
        return 0;
      radial_profile(kernel_type, std::sqrt(r2), f, df, d2f);
      return f;
    }



    template <int dim>
    KernelValue<dim>
    Kernel<dim>::evaluate(const dealii::Tensor<1, dim> &d,
                          const dealii::Tensor<1, dim> &radii,
                          const bool                    with_gradient,
                          const bool                    with_hessian) const
    {
      KernelValue<dim> result;
      if (support_shape == SupportShape::box)
        {
          // w = prod_k g_k(d_k), g_k(t) = f(|t| / r_k).
          double g[dim], dg[dim], d2g[dim];
          for (unsigned int k = 0; k < dim; ++k)
            {
              const double q = std::abs(d[k]) / radii[k];
              radial_profile(kernel_type, q, g[k], dg[k], d2g[k]);
              if (g[k] == 0)
                return result;
              const double sign = d[k] < 0 ? -1. : 1.;
              dg[k] *= sign / radii[k];
              d2g[k] /= radii[k] * radii[k];
            }
          result.value = 1;
          for (unsigned int k = 0; k < dim; ++k)
            result.value *= g[k];
          if (with_gradient || with_hessian)
            for (unsigned int k = 0; k < dim; ++k)
              {
                double product = dg[k];
                for (unsigned int m = 0; m < dim; ++m)
                  if (m != k)
                    product *= g[m];
                result.gradient[k] = product;
              }
          if (with_hessian)
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int l = 0; l < dim; ++l)
                {
                  double product = (k == l) ? d2g[k] : dg[k] * dg[l];
                  for (unsigned int m = 0; m < dim; ++m)
                    if (m != k && m != l)
                      product *= g[m];
                  result.hessian[k][l] = product;
                }
          return result;
        }

      // Ball (ellipsoid for unequal radii): w = f(|y|), y_k = d_k / r_k.
      dealii::Tensor<1, dim> y;
      for (unsigned int k = 0; k < dim; ++k)
        y[k] = d[k] / radii[k];
      const double r = y.norm();
      if (r >= 1)
        return result;
      double f, df, d2f;
      radial_profile(kernel_type, r, f, df, d2f);
      result.value = f;
      if (!with_gradient && !with_hessian)
        return result;

      // f'(r)/r is bounded as r -> 0 because f'(0) = 0 for every profile.
      const bool   at_centre = r < 1e-10;
      const double df_over_r = at_centre ? d2f_at_zero : df / r;
      for (unsigned int k = 0; k < dim; ++k)
        result.gradient[k] = df_over_r * y[k] / radii[k];
      if (with_hessian)
        {
          const double radial_part =
            at_centre ? 0 : (d2f - df_over_r) / (r * r);
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              result.hessian[k][l] =
                (radial_part * y[k] * y[l] + (k == l ? df_over_r : 0)) /
                (radii[k] * radii[l]);
        }
      return result;
    }



    template <int dim>
    double
    Kernel<dim>::integral(const dealii::Tensor<1, dim> &radii) const
    {
      double volume_scale = 1;
      for (unsigned int k = 0; k < dim; ++k)
        volume_scale *= radii[k];
      if (support_shape == SupportShape::box)
        return volume_scale * std::pow(2 * line_integral, dim);
      // Surface of the unit sphere in dim dimensions: 2, 2 pi, 4 pi.
      const double sphere = dim == 1 ? 2 : (dim == 2 ? 2 * M_PI : 4 * M_PI);
      return volume_scale * sphere * radial_moment;
    }



    template class Kernel<1>;
    template class Kernel<2>;
    template class Kernel<3>;
  } // namespace Meshfree
} // namespace meshblend
