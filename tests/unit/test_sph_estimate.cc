#include <meshblend/meshfree/sph_estimate.h>

#include "test_helpers.h"

using namespace meshblend;
using namespace meshblend::Meshfree;

// A linear field on a lattice: the difference-form SPH gradient is wrong at
// the boundary, the Randles-Libersky renormalised one is exact everywhere.
TEST(SPHEstimate, RenormalisationRestoresLinearGradients)
{
  const auto           cloud = ParticleCloud<2>::lattice(dealii::Point<2>(0, 0),
                                               dealii::Point<2>(1, 1),
                                               {{10, 10}},
                                               2.0);
  const Kernel<2>      kernel(KernelType::cubic_spline, SupportShape::ball);
  const SPHEstimate<2> sph(cloud, kernel);
  std::vector<double>  f(cloud.size());
  for (unsigned int j = 0; j < cloud.size(); ++j)
    f[j] = 2 * cloud.position(j)[0] - 3 * cloud.position(j)[1] + 1;
  double worst_plain = 0;
  for (unsigned int i = 0; i < cloud.size(); ++i)
    {
      const dealii::Tensor<1, 2> exact({2., -3.});
      EXPECT_NEAR((sph.renormalised_gradient(f, i) - exact).norm(), 0, 1e-12);
      worst_plain = std::max(worst_plain, (sph.gradient(f, i) - exact).norm());
    }
  EXPECT_GT(worst_plain, 0.5); // boundary deficiency of the plain estimate
  // Interior kernel estimate of a constant is close to but not exactly one.
  const std::vector<double> ones(cloud.size(), 1.0);
  EXPECT_NEAR(sph.value(ones, dealii::Point<2>(0.5, 0.5)), 1.0, 0.02);
  EXPECT_LT(sph.value(ones, dealii::Point<2>(0.0, 0.0)), 0.5);
}
