#ifndef meshblend_linear_algebra_sum_over_holders_h
#define meshblend_linear_algebra_sum_over_holders_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <vector>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * Sums, over the ranks, per-DoF values that several ranks hold: each
     * rank holds @p block values for each DoF of @p held (values[block * k
     * + j] for the k-th element of @p held), its share of a sum over cells
     * (VCI's moments, integrated over the rank's own cells). Afterwards
     * every rank holds the totals of its DoFs.
     *
     * This is the distributed mesh's replacement of an all-reduce over
     * every DoF: the shares travel to the DoF's owner (@p owned, the
     * space's locally owned DoFs, a partition of all DoFs over the ranks)
     * through a writable ghosted Trilinos vector (compress with add), and
     * the totals come back as ghost values, so a rank sends and stores its
     * own DoFs' values only, never a vector of every DoF.
     */
    void
    sum_over_holders(const dealii::IndexSet &owned,
                     const dealii::IndexSet &held,
                     unsigned int            block,
                     MPI_Comm                communicator,
                     std::vector<double>    &values);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
