#include <deal.II/base/exceptions.h>

#include <meshblend/linear_algebra/compensated_residual.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Import.h>
#include <Epetra_Vector.h>
#include <cmath>

namespace meshblend
{
  namespace LinearAlgebra
  {
    void
    compensated_residual(const dealii::TrilinosWrappers::SparseMatrix &A,
                         const dealii::TrilinosWrappers::MPI::Vector  &x,
                         const dealii::TrilinosWrappers::MPI::Vector  &b,
                         dealii::TrilinosWrappers::MPI::Vector        &r)
    {
      const Epetra_CrsMatrix &matrix = A.trilinos_matrix();
      const Epetra_Vector    &xv     = *x.trilinos_vector()(0);
      const Epetra_Vector    &bv     = *b.trilinos_vector()(0);
      AssertThrow(matrix.RowMap().SameAs(bv.Map()) &&
                    matrix.DomainMap().SameAs(xv.Map()),
                  dealii::ExcInternalError());
      r.reinit(b, true);
      Epetra_Vector &rv = *r.trilinos_vector()(0);

      // x at the columns the rows reach (its own entries in serial).
      const Epetra_Import *importer = matrix.Importer();
      Epetra_Vector        columns(matrix.ColMap());
      if (importer != nullptr)
        AssertThrow(columns.Import(xv, *importer, Insert) == 0,
                    dealii::ExcInternalError());
      const Epetra_Vector &xc = importer != nullptr ? columns : xv;

      for (int row = 0; row < matrix.NumMyRows(); ++row)
        {
          int     n       = 0;
          double *values  = nullptr;
          int    *indices = nullptr;
          matrix.ExtractMyRowView(row, n, values, indices);
          // s + c = b_i - sum_j a_ij x_j, with c the running error.
          double s = bv[row], c = 0;
          for (int k = 0; k < n; ++k)
            {
              const double p  = -values[k] * xc[indices[k]];
              const double pe = std::fma(-values[k], xc[indices[k]], -p);
              const double t  = s + p;
              const double z  = t - s;
              c += (s - (t - z)) + (p - z) + pe;
              s = t;
            }
          rv[row] = s + c;
        }
    }
  } // namespace LinearAlgebra
} // namespace meshblend
