#include <deal.II/base/quadrature_lib.h>

#include <meshblend/meshfree/ball_weights.h>
#include <meshblend/meshfree/batched_products.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

#include <random>
#include <vector>

#include "test_helpers.h"

using namespace meshblend::Meshfree;
using meshblend::Meshfree::Kernel;

namespace
{
  std::vector<double>
  random_numbers(const std::size_t size, const unsigned int seed)
  {
    std::mt19937                           engine(seed);
    std::uniform_real_distribution<double> draw(-1, 1);
    std::vector<double>                    v(size);
    for (double &x : v)
      x = draw(engine);
    return v;
  }
} // namespace

// The sums must be those of a loop over k in increasing order, to the bit:
// the evaluator's results rest on it (every verification.reference.* test
// compares printed digits). Sizes cover every pair block and a row count
// that is one block and several.
TEST(BatchedProducts, MomentSumsAreTheOrderedSumsToTheBit)
{
  for (const std::size_t n_pairs : {1u, 2u, 3u, 4u, 5u, 6u, 10u, 21u, 55u})
    for (const std::size_t n : {1u, 7u, 31u, 250u})
      for (const std::size_t n_rows : {16u, 48u})
        {
          const auto products = random_numbers(n_pairs * n, 1);
          auto       weights  = random_numbers(n * n_rows, 2);
          // Zero weights, as outside a support.
          for (std::size_t i = 0; i < weights.size(); i += 3)
            weights[i] = 0;
          std::vector<double> sums(n_pairs * n_rows, -7.);
          BatchedProducts::moment_sums(
            n_pairs, n, n_rows, products.data(), weights.data(), sums.data());
          for (std::size_t p = 0; p < n_pairs; ++p)
            for (std::size_t r = 0; r < n_rows; ++r)
              {
                double expected = 0;
                for (std::size_t k = 0; k < n; ++k)
                  expected += products[p * n + k] * weights[k * n_rows + r];
                ASSERT_EQ(sums[p * n_rows + r], expected)
                  << "pairs " << n_pairs << ", n " << n << ", pair " << p
                  << ", row " << r;
              }
        }
}

TEST(BatchedProducts, CombineIsTheOrderedSumToTheBit)
{
  for (const std::size_t n_rows : {1u, 3u, 4u, 27u, 256u})
    for (const std::size_t m : {1u, 3u, 10u})
      for (const std::size_t n : {1u, 15u, 16u, 33u, 250u})
        {
          const auto          coefficients = random_numbers(n_rows * m, 3);
          const auto          basis        = random_numbers(m * n, 4);
          std::vector<double> out(n_rows * n, -7.);
          BatchedProducts::combine(
            n_rows, m, n, coefficients.data(), basis.data(), out.data());
          for (std::size_t r = 0; r < n_rows; ++r)
            for (std::size_t k = 0; k < n; ++k)
              {
                double expected = 0;
                for (std::size_t a = 0; a < m; ++a)
                  expected += coefficients[r * m + a] * basis[a * n + k];
                ASSERT_EQ(out[r * n + k], expected)
                  << "rows " << n_rows << ", m " << m << ", n " << n;
              }
        }
}

TEST(BatchedProducts, TransposePadsWithZeros)
{
  for (const std::size_t n_rows : {1u, 9u, 27u, 64u})
    for (const std::size_t n : {1u, 8u, 31u})
      {
        const std::size_t   padded = (n_rows + 15) / 16 * 16;
        const auto          in     = random_numbers(n_rows * n, 5);
        std::vector<double> out(n * padded, -7.);
        BatchedProducts::transpose(n_rows, n, in.data(), padded, out.data());
        for (std::size_t k = 0; k < n; ++k)
          for (std::size_t r = 0; r < padded; ++r)
            ASSERT_EQ(out[k * padded + r], r < n_rows ? in[r * n + k] : 0.)
              << "rows " << n_rows << ", n " << n << ", k " << k << ", r " << r;
      }
}

// The weights of the vectorized unit must be Kernel::evaluate()'s to the
// bit (the batched and the general path of the evaluator rest on both):
// particles inside, outside, on the edge of their supports and at the
// point itself (where f'(r)/r takes its limit), with unequal radii.
template <int dim>
void
check_ball_weights(const KernelType type, const bool gradients)
{
  const Kernel<dim>   kernel(type, SupportShape::ball);
  dealii::Point<dim>  x;
  std::vector<double> r       = random_numbers(dim * 40, 6);
  std::vector<double> offsets = random_numbers(dim * 40, 7);
  const std::size_t   n       = 40;
  std::vector<double> positions(dim * n), radii(dim * n);
  for (unsigned int d = 0; d < dim; ++d)
    x[d] = 0.3 + 0.1 * d;
  for (std::size_t k = 0; k < n; ++k)
    for (unsigned int d = 0; d < dim; ++d)
      {
        radii[d * n + k] = 0.5 + 0.25 * (r[d * n + k] + 1);
        // k = 0 at the point, k = 1 at distance 1 in scaled units.
        const double y       = k == 0   ? 0.
                               : k == 1 ? (d == 0 ? 1. : 0.)
                                        : 1.2 * offsets[d * n + k];
        positions[d * n + k] = x[d] - y * radii[d * n + k];
      }
  std::vector<double> weights((3 + dim) * n);
  const unsigned int  covering = ball_weights(
    kernel, gradients, x, n, positions.data(), radii.data(), weights.data());
  unsigned int expected_covering = 0;
  for (std::size_t k = 0; k < n; ++k)
    {
      dealii::Tensor<1, dim> distance, support;
      for (unsigned int d = 0; d < dim; ++d)
        {
          distance[d] = x[d] - positions[d * n + k];
          support[d]  = radii[d * n + k];
        }
      const auto w = kernel.evaluate(distance, support, gradients, false);
      expected_covering += w.value > 0;
      ASSERT_EQ(weights[k], w.value) << "particle " << k;
      if (gradients)
        {
          for (unsigned int d = 0; d < dim; ++d)
            ASSERT_EQ(weights[(1 + d) * n + k], w.gradient[d])
              << "particle " << k << ", direction " << d;
        }
    }
  EXPECT_EQ(covering, expected_covering);
  EXPECT_GT(covering, 0u);
  EXPECT_LT(covering, n);
}

TEST(BatchedProducts, BallWeightsAreTheKernelsToTheBit)
{
  for (const KernelType type : {KernelType::cubic_spline,
                                KernelType::quartic_spline,
                                KernelType::wendland_c2})
    for (const bool gradients : {false, true})
      {
        check_ball_weights<1>(type, gradients);
        check_ball_weights<2>(type, gradients);
        check_ball_weights<3>(type, gradients);
      }
}

namespace
{
  /// Q1 shape functions of the unit square at @p x, scaled by @p factor.
  void
  scaled_q1(const dealii::Point<2>            &x,
            const double                       factor,
            std::vector<double>               &values,
            std::vector<dealii::Tensor<1, 2>> &gradients)
  {
    for (unsigned int i = 0; i < 4; ++i)
      {
        const double a = i % 2 ? x[0] : 1 - x[0], b = i / 2 ? x[1] : 1 - x[1];
        const double da = i % 2 ? 1 : -1, db = i / 2 ? 1 : -1;
        values.push_back(factor * a * b);
        gradients.push_back(
          dealii::Tensor<1, 2>({factor * da * b, factor * a * db}));
      }
  }
} // namespace

// The cell-batched path (values and gradients) against the general one
// (asked for Hessians too) on one cell's Gauss points, with an FE part that
// covers the whole basis at some points (they vanish), half of it at others
// and nothing at the rest: the layout of every row must hold.
TEST(BatchedProducts, TheBatchedPathIsTheGeneralOneOnACell)
{
  for (const unsigned int degree : {1u, 2u})
    {
      const auto cloud = ParticleCloud<2>::lattice(dealii::Point<2>(-0.5, -0.5),
                                                   dealii::Point<2>(1.5, 1.5),
                                                   {{8, 8}},
                                                   degree == 1 ? 2.5 : 3.5,
                                                   0.2,
                                                   3);
      const Kernel<2> kernel(KernelType::wendland_c2, SupportShape::ball);
      const NeighbourSearch<2> search(cloud, SupportShape::ball);
      const auto ids = search.particles_meeting(dealii::BoundingBox<2>(
        std::make_pair(dealii::Point<2>(0, 0), dealii::Point<2>(1, 1))));
      const dealii::QGauss<2>       gauss(degree + 3);
      std::vector<dealii::Point<2>> points;
      ReproducedPart<2>             fe;
      fe.node_positions = {dealii::Point<2>(0, 0),
                           dealii::Point<2>(1, 0),
                           dealii::Point<2>(0, 1),
                           dealii::Point<2>(1, 1)};
      for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          points.push_back(gauss.point(q));
          const double factor =
            degree == 1 ? 1. - 0.5 * (q % 3) : 0.5 * (q % 2);
          scaled_q1(gauss.point(q), factor, fe.values, fe.gradients);
        }
      fe.hessians.assign(fe.values.size(), dealii::Tensor<2, 2>());
      ShapeFunctionEvaluator<2> batched(cloud,
                                        kernel,
                                        {Correction::mls, degree});
      ShapeFunctionEvaluator<2> general(cloud,
                                        kernel,
                                        {Correction::mls, degree});
      const dealii::Point<2>    centre(0.5, 0.5);
      batched.reinit(points, ids, centre, -1, values | gradients, &fe);
      general.reinit(
        points, ids, centre, -1, values | gradients | hessians, &fe);
      unsigned int n_vanishing = 0;
      for (unsigned int q = 0; q < points.size(); ++q)
        {
          ASSERT_EQ(batched.vanishes(q), general.vanishes(q)) << "point " << q;
          n_vanishing += batched.vanishes(q);
          EXPECT_EQ(batched.n_covering(q), general.n_covering(q));
          for (unsigned int k = 0; k < ids.size(); ++k)
            {
              EXPECT_NEAR(batched.value(q, k), general.value(q, k), 1e-13)
                << "degree " << degree << ", point " << q << ", particle " << k;
              for (unsigned int d = 0; d < 2; ++d)
                EXPECT_NEAR(batched.gradient(q, k)[d],
                            general.gradient(q, k)[d],
                            1e-11)
                  << "degree " << degree << ", point " << q << ", particle "
                  << k;
            }
        }
      // Degree 1: Q1 reproduces the linear basis, so full weight vanishes.
      if (degree == 1)
        {
          EXPECT_GT(n_vanishing, 0u);
        }
      EXPECT_LT(n_vanishing, points.size());
      EXPECT_NEAR(batched.max_condition_number(),
                  general.max_condition_number(),
                  1e-8 * general.max_condition_number());
    }
}
