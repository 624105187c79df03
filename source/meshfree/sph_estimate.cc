#include <deal.II/base/exceptions.h>

#include <meshblend/meshfree/sph_estimate.h>

namespace meshblend
{
  namespace Meshfree
  {
    template <int dim>
    SPHEstimate<dim>::SPHEstimate(const ParticleCloud<dim> &cloud,
                                  const Kernel<dim>        &kernel)
        : cloud(cloud)
        , kernel(kernel)
        , search(cloud, kernel.shape())
    {}



    template <int dim>
    double
    SPHEstimate<dim>::value(const std::vector<double> &f,
                            const dealii::Point<dim>  &x) const
    {
      AssertDimension(f.size(), cloud.size());
      double sum = 0;
      for (const unsigned int j : search.particles_covering(x))
        sum += f[j] * cloud.volume(j) *
               kernel.value(x - cloud.position(j), cloud.radii(j)) /
               kernel.integral(cloud.radii(j));
      return sum;
    }



    template <int dim>
    dealii::Tensor<1, dim>
    SPHEstimate<dim>::kernel_gradient(const unsigned int i,
                                      const unsigned int j) const
    {
      const auto kv = kernel.evaluate(cloud.position(i) - cloud.position(j),
                                      cloud.radii(j),
                                      true,
                                      false);
      return kv.gradient / kernel.integral(cloud.radii(j));
    }



    template <int dim>
    dealii::Tensor<1, dim>
    SPHEstimate<dim>::gradient(const std::vector<double> &f,
                               const unsigned int         i) const
    {
      AssertDimension(f.size(), cloud.size());
      dealii::Tensor<1, dim> sum;
      for (const unsigned int j : search.particles_covering(cloud.position(i)))
        sum += (f[j] - f[i]) * cloud.volume(j) * kernel_gradient(i, j);
      return sum;
    }



    template <int dim>
    dealii::Tensor<1, dim>
    SPHEstimate<dim>::renormalised_gradient(const std::vector<double> &f,
                                            const unsigned int         i) const
    {
      AssertDimension(f.size(), cloud.size());
      dealii::Tensor<1, dim> sum;
      dealii::Tensor<2, dim> A;
      for (const unsigned int j : search.particles_covering(cloud.position(i)))
        {
          const auto g = cloud.volume(j) * kernel_gradient(i, j);
          sum += (f[j] - f[i]) * g;
          A += dealii::outer_product(g, cloud.position(j) - cloud.position(i));
        }
      AssertThrow(std::abs(dealii::determinant(A)) >
                    1e-14 * std::pow(A.norm(), dim),
                  dealii::ExcMessage(
                    "The Randles-Libersky renormalisation matrix is singular "
                    "at particle " +
                    std::to_string(i) +
                    ": too few neighbours or neighbours on a line; increase "
                    "the support radius."));
      return dealii::invert(A) * sum;
    }



    template class SPHEstimate<1>;
    template class SPHEstimate<2>;
    template class SPHEstimate<3>;
  } // namespace Meshfree
} // namespace meshblend
