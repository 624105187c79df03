#ifndef meshblend_meshfree_point_system_h
#define meshblend_meshfree_point_system_h

// The evaluator's small dense systems, shared by its two units
// (shape_function_evaluator.cc and shape_function_evaluator_batched.cc);
// private to them.

#include <meshblend/meshfree/shape_function_evaluator.h>

#include <Eigen/Dense>

namespace meshblend
{
  namespace Meshfree
  {
    namespace internal
    {
      constexpr int max_terms = PolynomialBasis<3>::max_size;
      // Fixed maximum sizes: Eigen keeps these on the stack.
      using Matrix = Eigen::
        Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_terms, max_terms>;
      using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_terms, 1>;

      /// b(x) counts as zero below this (its first entry is 1 without FE).
      constexpr double vanishing_tolerance = 1e-12;

      /// alpha = M^-1 b and its derivatives (from M alpha = b) at a point.
      template <int dim, typename PointSystem>
      void
      solve_coefficients(const bool   want_gradients,
                         const bool   want_hessians,
                         PointSystem &s)
      {
        s.alpha = s.ldlt.solve(s.b);
        if (want_gradients)
          for (unsigned int d = 0; d < dim; ++d)
            s.dalpha[d] = s.ldlt.solve(s.db[d] - s.dM[d] * s.alpha);
        if (want_hessians)
          for (unsigned int d = 0; d < dim; ++d)
            for (unsigned int e = d; e < dim; ++e)
              s.d2alpha[d][e] =
                s.ldlt.solve(s.d2b[d][e] - s.dM[d] * s.dalpha[e] -
                             s.dM[e] * s.dalpha[d] - s.d2M[d][e] * s.alpha);
      }



    } // namespace internal



    /// The small dense systems of one evaluation point: the target basis
    /// b(x) (minus the reproduced FE part) and the moment matrix M with
    /// their derivatives, and M's factorization.
    template <int dim>
    struct ShapeFunctionEvaluator<dim>::PointSystem
    {
      internal::Vector              b, db[dim], d2b[dim][dim];
      internal::Matrix              M, dM[dim], d2M[dim][dim];
      Eigen::LDLT<internal::Matrix> ldlt;
      internal::Vector              alpha, dalpha[dim], d2alpha[dim][dim];
    };



  } // namespace Meshfree
} // namespace meshblend

#endif
