#include <meshblend/linear_algebra/local_to_global.h>

#include <Epetra_CrsMatrix.h>
#include <algorithm>
#include <numeric>

namespace meshblend
{
  namespace LinearAlgebra
  {
    bool
    LocalToGlobal::merge(
      const dealii::AffineConstraints<double>            &constraints,
      const dealii::FullMatrix<double>                   &A,
      const std::vector<dealii::types::global_dof_index> &dofs,
      dealii::TrilinosWrappers::SparseMatrix             &matrix)
    {
      const Epetra_CrsMatrix &E = matrix.trilinos_matrix();
      // FillComplete() sorts every row's column indices (local ones).
      if (!E.Filled())
        return false;
      const unsigned int n = dofs.size();
      row.resize(n);
      column.resize(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          row[k]    = E.RowMap().LID(int(dofs[k]));
          column[k] = E.ColMap().LID(int(dofs[k]));
          if (row[k] < 0 || column[k] < 0 ||
              constraints.is_constrained(dofs[k]))
            return false;
        }
      order.resize(n);
      std::iota(order.begin(), order.end(), 0u);
      std::sort(order.begin(),
                order.end(),
                [&](unsigned int a, unsigned int b) {
                  return column[a] < column[b];
                });
      // A DoF twice in the list: deal.II sums its rows first.
      for (unsigned int k = 1; k < n; ++k)
        if (column[order[k]] == column[order[k - 1]])
          return false;
      for (unsigned int i = 0; i < n; ++i)
        {
          int     n_stored = 0;
          double *values   = nullptr;
          int    *indices  = nullptr;
          E.ExtractMyRowView(row[i], n_stored, values, indices);
          int p = 0;
          for (unsigned int k = 0; k < n; ++k)
            {
              const int c = column[order[k]];
              while (p < n_stored && indices[p] < c)
                ++p;
              const double a = A(i, order[k]);
              // As deal.II: zeros are not added (x + 0 is x, but -0 + 0 is
              // not -0), so the pattern may leave out pairs of functions
              // that share no integration point (Spaces::sparsity).
              if (a == 0.)
                continue;
              AssertThrow(p < n_stored && indices[p] == c,
                          dealii::ExcMessage(
                            "A local matrix entry lies outside the sparsity "
                            "pattern (internal error: the pattern and the "
                            "assembly disagree on a cell's DoFs)."));
              values[p] += a;
            }
        }
      return true;
    }



    void
    LocalToGlobal::add(const dealii::AffineConstraints<double> &constraints,
                       const dealii::FullMatrix<double>        &A,
                       const dealii::Vector<double>            &b,
                       const std::vector<dealii::types::global_dof_index> &dofs,
                       dealii::TrilinosWrappers::SparseMatrix &matrix,
                       dealii::TrilinosWrappers::MPI::Vector  &rhs)
    {
      if (!merge(constraints, A, dofs, matrix))
        {
          ++n_delegated;
          constraints.distribute_local_to_global(A, b, dofs, matrix, rhs);
          return;
        }
      ++n_merged;
      // The right-hand side's non-zero entries in one call, as deal.II
      // writes them; every row is owned and listed once, so each entry
      // gets one addition, in any order.
      rhs_rows.clear();
      rhs_values.clear();
      for (unsigned int k = 0; k < dofs.size(); ++k)
        if (b(k) != 0.)
          {
            rhs_rows.push_back(dofs[k]);
            rhs_values.push_back(b(k));
          }
      rhs.add(rhs_rows, rhs_values);
    }



    void
    LocalToGlobal::add(const dealii::AffineConstraints<double> &constraints,
                       const dealii::FullMatrix<double>        &A,
                       const std::vector<dealii::types::global_dof_index> &dofs,
                       dealii::TrilinosWrappers::SparseMatrix &matrix)
    {
      if (merge(constraints, A, dofs, matrix))
        ++n_merged;
      else
        {
          ++n_delegated;
          constraints.distribute_local_to_global(A, dofs, matrix);
        }
    }
  } // namespace LinearAlgebra
} // namespace meshblend
