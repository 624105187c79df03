#include <deal.II/base/index_set.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <meshblend/linear_algebra/compensated_residual.h>
#include <meshblend/linear_algebra/linear_solver.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace meshblend;

namespace
{
  /// A dense symmetric positive definite matrix of condition 1e9,
  /// Q diag(1 ... 1e-9) Q^T with Q the product of two Householder
  /// reflections of random vectors, its rows and columns numbered by
  /// @p number, and b = A 1. (Sparse matrices of that condition from
  /// finite elements, such as a 1D Laplacian of contrast 1e4, are
  /// factorised too accurately to show the effect.)
  void
  ill_conditioned_system(const std::vector<unsigned int>        &number,
                         dealii::TrilinosWrappers::SparseMatrix &A,
                         dealii::TrilinosWrappers::MPI::Vector  &b)
  {
    const unsigned int                     n = number.size();
    std::mt19937                           random(1);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    dealii::FullMatrix<double>             Q(n, n);
    for (unsigned int i = 0; i < n; ++i)
      Q(i, i) = 1.;
    for (unsigned int k = 0; k < 2; ++k)
      {
        std::vector<double> v(n);
        double              norm = 0;
        for (auto &vi : v)
          {
            vi = uniform(random);
            norm += vi * vi;
          }
        for (auto &vi : v)
          vi /= std::sqrt(norm);
        // Q <- Q (I - 2 v v^T)
        for (unsigned int i = 0; i < n; ++i)
          {
            double qv = 0;
            for (unsigned int j = 0; j < n; ++j)
              qv += Q(i, j) * v[j];
            for (unsigned int j = 0; j < n; ++j)
              Q(i, j) -= 2 * qv * v[j];
          }
      }
    dealii::DynamicSparsityPattern dsp(n, n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        dsp.add(i, j);
    A.reinit(dsp);
    b.reinit(dealii::complete_index_set(n), MPI_COMM_SELF);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = i; j < n; ++j)
        {
          double a = 0;
          for (unsigned int k = 0; k < n; ++k)
            a += Q(i, k) * std::pow(10., -9. * k / (n - 1)) * Q(j, k);
          A.set(number[i], number[j], a);
          A.set(number[j], number[i], a);
          b[number[i]] += a;
          if (j != i)
            b[number[j]] += a;
        }
    A.compress(dealii::VectorOperation::insert);
    b.compress(dealii::VectorOperation::add);
  }



  /// The solution at node i of the system numbered by @p number.
  std::vector<double>
  solve(const std::vector<unsigned int> &number,
        const std::string               &direct,
        const unsigned int               refinement_steps,
        unsigned int                    &steps_taken)
  {
    dealii::TrilinosWrappers::SparseMatrix A;
    dealii::TrilinosWrappers::MPI::Vector  b;
    ill_conditioned_system(number, A, b);
    dealii::TrilinosWrappers::MPI::Vector x(b);
    x = 0;
    LinearAlgebra::SolverSettings settings;
    settings.type             = "direct";
    settings.direct           = direct;
    settings.refinement_steps = refinement_steps;
    steps_taken = LinearAlgebra::solve(A, x, b, settings).refinement_steps;
    std::vector<double> by_node(number.size());
    for (unsigned int i = 0; i < number.size(); ++i)
      by_node[i] = x[number[i]];
    return by_node;
  }

  double
  largest_relative_difference(const std::vector<double> &a,
                              const std::vector<double> &b)
  {
    double difference = 0, size = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      {
        difference = std::max(difference, std::abs(a[i] - b[i]));
        size       = std::max(size, std::abs(a[i]));
      }
    return difference / size;
  }
} // namespace

// With b = fl(A x), the exact residual b - A x is minus the rounding error
// of each product, which the plain residual computes as zero. The
// compensated residual gets it to the last bit (A diagonal: 3, times
// 1 + 2^-30 on every other row; x = 1/3).
TEST(CompensatedResidual, SeesTheRoundingOfTheRightHandSide)
{
  const unsigned int             n = 8;
  dealii::DynamicSparsityPattern dsp(n, n);
  for (unsigned int i = 0; i < n; ++i)
    dsp.add(i, i);
  dealii::TrilinosWrappers::SparseMatrix A;
  A.reinit(dsp);
  dealii::TrilinosWrappers::MPI::Vector x(dealii::complete_index_set(n),
                                          MPI_COMM_SELF),
    b(x), r(x);
  for (unsigned int i = 0; i < n; ++i)
    {
      const double a = 3. * (i % 2 ? 1. + std::ldexp(1., -30) : 1.);
      A.set(i, i, a);
      x[i] = 1. / 3.;
      b[i] = a * x[i];
    }
  A.compress(dealii::VectorOperation::insert);
  x.compress(dealii::VectorOperation::insert);
  b.compress(dealii::VectorOperation::insert);
  LinearAlgebra::compensated_residual(A, x, b, r);
  unsigned int nonzero = 0;
  for (unsigned int i = 0; i < n; ++i)
    {
      const double a = A.el(i, i);
      const double exact =
        b[i] - std::fma(a, x[i], 0.) - std::fma(a, x[i], -(a * x[i]));
      EXPECT_EQ(r[i], exact) << "row " << i;
      nonzero += exact != 0. ? 1 : 0;
    }
  EXPECT_GT(nonzero, 0u);

  // A sum that a plain (or fma-only) residual loses: b = 1, the row
  // [1e-17, 1] and x = (1, 1) leave -1e-17, which only the TwoSum error
  // of 1 - 1e-17 carries.
  dealii::DynamicSparsityPattern full(2, 2);
  for (unsigned int i = 0; i < 2; ++i)
    for (unsigned int j = 0; j < 2; ++j)
      full.add(i, j);
  dealii::TrilinosWrappers::SparseMatrix B;
  B.reinit(full);
  B.set(0, 0, 1e-17);
  B.set(0, 1, 1.);
  B.set(1, 0, 1.);
  B.set(1, 1, 1e-17);
  B.compress(dealii::VectorOperation::insert);
  dealii::TrilinosWrappers::MPI::Vector y(dealii::complete_index_set(2),
                                          MPI_COMM_SELF),
    c(y), s(y);
  y = 1.;
  c = 1.;
  LinearAlgebra::compensated_residual(B, y, c, s);
  EXPECT_EQ(s[0], -1e-17);
  EXPECT_EQ(s[1], -1e-17);
}

// A direct solve's digits depend on the pivot order: the same system in
// two numberings differs by about cond(A) * 1e-16. Iterative refinement
// with compensated residuals brings both to the solution's last digits
// (here within 4 ulps of the largest entry), which is what lets a run on
// several ranks repeat the serial run's digits. Both Amesos solvers.
TEST(DirectSolver, RefinementMakesTheSolutionIndependentOfTheNumbering)
{
  const unsigned int        n = 61;
  std::vector<unsigned int> natural(n), shuffled(n);
  for (unsigned int i = 0; i < n; ++i)
    {
      natural[i]  = i;
      shuffled[i] = (7 * i + 3) % n; // 7 and 61 are coprime
    }
  for (const std::string direct : {"mumps", "klu"})
    {
      unsigned int steps  = 0;
      const auto   plain  = solve(natural, direct, 0, steps);
      const auto   plain2 = solve(shuffled, direct, 0, steps);
      EXPECT_EQ(steps, 0u);
      const auto refined  = solve(natural, direct, 5, steps);
      const auto refined2 = solve(shuffled, direct, 5, steps);
      EXPECT_GT(steps, 0u) << direct;
      const double before = largest_relative_difference(plain, plain2);
      const double after  = largest_relative_difference(refined, refined2);
      EXPECT_GT(before, 1e-12) << direct << ": the numberings must differ";
      EXPECT_LT(after, 4 * std::numeric_limits<double>::epsilon()) << direct;
      std::cout << direct << ": numberings differ by " << before
                << " unrefined, " << after << " refined (" << steps
                << " steps)\n";
    }
}
