#ifndef meshblend_linear_algebra_local_to_global_h
#define meshblend_linear_algebra_local_to_global_h

#include <deal.II/base/config.h>

#include <deal.II/base/types.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * Adds local matrices (and vectors) to a Trilinos system whose sparsity
     * pattern already holds their entries, with the result of
     * AffineConstraints::distribute_local_to_global, bit for bit.
     *
     * A meshfree DoF couples to some 50 others (FE_Q of degree 1: 9), so a
     * meshfree cell's local matrix has hundreds to thousands of entries, and
     * Epetra's SumIntoGlobalValues, which deal.II calls for each row, looks
     * each column up in the column map and then by binary search in the
     * row: a third of a degree-1 meshfree assembly's time. Where no DoF of
     * the local system is constrained, this class instead looks the n
     * columns up once, sorts them by their local column index, and adds
     * each locally owned row by one merge with the row's stored (sorted)
     * columns, straight into the matrix's values. Rows this rank does not
     * own, local systems with a constrained DoF and matrices whose storage
     * is not filled (FillComplete() sorts the rows) go through deal.II as
     * before. Either way each global entry receives the same additions in the
     * same order.
     *
     * Not thread-safe: one object per copier (WorkStream's copier runs on
     * one thread at a time).
     */
    class LocalToGlobal
    {
    public:
      /// Adds @p A and @p b at @p dofs to @p matrix and @p rhs.
      void
      add(const dealii::AffineConstraints<double>            &constraints,
          const dealii::FullMatrix<double>                   &A,
          const dealii::Vector<double>                       &b,
          const std::vector<dealii::types::global_dof_index> &dofs,
          dealii::TrilinosWrappers::SparseMatrix             &matrix,
          dealii::TrilinosWrappers::MPI::Vector              &rhs);

      /// Adds @p A at @p dofs to @p matrix.
      void
      add(const dealii::AffineConstraints<double>            &constraints,
          const dealii::FullMatrix<double>                   &A,
          const std::vector<dealii::types::global_dof_index> &dofs,
          dealii::TrilinosWrappers::SparseMatrix             &matrix);

      /// Local systems added by the merge, and through deal.II.
      unsigned long n_merged    = 0;
      unsigned long n_delegated = 0;

    private:
      /// Adds @p A by merging, if that applies; false if it does not.
      bool
      merge(const dealii::AffineConstraints<double>            &constraints,
            const dealii::FullMatrix<double>                   &A,
            const std::vector<dealii::types::global_dof_index> &dofs,
            dealii::TrilinosWrappers::SparseMatrix             &matrix);

      /// Per local DoF: its local row and column in the matrix, and the
      /// local DoFs by column.
      std::vector<int>                             row, column;
      std::vector<unsigned int>                    order;
      std::vector<dealii::types::global_dof_index> rhs_rows;
      std::vector<double>                          rhs_values;
    };
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
