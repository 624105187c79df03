#ifndef meshblend_meshfree_sph_estimate_h
#define meshblend_meshfree_sph_estimate_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/particle_cloud.h>

#include <vector>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * The uncorrected SPH kernel estimates the seed compares against:
     * f^h(x) = sum_J f_J W(x - x_J) V_J (seed eq. 6, W normalised to
     * integral one) and, at a particle I, the difference form of the
     * gradient (seed eq. 10). Both lose consistency near a boundary, which is
     * what the MLS/RKPM correction repairs. The Randles-Libersky renormalised
     * gradient multiplies the difference form by the inverse of
     * sum_J V_J grad W_IJ (x_J - x_I)^T, which restores exact gradients of
     * linear fields.
     */
    template <int dim>
    class SPHEstimate
    {
    public:
      SPHEstimate(const ParticleCloud<dim> &cloud, const Kernel<dim> &kernel);

      /// Kernel estimate of the field with particle values @p f at @p x.
      double
      value(const std::vector<double> &f, const dealii::Point<dim> &x) const;

      /// Difference-form gradient at particle @p i (seed eq. 10).
      dealii::Tensor<1, dim>
      gradient(const std::vector<double> &f, unsigned int i) const;

      /// Randles-Libersky renormalised gradient at particle @p i.
      dealii::Tensor<1, dim>
      renormalised_gradient(const std::vector<double> &f, unsigned int i) const;

    private:
      /// Normalised kernel gradient at x_i from particle j.
      dealii::Tensor<1, dim>
      kernel_gradient(unsigned int i, unsigned int j) const;

      const ParticleCloud<dim> &cloud;
      const Kernel<dim>        &kernel;
      NeighbourSearch<dim>      search;
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
