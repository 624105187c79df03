#ifndef meshblend_tests_unit_test_helpers_h
#define meshblend_tests_unit_test_helpers_h

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <gtest/gtest.h>

#include <cmath>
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

    /// u = sin(pi x) cos(pi y) + x y, with its gradient: smooth, and in
    /// no polynomial space, for error integrals.
    class SinCosPlusXY : public dealii::Function<2>
    {
    public:
      double
      value(const dealii::Point<2> &p, const unsigned int = 0) const override
      {
        return std::sin(M_PI * p[0]) * std::cos(M_PI * p[1]) + p[0] * p[1];
      }
      dealii::Tensor<1, 2>
      gradient(const dealii::Point<2> &p, const unsigned int = 0) const override
      {
        dealii::Tensor<1, 2> g;
        g[0] = M_PI * std::cos(M_PI * p[0]) * std::cos(M_PI * p[1]) + p[1];
        g[1] = -M_PI * std::sin(M_PI * p[0]) * std::sin(M_PI * p[1]) + p[0];
        return g;
      }
    };

    /// -Laplace of SinCosPlusXY.
    class SinCosPlusXYSource : public dealii::Function<2>
    {
    public:
      double
      value(const dealii::Point<2> &p, const unsigned int = 0) const override
      {
        return 2 * M_PI * M_PI * std::sin(M_PI * p[0]) * std::cos(M_PI * p[1]);
      }
    };

    /// The unit square in @p subdivisions^2 cells, distorted by 0.2 (seed
    /// 7, so that spacings and volumes differ from vertex to vertex) and
    /// refined @p refinements times, as a serial mesh and as a
    /// distributed one on MPI_COMM_WORLD: the serial twin of a
    /// distributed test.
    inline void
    distorted_square_twins(
      const unsigned int                               subdivisions,
      const unsigned int                               refinements,
      dealii::Triangulation<2>                        &serial,
      dealii::parallel::distributed::Triangulation<2> &mesh)
    {
      dealii::Triangulation<2> coarse;
      dealii::GridGenerator::subdivided_hyper_cube(coarse, subdivisions);
      dealii::GridTools::distort_random(0.2, coarse, true, 7);
      serial.copy_triangulation(coarse);
      serial.refine_global(refinements);
      mesh.copy_triangulation(coarse);
      mesh.refine_global(refinements);
    }
  } // namespace test_support
} // namespace meshblend

#endif
