#include <meshblend/meshfree/ball_weights.h>
#include <meshblend/meshfree/batched_products.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

#include <algorithm>
#include <type_traits>

#include "point_system.h"

// The batched path of ShapeFunctionEvaluator::reinit(): MLS on ball
// supports, values and gradients, every point of a cell at once.

namespace meshblend
{
  namespace Meshfree
  {
    using internal::Matrix;
    using internal::solve_coefficients;
    using internal::Vector;



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::prepare_batch()
    {
      const unsigned int n = particle_ids.size(), m = poly.size();
      batch_positions.resize(dim * n);
      batch_radii.resize(dim * n);
      batch_basis.resize(m * n);
      batch_products.resize(m * (m + 1) / 2 * n);
      batch_weights.resize((3 + dim) * n);
      for (unsigned int k = 0; k < n; ++k)
        {
          const unsigned int j = particle_ids[k];
          for (unsigned int d = 0; d < dim; ++d)
            {
              batch_positions[d * n + k] = cloud.position(j)[d];
              batch_radii[d * n + k]     = cloud.radii(j)[d];
            }
          for (unsigned int a = 0; a < m; ++a)
            batch_basis[a * n + k] = p_particles[k * m + a];
        }
      unsigned int pair = 0;
      for (unsigned int a = 0; a < m; ++a)
        for (unsigned int c = 0; c <= a; ++c, ++pair)
          for (unsigned int k = 0; k < n; ++k)
            batch_products[pair * n + k] =
              batch_basis[a * n + k] * batch_basis[c * n + k];
    }



    namespace
    {
      /**
       * alpha and dalpha_d at one point for a basis of M terms known at
       * compile time (Eigen's fixed-size types: the factorization and the
       * solves unrolled, nothing on the heap), from the moment sums
       * sums[pair * stride + column] and the target basis
       * targets[column * M + a]; the coefficients into
       * coefficients[column * M + a]. False where M is singular or covered
       * by fewer particles than terms (the caller then reports it), as in
       * factor_moment_matrix(). The fixed-size factorization rounds
       * differently from the dynamic one, so right at the threshold of the
       * reciprocal condition the two may disagree; where this one refuses,
       * the dynamic one decides.
       */
      template <int dim, int M>
      bool
      fixed_size_coefficients(const double *const sums,
                              const std::size_t   stride,
                              const unsigned int  n_columns,
                              const double *const targets,
                              const unsigned int  n_cover,
                              const double        min_reciprocal_condition,
                              double *const       coefficients,
                              double             &rcond)
      {
        using FixedMatrix = Eigen::Matrix<double, M, M>;
        using FixedVector = Eigen::Matrix<double, M, 1>;
        if (n_cover < M)
          return false;
        FixedMatrix  moments[1 + dim];
        unsigned int pair = 0;
        for (unsigned int a = 0; a < M; ++a)
          for (unsigned int c = 0; c <= a; ++c, ++pair)
            for (unsigned int column = 0; column < n_columns; ++column)
              moments[column](a, c) = moments[column](c, a) =
                sums[pair * stride + column];
        const Eigen::LDLT<FixedMatrix> ldlt(moments[0]);
        const auto                     pivots = ldlt.vectorD().cwiseAbs();
        rcond = std::min(ldlt.rcond(), pivots.minCoeff() / pivots.maxCoeff());
        if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
            !(rcond >= min_reciprocal_condition))
          return false;
        const FixedVector alpha =
          ldlt.solve(Eigen::Map<const FixedVector>(targets));
        Eigen::Map<FixedVector> out(coefficients);
        out = alpha;
        for (unsigned int d = 0; d + 1 < n_columns; ++d)
          {
            Eigen::Map<FixedVector> out_d(coefficients + (1 + d) * M);
            out_d =
              ldlt.solve(Eigen::Map<const FixedVector>(targets + (1 + d) * M) -
                         moments[1 + d] * alpha);
          }
        return true;
      }
    } // namespace



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::batched_reinit(
      const std::vector<dealii::Point<dim>> &points,
      const dealii::Point<dim>              &centre,
      const double                           scale,
      const bool                             want_gradients,
      const ReproducedPart<dim>             *reproduced)
    {
      const unsigned int n = particle_ids.size(), m = poly.size();
      const unsigned int n_pairs   = m * (m + 1) / 2;
      const unsigned int n_columns = want_gradients ? 1 + dim : 1;
      const std::size_t  n_rows    = n_columns * n_q;
      const std::size_t  block     = BatchedProducts::row_block;
      const std::size_t  padded    = (n_rows + block - 1) / block * block;
      batch_point_weights.resize(n_q * n_columns * n);
      batch_targets.resize(n_q * n_columns * m);
      batch_cell_weights.resize(n * padded);
      batch_sums.resize(n_pairs * padded);
      batch_coefficients.assign(n_rows * m, 0.);
      batch_combined.resize(n_rows * n);

      batched_weights(points, centre, scale, want_gradients, reproduced);
      BatchedProducts::transpose(n_rows,
                                 n,
                                 batch_point_weights.data(),
                                 padded,
                                 batch_cell_weights.data());
      BatchedProducts::moment_sums(n_pairs,
                                   n,
                                   padded,
                                   batch_products.data(),
                                   batch_cell_weights.data(),
                                   batch_sums.data());
      for (unsigned int q = 0; q < n_q; ++q)
        if (!point_vanishes[q])
          batched_coefficients(points[q], q, n_columns, padded);
      BatchedProducts::combine(n_rows,
                               m,
                               n,
                               batch_coefficients.data(),
                               batch_basis.data(),
                               batch_combined.data());
      batched_shape_functions(want_gradients);
    }



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::batched_weights(
      const std::vector<dealii::Point<dim>> &points,
      const dealii::Point<dim>              &centre,
      const double                           scale,
      const bool                             want_gradients,
      const ReproducedPart<dim>             *reproduced)
    {
      const unsigned int n = particle_ids.size(), m = poly.size();
      const unsigned int n_columns = want_gradients ? 1 + dim : 1;
      PointSystem        s;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          point_vanishes[q] = !target_basis(
            q, points[q], centre, scale, want_gradients, false, reproduced, s);
          for (unsigned int column = 0; column < n_columns; ++column)
            {
              const Vector &target = column == 0 ? s.b : s.db[column - 1];
              for (unsigned int a = 0; a < m; ++a)
                batch_targets[(q * n_columns + column) * m + a] =
                  point_vanishes[q] ? 0. : target[a];
            }
          if (!point_vanishes[q])
            covering[q] = ball_weights(kernel,
                                       want_gradients,
                                       points[q],
                                       n,
                                       batch_positions.data(),
                                       batch_radii.data(),
                                       batch_weights.data());
          double *const weights = &batch_point_weights[q * n_columns * n];
          for (unsigned int i = 0; i < n_columns * n; ++i)
            weights[i] = point_vanishes[q] ? 0. : batch_weights[i];
        }
    }



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::batched_coefficients(
      const dealii::Point<dim> &x,
      const unsigned int        q,
      const unsigned int        n_columns,
      const std::size_t         stride)
    {
      const unsigned int  m            = poly.size();
      const double *const sums         = &batch_sums[q * n_columns];
      const double *const targets      = &batch_targets[q * n_columns * m];
      double *const       coefficients = &batch_coefficients[q * n_columns * m];
      double              rcond        = 0;
      const auto          fixed        = [&](auto size) {
        return fixed_size_coefficients<dim, decltype(size)::value>(
          sums,
          stride,
          n_columns,
          targets,
          covering[q],
          data.min_reciprocal_condition,
          coefficients,
          rcond);
      };
      using std::integral_constant;
      const bool solved = m == 3    ? fixed(integral_constant<int, 3>())
                          : m == 4  ? fixed(integral_constant<int, 4>())
                          : m == 6  ? fixed(integral_constant<int, 6>())
                          : m == 10 ? fixed(integral_constant<int, 10>())
                                    : false;
      if (solved)
        {
          worst_condition = std::max(worst_condition, 1. / rcond);
          fewest_covering = std::min(fewest_covering, covering[q]);
          return;
        }
      // Other sizes, and the singular case with its message.
      PointSystem s;
      s.M.resize(m, m);
      s.b.resize(m);
      for (unsigned int d = 0; d + 1 < n_columns; ++d)
        {
          s.dM[d].resize(m, m);
          s.db[d].resize(m);
        }
      for (unsigned int a = 0; a < m; ++a)
        {
          s.b[a] = targets[a];
          for (unsigned int d = 0; d + 1 < n_columns; ++d)
            s.db[d][a] = targets[(1 + d) * m + a];
        }
      unsigned int pair = 0;
      for (unsigned int a = 0; a < m; ++a)
        for (unsigned int c = 0; c <= a; ++c, ++pair)
          {
            s.M(a, c) = s.M(c, a) = sums[pair * stride];
            for (unsigned int d = 0; d + 1 < n_columns; ++d)
              s.dM[d](a, c) = s.dM[d](c, a) = sums[pair * stride + 1 + d];
          }
      factor_moment_matrix(x, covering[q], s);
      solve_coefficients<dim>(n_columns > 1, false, s);
      for (unsigned int column = 0; column < n_columns; ++column)
        {
          const Vector &c = column == 0 ? s.alpha : s.dalpha[column - 1];
          for (unsigned int a = 0; a < m; ++a)
            coefficients[column * m + a] = c[a];
        }
    }



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::batched_shape_functions(
      const bool want_gradients)
    {
      const unsigned int n         = particle_ids.size();
      const unsigned int n_columns = want_gradients ? 1 + dim : 1;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          if (point_vanishes[q])
            continue;
          const double *const weight = &batch_point_weights[q * n_columns * n];
          const double *const pa     = &batch_combined[q * n_columns * n];
          double *const       values = &psi[q * n];
          for (unsigned int k = 0; k < n; ++k)
            values[k] = weight[k] > 0 ? weight[k] * pa[k] : 0.;
          if (!want_gradients)
            continue;
          dealii::Tensor<1, dim> *const gradients = &grad_psi[q * n];
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double *const dweight = weight + (1 + d) * n;
              const double *const pda     = pa + (1 + d) * n;
              for (unsigned int k = 0; k < n; ++k)
                gradients[k][d] =
                  weight[k] > 0 ? dweight[k] * pa[k] + weight[k] * pda[k] : 0.;
            }
        }
    }



    // The members defined here (the class itself is instantiated with
    // the rest of it in shape_function_evaluator.cc).
#define MESHBLEND_INSTANTIATE_BATCHED(dim)                                \
  template void ShapeFunctionEvaluator<dim>::prepare_batch();             \
  template void ShapeFunctionEvaluator<dim>::batched_reinit(              \
    const std::vector<dealii::Point<dim>> &,                              \
    const dealii::Point<dim> &,                                           \
    double,                                                               \
    bool,                                                                 \
    const ReproducedPart<dim> *);                                         \
  template void ShapeFunctionEvaluator<dim>::batched_weights(             \
    const std::vector<dealii::Point<dim>> &,                              \
    const dealii::Point<dim> &,                                           \
    double,                                                               \
    bool,                                                                 \
    const ReproducedPart<dim> *);                                         \
  template void ShapeFunctionEvaluator<dim>::batched_coefficients(        \
    const dealii::Point<dim> &, unsigned int, unsigned int, std::size_t); \
  template void ShapeFunctionEvaluator<dim>::batched_shape_functions(bool);
    MESHBLEND_INSTANTIATE_BATCHED(1)
    MESHBLEND_INSTANTIATE_BATCHED(2)
    MESHBLEND_INSTANTIATE_BATCHED(3)
#undef MESHBLEND_INSTANTIATE_BATCHED
  } // namespace Meshfree
} // namespace meshblend
