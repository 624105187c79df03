#ifndef meshblend_tests_unit_test_helpers_h
#define meshblend_tests_unit_test_helpers_h

#include <deal.II/base/point.h>

#include <gtest/gtest.h>

#include <random>
#include <type_traits>

namespace meshblend
{
  namespace test_support
  {
    /// Dimensions as types, for TYPED_TEST over dim = 1, 2, 3.
    using Dimensions = ::testing::Types<std::integral_constant<int, 1>,
                                        std::integral_constant<int, 2>,
                                        std::integral_constant<int, 3>>;

    /// A point with coordinates uniform in [lo, hi].
    template <int dim>
    dealii::Point<dim>
    random_point(std::mt19937 &g, const double lo, const double hi)
    {
      std::uniform_real_distribution<double> u(lo, hi);
      dealii::Point<dim>                     x;
      for (unsigned int k = 0; k < dim; ++k)
        x[k] = u(g);
      return x;
    }
  } // namespace test_support
} // namespace meshblend

#endif
