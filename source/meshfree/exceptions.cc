#include <meshblend/meshfree/exceptions.h>

#include <ostream>

namespace meshblend
{
  namespace Meshfree
  {
    ExcSingularMomentMatrix::ExcSingularMomentMatrix(
      std::string        point,
      std::string        context,
      const unsigned int n_covering,
      const unsigned int n_basis,
      const unsigned int degree,
      const double       eigenvalue_ratio,
      const double       reciprocal_condition)
        : n_covering(n_covering)
        , n_basis(n_basis)
        , eigenvalue_ratio(eigenvalue_ratio)
        , reciprocal_condition(reciprocal_condition)
        , point(std::move(point))
        , context(std::move(context))
        , degree(degree)
    {}



    void
    ExcSingularMomentMatrix::print_info(std::ostream &out) const
    {
      out << "    The meshfree moment matrix cannot be inverted at the point ("
          << point << ")";
      if (!context.empty())
        out << " [" << context << "]";
      out << ".\n";
      if (n_covering == 0)
        out << "    No particle support covers this point.\n";
      else
        out << "    " << n_covering << " particle support"
            << (n_covering == 1 ? " covers" : "s cover") << " it; the degree-"
            << degree << " basis has " << n_basis
            << " terms and needs at least that many particles in general "
               "position.\n"
            << "    Smallest/largest eigenvalue of M: " << eigenvalue_ratio
            << ", reciprocal condition number: " << reciprocal_condition
            << ".\n";
      out << "    What to change: increase the support dilation (on a lattice "
             "next to an FE band, at least 2.5 for degree 1 and 3.5 for "
             "degree 2), add particles where the supports are thin, or lower "
             "the basis degree.\n";
    }
  } // namespace Meshfree
} // namespace meshblend
