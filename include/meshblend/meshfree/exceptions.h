#ifndef meshblend_meshfree_exceptions_h
#define meshblend_meshfree_exceptions_h

#include <deal.II/base/config.h>

#include <deal.II/base/exceptions.h>

#include <string>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * Thrown when the moment matrix M(x) at an evaluation point cannot be
     * inverted reliably: fewer covering particles than basis terms, particles
     * in a degenerate layout (collinear for a 2D linear basis), or a point
     * outside every support. The message says where, how bad, and what to
     * change, because the user caused it through the dilation, the particle
     * layout or the basis degree.
     */
    class ExcSingularMomentMatrix : public dealii::ExceptionBase
    {
    public:
      ExcSingularMomentMatrix(std::string  point,
                              std::string  context,
                              unsigned int n_covering,
                              unsigned int n_basis,
                              unsigned int degree,
                              double       eigenvalue_ratio,
                              double       reciprocal_condition);

      void
      print_info(std::ostream &out) const override;

      /// Covering particles at the point.
      unsigned int n_covering;
      /// Terms of the polynomial basis (the minimum number of particles).
      unsigned int n_basis;
      /// Smallest over largest eigenvalue of M (0 when nothing covers).
      double eigenvalue_ratio;
      /// Reciprocal condition number estimate of M.
      double reciprocal_condition;

    private:
      std::string  point;
      std::string  context;
      unsigned int degree;
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
