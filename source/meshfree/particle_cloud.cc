#include <deal.II/base/exceptions.h>

#include <meshblend/meshfree/particle_cloud.h>

#include <algorithm>
#include <random>

namespace meshblend
{
  namespace Meshfree
  {
    template <int dim>
    unsigned int
    ParticleCloud<dim>::add(const dealii::Point<dim> &position,
                            const double              radius,
                            const double              volume)
    {
      dealii::Tensor<1, dim> radii;
      for (unsigned int k = 0; k < dim; ++k)
        radii[k] = radius;
      return add(position, radii, volume);
    }



    template <int dim>
    unsigned int
    ParticleCloud<dim>::add(const dealii::Point<dim>     &position,
                            const dealii::Tensor<1, dim> &radii,
                            const double                  volume)
    {
      for (unsigned int k = 0; k < dim; ++k)
        AssertThrow(radii[k] > 0 && std::isfinite(radii[k]),
                    dealii::ExcMessage(
                      "A particle support radius must be positive and finite "
                      "(got " +
                      std::to_string(radii[k]) + ")."));
      AssertThrow(volume > 0 && std::isfinite(volume),
                  dealii::ExcMessage("A particle volume must be positive."));
      positions.push_back(position);
      support_radii.push_back(radii);
      volumes.push_back(volume);
      return positions.size() - 1;
    }



    template <int dim>
    double
    ParticleCloud<dim>::max_radius() const
    {
      double r = 0;
      for (const auto &radii : support_radii)
        for (unsigned int k = 0; k < dim; ++k)
          r = std::max(r, radii[k]);
      return r;
    }



    template <int dim>
    dealii::BoundingBox<dim>
    ParticleCloud<dim>::support_box(const unsigned int j) const
    {
      dealii::Point<dim> lo = positions[j], hi = positions[j];
      for (unsigned int k = 0; k < dim; ++k)
        {
          lo[k] -= support_radii[j][k];
          hi[k] += support_radii[j][k];
        }
      return dealii::BoundingBox<dim>(std::make_pair(lo, hi));
    }



    template <int dim>
    ParticleCloud<dim>
    ParticleCloud<dim>::lattice(const dealii::Point<dim>            &lower,
                                const dealii::Point<dim>            &upper,
                                const std::array<unsigned int, dim> &n,
                                const double                         dilation,
                                const double       perturbation,
                                const unsigned int seed)
    {
      dealii::Tensor<1, dim> spacing, radii;
      unsigned int           total = 1;
      for (unsigned int k = 0; k < dim; ++k)
        {
          AssertThrow(n[k] > 0 && upper[k] > lower[k],
                      dealii::ExcMessage("A particle lattice needs at least "
                                         "one interval and upper > lower."));
          spacing[k] = (upper[k] - lower[k]) / n[k];
          radii[k]   = dilation * spacing[k];
          total *= n[k] + 1;
        }
      std::mt19937                           generator(seed);
      std::uniform_real_distribution<double> shift(-1, 1);
      ParticleCloud<dim>                     cloud;
      for (unsigned int index = 0; index < total; ++index)
        {
          dealii::Point<dim> x;
          double             volume = 1;
          unsigned int       rest   = index;
          for (unsigned int k = 0; k < dim; ++k)
            {
              const unsigned int i = rest % (n[k] + 1);
              rest /= n[k] + 1;
              x[k]               = lower[k] + i * spacing[k];
              const bool on_face = (i == 0 || i == n[k]);
              volume *= on_face ? 0.5 * spacing[k] : spacing[k];
              // Boundary particles move only along the boundary.
              if (perturbation > 0 && !on_face)
                x[k] += perturbation * spacing[k] * shift(generator);
            }
          cloud.add(x, radii, volume);
        }
      return cloud;
    }



    template class ParticleCloud<1>;
    template class ParticleCloud<2>;
    template class ParticleCloud<3>;
  } // namespace Meshfree
} // namespace meshblend
