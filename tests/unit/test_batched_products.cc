#include <meshblend/meshfree/batched_products.h>

#include <random>
#include <vector>

#include "test_helpers.h"

using namespace meshblend::Meshfree;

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
  for (const std::size_t n_pairs : {1u, 3u, 6u, 10u, 55u})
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
