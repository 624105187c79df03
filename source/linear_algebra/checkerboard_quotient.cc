#include <deal.II/base/exceptions.h>

#include <meshblend/linear_algebra/checkerboard_quotient.h>

#include <cmath>
#include <limits>

namespace meshblend
{
  namespace LinearAlgebra
  {
    double
    checkerboard_quotient(const dealii::TrilinosWrappers::SparseMatrix &A,
                          const dealii::TrilinosWrappers::MPI::Vector  &pattern,
                          const unsigned int iterations)
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      dealii::TrilinosWrappers::MPI::Vector scaling(pattern), x(pattern),
        y(pattern);
      // D^-1/2, 0 on empty rows.
      for (const auto i : scaling.locally_owned_elements())
        {
          const double d = A.diag_element(i);
          scaling(i)     = d > 0 ? 1. / std::sqrt(d) : 0.;
        }
      scaling.compress(dealii::VectorOperation::insert);

      // c^T A c / c^T D c = z^T S z / z^T z with S = D^-1/2 A D^-1/2 and
      // z = D^1/2 c.
      A.vmult(y, pattern);
      double energy = pattern * y, diagonal = 0;
      for (const auto i : pattern.locally_owned_elements())
        if (scaling(i) > 0)
          diagonal += pattern(i) * pattern(i) / (scaling(i) * scaling(i));
      diagonal =
        dealii::Utilities::MPI::sum(diagonal, pattern.get_mpi_communicator());
      if (!(diagonal > 0))
        return nan;

      // The power iteration on S from a vector with every row in it.
      for (const auto i : x.locally_owned_elements())
        x(i) = scaling(i) > 0 ? 1. + 0.5 * std::sin(1. + 7. * i) : 0.;
      x.compress(dealii::VectorOperation::insert);
      x /= x.l2_norm();
      dealii::TrilinosWrappers::MPI::Vector t(pattern);
      double                                lambda = 0;
      for (unsigned int k = 0; k < iterations; ++k)
        {
          t = x;
          t.scale(scaling);
          A.vmult(y, t);
          y.scale(scaling);
          lambda            = x * y;
          const double norm = y.l2_norm();
          if (!(norm > 0))
            return nan;
          x = y;
          x /= norm;
        }
      if (!(lambda > 0))
        return nan;
      return energy / diagonal / lambda;
    }
  } // namespace LinearAlgebra
} // namespace meshblend
