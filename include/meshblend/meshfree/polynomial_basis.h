#ifndef meshblend_meshfree_polynomial_basis_h
#define meshblend_meshfree_polynomial_basis_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <vector>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * The complete monomial basis P(y) of total degree <= k (0, 1 or 2) in
     * dim variables, ordered by degree: 1; y_0..y_{d-1}; y_0^2, y_0 y_1, ...
     * Callers evaluate it at shifted and scaled coordinates y = (x - x_c)/rho,
     * which keeps moment matrices O(1)-conditioned at any problem scale.
     */
    template <int dim>
    class PolynomialBasis
    {
    public:
      /// The largest basis this class builds: degree 2 in 3D.
      static constexpr unsigned int max_size = 10;

      explicit PolynomialBasis(unsigned int degree);

      unsigned int
      degree() const
      {
        return poly_degree;
      }
      /// Number of terms, (k + dim)! / (k! dim!).
      unsigned int
      size() const
      {
        return n_terms;
      }
      /// The exponents of term @p i.
      const std::array<unsigned int, dim> &
      exponents(unsigned int i) const
      {
        return term_exponents[i];
      }

      /// P(y) into values[0..size()).
      void
      values(const dealii::Point<dim> &y, double *values) const;
      /// dP/dy into gradients[0..size()).
      void
      gradients(const dealii::Point<dim> &y,
                dealii::Tensor<1, dim>   *gradients) const;
      /// d2P/dy2 into hessians[0..size()); constant for degree <= 2.
      void
      hessians(const dealii::Point<dim> &y,
               dealii::Tensor<2, dim>   *hessians) const;

      /// The monomial y^a for exponents a (used by tests to build fields).
      static double
      monomial(const dealii::Point<dim>            &y,
               const std::array<unsigned int, dim> &a);

    private:
      unsigned int                               poly_degree;
      unsigned int                               n_terms;
      std::vector<std::array<unsigned int, dim>> term_exponents;
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
