#include <deal.II/base/symmetric_tensor.h>

#include <meshblend/meshfree/exceptions.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

#include <cmath>

#include "test_helpers.h"

using namespace meshblend;
using namespace meshblend::Meshfree;

namespace
{
  const KernelType all_kernels[] = {KernelType::cubic_spline,
                                    KernelType::quartic_spline,
                                    KernelType::gaussian,
                                    KernelType::wendland_c2};

  /// Lattice intervals per direction: enough particles, few enough for speed.
  template <int dim>
  std::array<unsigned int, dim>
  intervals()
  {
    std::array<unsigned int, dim> n;
    n.fill(dim == 3 ? 4 : 6);
    return n;
  }

  /// Dilation that keeps every moment matrix regular for the given degree on
  /// a lattice perturbed by 0.3 h.
  double
  dilation(const unsigned int degree)
  {
    return degree == 0 ? 1.6 : (degree == 1 ? 2.2 : 3.2);
  }

  template <int dim>
  struct Setup
  {
    Setup(const KernelType   type,
          const SupportShape shape,
          const unsigned int degree,
          const double       length = 1)
        : cloud(ParticleCloud<dim>::lattice(dealii::Point<dim>(),
                                            corner(length),
                                            intervals<dim>(),
                                            dilation(degree),
                                            0.3,
                                            11))
        , kernel(type, shape)
        , search(cloud, shape)
    {}
    static dealii::Point<dim>
    corner(const double length)
    {
      dealii::Point<dim> x;
      for (unsigned int k = 0; k < dim; ++k)
        x[k] = length;
      return x;
    }
    ParticleCloud<dim>   cloud;
    Kernel<dim>          kernel;
    NeighbourSearch<dim> search;
  };

  /// |computed - exact| relative to the size of the sum's terms.
  double
  relative(const double computed, const double exact, const double magnitude)
  {
    return std::abs(computed - exact) /
           std::max({1.0, std::abs(exact), magnitude});
  }
} // namespace

template <typename T>
class ShapeFunctionTest : public ::testing::Test
{};
TYPED_TEST_SUITE(ShapeFunctionTest, test_support::Dimensions);

// Seed eqs. 17-22 and their second-order analogues: sum_j psi_j P(x_j) = P(x)
// with all derivatives, at random points among perturbed particles.
TYPED_TEST(ShapeFunctionTest, ReproducesMonomialsAndDerivatives)
{
  constexpr int dim = TypeParam::value;
  std::mt19937  g(3);
  for (const auto type : all_kernels)
    for (const auto shape : {SupportShape::ball, SupportShape::box})
      for (unsigned int degree = 0; degree <= 2; ++degree)
        for (const auto correction : {Correction::mls, Correction::rkpm})
          {
            Setup<dim>                      s(type, shape, degree);
            ShapeFunctionEvaluator<dim>     eval(s.cloud,
                                             s.kernel,
                                             {correction, degree});
            std::vector<dealii::Point<dim>> points;
            for (unsigned int q = 0; q < 8; ++q)
              points.push_back(test_support::random_point<dim>(g, 0.05, 0.95));
            const dealii::Point<dim> centre = Setup<dim>::corner(0.5);
            dealii::BoundingBox<dim> box(
              std::make_pair(dealii::Point<dim>(), Setup<dim>::corner(1)));
            eval.reinit(points,
                        s.search.particles_meeting(box),
                        centre,
                        -1,
                        values | gradients | hessians);
            const auto &ids   = eval.particle_indices();
            double      worst = 0;
            for (unsigned int q = 0; q < points.size(); ++q)
              for (unsigned int t = 0; t < eval.basis().size(); ++t)
                {
                  const auto &a = eval.basis().exponents(t);
                  // Reproduce the unshifted monomial x^a itself.
                  double                 v = 0, v_mag = 0;
                  dealii::Tensor<1, dim> grad, grad_mag;
                  dealii::Tensor<2, dim> hess, hess_mag;
                  for (unsigned int k = 0; k < ids.size(); ++k)
                    {
                      const double pj =
                        PolynomialBasis<dim>::monomial(s.cloud.position(ids[k]),
                                                       a);
                      v += eval.value(q, k) * pj;
                      v_mag += std::abs(eval.value(q, k) * pj);
                      for (unsigned int d = 0; d < dim; ++d)
                        {
                          grad[d] += eval.gradient(q, k)[d] * pj;
                          grad_mag[d] += std::abs(eval.gradient(q, k)[d] * pj);
                          for (unsigned int e = 0; e < dim; ++e)
                            {
                              hess[d][e] += eval.hessian(q, k)[d][e] * pj;
                              hess_mag[d][e] +=
                                std::abs(eval.hessian(q, k)[d][e] * pj);
                            }
                        }
                    }
                  PolynomialBasis<dim> exact_basis(degree);
                  dealii::Tensor<1, dim>
                    exact_grad[PolynomialBasis<dim>::max_size];
                  dealii::Tensor<2, dim>
                    exact_hess[PolynomialBasis<dim>::max_size];
                  exact_basis.gradients(points[q], exact_grad);
                  exact_basis.hessians(points[q], exact_hess);
                  worst =
                    std::max(worst,
                             relative(v,
                                      PolynomialBasis<dim>::monomial(points[q],
                                                                     a),
                                      v_mag));
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      worst = std::max(worst,
                                       relative(grad[d],
                                                exact_grad[t][d],
                                                grad_mag[d]));
                      for (unsigned int e = 0; e < dim; ++e)
                        worst = std::max(worst,
                                         relative(hess[d][e],
                                                  exact_hess[t][d][e],
                                                  hess_mag[d][e]));
                    }
                }
            EXPECT_LT(worst, 1e-12)
              << to_string(type) << ' ' << to_string(shape) << " degree "
              << degree << ' ' << to_string(correction);
          }
}

TYPED_TEST(ShapeFunctionTest, DerivativesMatchCentralDifferences)
{
  constexpr int dim = TypeParam::value;
  std::mt19937  g(5);
  const double  step = 1e-5;
  for (const auto type : all_kernels)
    for (unsigned int degree = 0; degree <= 2; ++degree)
      {
        Setup<dim>                  s(type, SupportShape::ball, degree);
        ShapeFunctionEvaluator<dim> eval(s.cloud,
                                         s.kernel,
                                         {Correction::mls, degree});
        const dealii::Point<dim>    x =
          test_support::random_point<dim>(g, 0.1, 0.9);
        std::vector<dealii::Point<dim>> points{x};
        for (unsigned int d = 0; d < dim; ++d)
          {
            dealii::Point<dim> xp = x, xm = x;
            xp[d] += step;
            xm[d] -= step;
            points.push_back(xp);
            points.push_back(xm);
          }
        dealii::BoundingBox<dim> around(std::make_pair(x, x));
        around.extend(2 * step);
        const auto ids = s.search.particles_meeting(around);
        eval.reinit(points, ids, x, -1, values | gradients | hessians);
        double max_grad = 0, max_hess = 0;
        for (unsigned int k = 0; k < ids.size(); ++k)
          {
            max_grad = std::max(max_grad, eval.gradient(0, k).norm());
            max_hess = std::max(max_hess, eval.hessian(0, k).norm());
          }
        for (unsigned int k = 0; k < ids.size(); ++k)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double fd =
                (eval.value(1 + 2 * d, k) - eval.value(2 + 2 * d, k)) /
                (2 * step);
              EXPECT_NEAR(eval.gradient(0, k)[d], fd, 1e-6 * max_grad)
                << to_string(type) << " degree " << degree;
              for (unsigned int e = 0; e < dim; ++e)
                {
                  const double fd2 = (eval.gradient(1 + 2 * d, k)[e] -
                                      eval.gradient(2 + 2 * d, k)[e]) /
                                     (2 * step);
                  EXPECT_NEAR(eval.hessian(0, k)[d][e], fd2, 1e-6 * max_hess)
                    << to_string(type) << " degree " << degree;
                }
            }
      }
}

TYPED_TEST(ShapeFunctionTest, RkpmWithEqualVolumesEqualsMls)
{
  constexpr int dim = TypeParam::value;
  std::mt19937  g(9);
  for (const auto type : all_kernels)
    for (unsigned int degree = 0; degree <= 2; ++degree)
      {
        Setup<dim> s(type, SupportShape::ball, degree);
        for (unsigned int j = 0; j < s.cloud.size(); ++j)
          s.cloud.set_volume(j, 0.37);
        ShapeFunctionEvaluator<dim>     mls(s.cloud,
                                        s.kernel,
                                        {Correction::mls, degree});
        ShapeFunctionEvaluator<dim>     rk(s.cloud,
                                       s.kernel,
                                       {Correction::rkpm, degree});
        std::vector<dealii::Point<dim>> points;
        for (unsigned int q = 0; q < 6; ++q)
          points.push_back(test_support::random_point<dim>(g, 0, 1));
        dealii::BoundingBox<dim> box(
          std::make_pair(dealii::Point<dim>(), Setup<dim>::corner(1)));
        const auto         ids   = s.search.particles_meeting(box);
        const unsigned int flags = values | gradients | hessians;
        mls.reinit(points, ids, Setup<dim>::corner(0.5), 0.4, flags);
        rk.reinit(points, ids, Setup<dim>::corner(0.5), 0.4, flags);
        for (unsigned int q = 0; q < points.size(); ++q)
          for (unsigned int k = 0; k < ids.size(); ++k)
            {
              EXPECT_NEAR(mls.value(q, k), rk.value(q, k), 1e-12);
              EXPECT_NEAR((mls.gradient(q, k) - rk.gradient(q, k)).norm(),
                          0,
                          1e-11);
              EXPECT_NEAR((mls.hessian(q, k) - rk.hessian(q, k)).norm(),
                          0,
                          1e-9);
            }
      }
}

// The shifted, scaled basis makes the functions independent of the problem's
// units: the same layout at 1e-6 and 1e6 gives the same psi.
TYPED_TEST(ShapeFunctionTest, ScaleInvariant)
{
  constexpr int dim = TypeParam::value;
  for (unsigned int degree = 1; degree <= 2; ++degree)
    {
      std::vector<double> reference;
      for (const double L : {1.0, 1e-6, 1e6})
        {
          Setup<dim> s(KernelType::cubic_spline, SupportShape::ball, degree, L);
          ShapeFunctionEvaluator<dim> eval(s.cloud,
                                           s.kernel,
                                           {Correction::mls, degree});
          const dealii::Point<dim>    x   = Setup<dim>::corner(0.37 * L);
          const auto                  ids = s.search.particles_covering(x);
          eval.reinit(
            {x}, ids, Setup<dim>::corner(0.4 * L), -1, values | gradients);
          for (unsigned int k = 0; k < ids.size(); ++k)
            {
              if (L == 1.0)
                {
                  reference.push_back(eval.value(0, k));
                  reference.push_back(eval.gradient(0, k)[0]);
                }
              else
                {
                  EXPECT_NEAR(eval.value(0, k), reference[2 * k], 1e-10);
                  EXPECT_NEAR(eval.gradient(0, k)[0] * L,
                              reference[2 * k + 1],
                              1e-9);
                }
            }
          EXPECT_LT(eval.max_condition_number(), 1e6);
        }
    }
}

// FE part + particles reproduce the basis together (DESIGN §2), for any N_i.
TYPED_TEST(ShapeFunctionTest, ReproducesTogetherWithAnFePart)
{
  constexpr int dim = TypeParam::value;
  std::mt19937  g(13);
  for (unsigned int degree = 1; degree <= 2; ++degree)
    {
      Setup<dim> s(KernelType::quartic_spline, SupportShape::ball, degree);
      ShapeFunctionEvaluator<dim> eval(s.cloud,
                                       s.kernel,
                                       {Correction::mls, degree});
      ReproducedPart<dim>         fe;
      fe.node_positions = {Setup<dim>::corner(0.2), Setup<dim>::corner(0.7)};
      std::vector<dealii::Point<dim>> points;
      for (unsigned int q = 0; q < 5; ++q)
        {
          const auto x = test_support::random_point<dim>(g, 0.1, 0.9);
          points.push_back(x);
          // Arbitrary smooth "FE" functions N_i = c_i exp(-|x - x_i|^2).
          for (unsigned int i = 0; i < 2; ++i)
            {
              const auto   r = x - fe.node_positions[i];
              const double c = 0.3 + 0.2 * i;
              const double e = c * std::exp(-r.norm_square());
              fe.values.push_back(e);
              fe.gradients.push_back(-2 * e * r);
              fe.hessians.push_back(
                e * (4 * dealii::outer_product(r, r) -
                     2 * dealii::Tensor<2, dim>(
                           dealii::unit_symmetric_tensor<dim>())));
            }
        }
      dealii::BoundingBox<dim> box(
        std::make_pair(dealii::Point<dim>(), Setup<dim>::corner(1)));
      const auto ids = s.search.particles_meeting(box);
      eval.reinit(points,
                  ids,
                  Setup<dim>::corner(0.5),
                  -1,
                  values | gradients | hessians,
                  &fe);
      for (unsigned int q = 0; q < points.size(); ++q)
        for (unsigned int t = 0; t < eval.basis().size(); ++t)
          {
            const auto            &a = eval.basis().exponents(t);
            double                 v = 0;
            dealii::Tensor<1, dim> grad;
            dealii::Tensor<2, dim> hess;
            for (unsigned int i = 0; i < 2; ++i)
              {
                const double pi =
                  PolynomialBasis<dim>::monomial(fe.node_positions[i], a);
                v += fe.values[q * 2 + i] * pi;
                grad += fe.gradients[q * 2 + i] * pi;
                hess += fe.hessians[q * 2 + i] * pi;
              }
            for (unsigned int k = 0; k < ids.size(); ++k)
              {
                const double pj =
                  PolynomialBasis<dim>::monomial(s.cloud.position(ids[k]), a);
                v += eval.value(q, k) * pj;
                grad += eval.gradient(q, k) * pj;
                hess += eval.hessian(q, k) * pj;
              }
            PolynomialBasis<dim>   basis(degree);
            dealii::Tensor<1, dim> eg[PolynomialBasis<dim>::max_size];
            dealii::Tensor<2, dim> eh[PolynomialBasis<dim>::max_size];
            basis.gradients(points[q], eg);
            basis.hessians(points[q], eh);
            EXPECT_NEAR(v, PolynomialBasis<dim>::monomial(points[q], a), 1e-12);
            EXPECT_NEAR((grad - eg[t]).norm(), 0, 1e-11);
            EXPECT_NEAR((hess - eh[t]).norm(), 0, 1e-9);
          }
    }
}

// Where the FE part reproduces the basis by itself, b = 0: nothing is
// factorised and every psi vanishes (the FE band of the hybrid).
TEST(ShapeFunctionEvaluator, VanishesWhereTheFePartIsComplete)
{
  // Two nodes and too few particles: inverting M would throw.
  ParticleCloud<1> cloud;
  cloud.add(dealii::Point<1>(0.5), 0.6);
  const Kernel<1> kernel(KernelType::cubic_spline, SupportShape::ball);
  ShapeFunctionEvaluator<1> eval(cloud, kernel, {Correction::mls, 1});
  ReproducedPart<1>         fe;
  fe.node_positions = {dealii::Point<1>(0), dealii::Point<1>(1)};
  const double x    = 0.3;
  fe.values         = {1 - x, x};
  fe.gradients      = {dealii::Tensor<1, 1>({-1.}), dealii::Tensor<1, 1>({1.})};
  eval.reinit({dealii::Point<1>(x)},
              {0},
              dealii::Point<1>(0.5),
              1,
              values | gradients,
              &fe);
  EXPECT_TRUE(eval.vanishes(0));
  EXPECT_EQ(eval.value(0, 0), 0.0);
  EXPECT_EQ(eval.gradient(0, 0)[0], 0.0);
  EXPECT_EQ(eval.max_condition_number(), 0.0);
}

TEST(ShapeFunctionEvaluator, DegenerateLayoutsThrowTheDocumentedException)
{
  const Kernel<2> kernel(KernelType::cubic_spline, SupportShape::ball);
  // Collinear particles: a 2D linear basis cannot be fitted.
  ParticleCloud<2> line;
  for (unsigned int j = 0; j < 5; ++j)
    line.add(dealii::Point<2>(0.25 * j, 0.5), 0.6);
  ShapeFunctionEvaluator<2>       eval(line, kernel, {Correction::mls, 1});
  const std::vector<unsigned int> all{0, 1, 2, 3, 4};
  try
    {
      eval.reinit({dealii::Point<2>(0.5, 0.55)},
                  all,
                  dealii::Point<2>(0.5, 0.5),
                  -1,
                  values);
      FAIL() << "collinear particles must throw";
    }
  catch (const ExcSingularMomentMatrix &e)
    {
      EXPECT_GE(e.n_covering, 3u);
      EXPECT_EQ(e.n_basis, 3u);
      EXPECT_LT(e.reciprocal_condition, 1e-10);
      const std::string what = e.what();
      EXPECT_NE(what.find("0.55)"), std::string::npos) << what;
      EXPECT_NE(what.find("dilation"), std::string::npos) << what;
    }
  // Fewer covering particles than basis terms.
  ShapeFunctionEvaluator<2> quadratic(line, kernel, {Correction::mls, 2});
  EXPECT_THROW(quadratic.reinit({dealii::Point<2>(0.0, 0.5)},
                                all,
                                dealii::Point<2>(),
                                -1,
                                values),
               ExcSingularMomentMatrix);
  // A point outside every support.
  try
    {
      eval.reinit(
        {dealii::Point<2>(3, 3)}, all, dealii::Point<2>(), -1, values);
      FAIL() << "a point outside every support must throw";
    }
  catch (const ExcSingularMomentMatrix &e)
    {
      EXPECT_EQ(e.n_covering, 0u);
      EXPECT_NE(std::string(e.what()).find("No particle support covers"),
                std::string::npos);
    }
}
