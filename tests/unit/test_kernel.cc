#include <deal.II/base/quadrature_lib.h>

#include <meshblend/meshfree/kernel.h>

#include "test_helpers.h"

using namespace meshblend;
using namespace meshblend::Meshfree;

namespace
{
  const KernelType   all_kernels[] = {KernelType::cubic_spline,
                                      KernelType::quartic_spline,
                                      KernelType::gaussian,
                                      KernelType::wendland_c2};
  const SupportShape all_shapes[]  = {SupportShape::ball, SupportShape::box};
} // namespace

template <typename T>
class KernelTest : public ::testing::Test
{};
TYPED_TEST_SUITE(KernelTest, test_support::Dimensions);

TYPED_TEST(KernelTest, DerivativesMatchCentralDifferences)
{
  constexpr int          dim = TypeParam::value;
  std::mt19937           g(7);
  dealii::Tensor<1, dim> radii;
  for (unsigned int k = 0; k < dim; ++k)
    radii[k] = 0.3 + 0.1 * k; // anisotropic on purpose
  const double step = 1e-6;
  for (const auto type : all_kernels)
    for (const auto shape : all_shapes)
      {
        const Kernel<dim> kernel(type, shape);
        for (unsigned int trial = 0; trial < 50; ++trial)
          {
            const dealii::Tensor<1, dim> d =
              test_support::random_point<dim>(g, -0.3, 0.3);
            const auto kv = kernel.evaluate(d, radii, true, true);
            EXPECT_DOUBLE_EQ(kv.value, kernel.value(d, radii));
            for (unsigned int k = 0; k < dim; ++k)
              {
                dealii::Tensor<1, dim> e;
                e[k]               = step;
                const auto   plus  = kernel.evaluate(d + e, radii, true, false);
                const auto   minus = kernel.evaluate(d - e, radii, true, false);
                const double fd_gradient =
                  (plus.value - minus.value) / (2 * step);
                const double scale = 1 + kv.gradient.norm();
                EXPECT_NEAR(kv.gradient[k], fd_gradient, 1e-6 * scale)
                  << to_string(type) << ' ' << to_string(shape);
                for (unsigned int l = 0; l < dim; ++l)
                  {
                    const double fd_hessian =
                      (plus.gradient[l] - minus.gradient[l]) / (2 * step);
                    EXPECT_NEAR(kv.hessian[k][l],
                                fd_hessian,
                                1e-6 * (1 + kv.hessian.norm()))
                      << to_string(type) << ' ' << to_string(shape);
                  }
              }
          }
      }
}

TYPED_TEST(KernelTest, CompactSupportAndIntegral)
{
  constexpr int          dim = TypeParam::value;
  dealii::Tensor<1, dim> radii;
  for (unsigned int k = 0; k < dim; ++k)
    radii[k] = 0.5 + 0.25 * k;
  // A tensor Gauss rule on sub-boxes of [-r, r] integrates the weights.
  const dealii::QIterated<dim> rule(dealii::QGauss<1>(6), 16);
  for (const auto type : all_kernels)
    for (const auto shape : all_shapes)
      {
        const Kernel<dim> kernel(type, shape);
        double            sum = 0, volume = 1;
        for (unsigned int k = 0; k < dim; ++k)
          volume *= 2 * radii[k];
        for (unsigned int q = 0; q < rule.size(); ++q)
          {
            dealii::Tensor<1, dim> d;
            for (unsigned int k = 0; k < dim; ++k)
              d[k] = (2 * rule.point(q)[k] - 1) * radii[k];
            sum += rule.weight(q) * volume * kernel.value(d, radii);
          }
        // Ball supports are cut by the sub-boxes, so the rule is only
        // accurate to about 1e-4 there; box supports are exact.
        const double tol = shape == SupportShape::box ? 1e-12 : 2e-3;
        EXPECT_NEAR(sum / kernel.integral(radii), 1.0, tol)
          << to_string(type) << ' ' << to_string(shape);

        dealii::Tensor<1, dim> outside;
        outside[0] = radii[0] * 1.0001;
        EXPECT_EQ(kernel.value(outside, radii), 0.0);
        EXPECT_FALSE(kernel.covers(outside, radii));
        EXPECT_TRUE(kernel.covers(0.99 * outside / 1.0001, radii));
      }
}

TEST(Kernel, ProfilesAreNormalisedAtCentreAndVanishAtEdge)
{
  for (const auto type : all_kernels)
    {
      const Kernel<1> kernel(type, SupportShape::ball);
      double          f, df, d2f;
      kernel.profile(0, f, df, d2f);
      EXPECT_GT(f, 0);
      EXPECT_NEAR(df, 0, 1e-14) << to_string(type);
      kernel.profile(1 - 1e-9, f, df, d2f);
      EXPECT_NEAR(f, 0, 1e-8) << to_string(type);
      EXPECT_EQ(kernel_type_from_string(to_string(type)), type);
    }
  EXPECT_THROW(kernel_type_from_string("tophat"), dealii::ExceptionBase);
}
