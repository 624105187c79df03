#ifndef meshblend_linear_algebra_compensated_residual_h
#define meshblend_linear_algebra_compensated_residual_h

#include <deal.II/base/config.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * r = b - A x, every entry as accurate as if computed in twice the
     * double precision and then rounded (Ogita, Rump & Oishi 2005, Dot2:
     * each product split exactly by a fused multiply-add, each sum by
     * Knuth's TwoSum, the errors summed beside).
     *
     * A direct solve leaves a solution whose error is about cond(A) times
     * the unit round-off: on a matrix of condition 1e8 (high contrast,
     * nearly incompressible material, thin beams) the eighth digit
     * depends on the pivot order, which another number of ranks changes.
     * Iterative refinement with this residual removes that error down to
     * the rounding of x itself (solve_direct), because the residual no
     * longer carries the round-off of the double-precision product, which
     * is as large as the residual it should measure.
     *
     * On several ranks x is read at the matrix's column map (the ghost
     * entries its rows reach), imported by the matrix's own importer.
     */
    void
    compensated_residual(const dealii::TrilinosWrappers::SparseMatrix &A,
                         const dealii::TrilinosWrappers::MPI::Vector  &x,
                         const dealii::TrilinosWrappers::MPI::Vector  &b,
                         dealii::TrilinosWrappers::MPI::Vector        &r);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
