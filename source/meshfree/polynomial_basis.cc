#include <deal.II/base/exceptions.h>

#include <meshblend/meshfree/polynomial_basis.h>

namespace meshblend
{
  namespace Meshfree
  {
    namespace
    {
      /// y^n, with y^0 = 1 also for y = 0.
      inline double
      power(const double y, const unsigned int n)
      {
        double r = 1;
        for (unsigned int i = 0; i < n; ++i)
          r *= y;
        return r;
      }
    } // namespace



    template <int dim>
    PolynomialBasis<dim>::PolynomialBasis(const unsigned int degree)
        : poly_degree(degree)
    {
      AssertThrow(degree <= 2,
                  dealii::ExcMessage(
                    "Meshfree bases of degree " + std::to_string(degree) +
                    " are not available; use degree 0 (Shepard), 1 or 2."));
      // Terms ordered by total degree; within a degree, lexicographically
      // with the first coordinate's exponent largest.
      for (unsigned int total = 0; total <= degree; ++total)
        {
          std::array<unsigned int, dim> a{};
          // Enumerate all exponent tuples of this total degree.
          std::vector<std::array<unsigned int, dim>> tuples;
          const auto                                 recurse =
            [&](auto &&self, unsigned int k, unsigned int left) -> void {
            if (k == dim - 1)
              {
                a[k] = left;
                tuples.push_back(a);
                return;
              }
            for (int e = left; e >= 0; --e)
              {
                a[k] = e;
                self(self, k + 1, left - e);
              }
          };
          recurse(recurse, 0, total);
          term_exponents.insert(term_exponents.end(),
                                tuples.begin(),
                                tuples.end());
        }
      n_terms = term_exponents.size();
      Assert(n_terms <= max_size, dealii::ExcInternalError());
    }



    template <int dim>
    double
    PolynomialBasis<dim>::monomial(const dealii::Point<dim>            &y,
                                   const std::array<unsigned int, dim> &a)
    {
      double v = 1;
      for (unsigned int k = 0; k < dim; ++k)
        v *= power(y[k], a[k]);
      return v;
    }



    template <int dim>
    void
    PolynomialBasis<dim>::values(const dealii::Point<dim> &y,
                                 double                   *values) const
    {
      // Specialised by degree: this sits in the innermost loop of assembly.
      values[0] = 1;
      if (poly_degree == 0)
        return;
      for (unsigned int k = 0; k < dim; ++k)
        values[1 + k] = y[k];
      if (poly_degree == 1)
        return;
      for (unsigned int i = dim + 1; i < n_terms; ++i)
        values[i] = monomial(y, term_exponents[i]);
    }



    template <int dim>
    void
    PolynomialBasis<dim>::gradients(const dealii::Point<dim> &y,
                                    dealii::Tensor<1, dim>   *gradients) const
    {
      for (unsigned int i = 0; i < n_terms; ++i)
        {
          const auto &a = term_exponents[i];
          for (unsigned int k = 0; k < dim; ++k)
            {
              if (a[k] == 0)
                {
                  gradients[i][k] = 0;
                  continue;
                }
              double v = a[k] * power(y[k], a[k] - 1);
              for (unsigned int m = 0; m < dim; ++m)
                if (m != k)
                  v *= power(y[m], a[m]);
              gradients[i][k] = v;
            }
        }
    }



    template <int dim>
    void
    PolynomialBasis<dim>::hessians(const dealii::Point<dim> &y,
                                   dealii::Tensor<2, dim>   *hessians) const
    {
      for (unsigned int i = 0; i < n_terms; ++i)
        {
          const auto &a = term_exponents[i];
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              {
                std::array<unsigned int, dim> b = a;
                double                        c = 1;
                for (const unsigned int m : {k, l})
                  {
                    if (b[m] == 0)
                      {
                        c = 0;
                        break;
                      }
                    c *= b[m];
                    --b[m];
                  }
                hessians[i][k][l] = c == 0 ? 0 : c * monomial(y, b);
              }
        }
    }



    template class PolynomialBasis<1>;
    template class PolynomialBasis<2>;
    template class PolynomialBasis<3>;
  } // namespace Meshfree
} // namespace meshblend
