#ifndef meshblend_linear_algebra_checkerboard_quotient_h
#define meshblend_linear_algebra_checkerboard_quotient_h

#include <deal.II/base/config.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * How much energy the matrix @p A gives the node-to-node pattern
     * @p pattern (Spaces::checkerboard_signs, 0 on rows to leave out),
     * against the most it gives any vector, both measured as a Jacobi or
     * Chebyshev smoother sees them:
     *
     *   q = (c^T A c / c^T D c) / lambda_max(D^-1 A),
     *
     * with D the diagonal of A. For FE_Q the checkerboard is the
     * highest mode and q is about 1; a smoother damps what has a q near 1.
     * The MLS functions of a wide support give it almost nothing (q about
     * 2e-5 for the cubic spline at dilation 2.5, about 1e-2 for Wendland
     * C2; SOLVER-NOTES), so neither the smoother nor the AMG's coarse
     * space reaches it and CG needs hundreds of iterations.
     *
     * lambda_max comes from @p iterations steps of the power iteration on
     * the scaling D^-1/2 A D^-1/2 (for a symmetric A its Rayleigh quotient,
     * a lower bound that errs by a few per cent, so q errs high by as
     * much; with VCI's non-symmetric A an estimate of the same order).
     * NaN if the pattern is zero on every row.
     */
    double
    checkerboard_quotient(const dealii::TrilinosWrappers::SparseMatrix &A,
                          const dealii::TrilinosWrappers::MPI::Vector  &pattern,
                          unsigned int iterations = 40);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
