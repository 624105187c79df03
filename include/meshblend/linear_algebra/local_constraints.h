#ifndef meshblend_linear_algebra_local_constraints_h
#define meshblend_linear_algebra_local_constraints_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * Makes @p constraints store its lines over @p relevant and its own
     * constrained DoFs only (AffineConstraints' local lines), the lines and
     * their entries unchanged; closes it.
     *
     * An AffineConstraints without local lines looks its lines up in an
     * array indexed by the global DoF number, as long as the largest
     * constrained DoF: on a distributed mesh, where a rank's boundary DoFs
     * may carry any number up to the global count, an array of global
     * length on every rank. With local lines the array is as long as the
     * rank's own set. Every DoF the rank asks about (is_constrained, the
     * local-to-global distribution of its cells) must lie in @p relevant.
     */
    void
    localize_constraints(const dealii::IndexSet            &relevant,
                         dealii::AffineConstraints<double> &constraints);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
