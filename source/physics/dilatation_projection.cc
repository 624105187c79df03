#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/physics/dilatation_projection.h>

#include <cmath>
#include <sstream>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    void
    DilatationProjection<dim>::basis(const dealii::Point<dim> &x,
                                     std::vector<double>      &q) const
    {
      q.resize(exponents.size());
      for (unsigned int k = 0; k < exponents.size(); ++k)
        {
          double v = 1;
          for (unsigned int d = 0; d < dim; ++d)
            v *= std::pow((x[d] - center[d]) / size, exponents[k][d]);
          q[k] = v;
        }
    }



    template <int dim>
    void
    DilatationProjection<dim>::reinit(
      const unsigned int                         degree_in,
      const dealii::Point<dim>                  &center_in,
      const double                               size_in,
      const Spaces::CellShapeData<dim>          &cd,
      const std::vector<dealii::Tensor<1, dim>> &test_gradients)
    {
      if (exponents.empty() || degree_in != degree)
        {
          degree = degree_in;
          exponents.clear();
          std::array<unsigned int, dim> e{};
          // Every exponent tuple of total degree <= degree, in a fixed order.
          const unsigned int n_tuples = std::pow(degree + 1, dim);
          for (unsigned int t = 0; t < n_tuples; ++t)
            {
              unsigned int rest = t, total = 0;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  e[d] = rest % (degree + 1);
                  rest /= degree + 1;
                  total += e[d];
                }
              if (total <= degree)
                exponents.push_back(e);
            }
        }
      center                       = center_in;
      size                         = size_in;
      n_scalar                     = cd.n_dofs();
      const unsigned int         m = exponents.size(), n = dim * n_scalar;
      dealii::FullMatrix<double> M(m, m), trial_moments(m, n);
      test_moments.reinit(m, n);
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          basis(cd.points[q], q_scratch);
          const double JxW = cd.JxW[q];
          for (unsigned int k = 0; k < m; ++k)
            {
              const double qk = q_scratch[k] * JxW;
              for (unsigned int l = 0; l < m; ++l)
                M(k, l) += qk * q_scratch[l];
              for (unsigned int j = 0; j < n_scalar; ++j)
                {
                  const auto &g  = cd.gradient(j, q);
                  const auto &gt = test_gradients[q * n_scalar + j];
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      trial_moments(k, dim * j + d) += qk * g[d];
                      test_moments(k, dim * j + d) += qk * gt[d];
                    }
                }
            }
        }
      // A cell's own Gauss points always determine P_k; a singular M means
      // a point set that cannot (fewer points than polynomials). The
      // inverse is checked, not trusted: gauss_jordan checks pivots only in
      // debug builds.
      dealii::FullMatrix<double> M_inverse(m, m);
      bool                       regular = true;
      try
        {
          M_inverse.invert(M);
          dealii::FullMatrix<double> product(m, m);
          M.mmult(product, M_inverse);
          for (unsigned int k = 0; k < m; ++k)
            for (unsigned int l = 0; l < m; ++l)
              regular = regular && std::isfinite(product(k, l)) &&
                        std::abs(product(k, l) - (k == l)) < 1e-8;
        }
      catch (...)
        {
          regular = false;
        }
      if (!regular)
        {
          std::ostringstream s;
          s << "Elasticity/Locking remedy = B-bar: the " << cd.n_points()
            << " integration points of a cell at " << center
            << " do not determine the polynomials of degree " << degree
            << " the volumetric strain is projected on. Use more "
               "Method/Quadrature points.";
          AssertThrow(false, dealii::ExcMessage(s.str()));
        }
      projected_trial.reinit(m, n);
      M_inverse.mmult(projected_trial, trial_moments);
    }



    template <int dim>
    void
    DilatationProjection<dim>::add_volumetric_matrix(
      const double lambda, dealii::FullMatrix<double> &A) const
    {
      const unsigned int m = exponents.size(), n = dim * n_scalar;
      Assert(A.m() == n && A.n() == n, dealii::ExcInternalError());
      for (unsigned int a = 0; a < n; ++a)
        for (unsigned int k = 0; k < m; ++k)
          {
            const double t = lambda * test_moments(k, a);
            if (t == 0)
              continue;
            for (unsigned int b = 0; b < n; ++b)
              A(a, b) += t * projected_trial(k, b);
          }
    }



    template <int dim>
    double
    DilatationProjection<dim>::projected_divergence(const dealii::Point<dim> &x,
                                                    const unsigned int        j,
                                                    const unsigned int d) const
    {
      if (j >= n_scalar)
        return 0;
      basis(x, q_scratch);
      double v = 0;
      for (unsigned int k = 0; k < exponents.size(); ++k)
        v += q_scratch[k] * projected_trial(k, dim * j + d);
      return v;
    }



    template <int dim>
    unsigned int
    dilatation_projection_degree(
      const Spaces::ApproximationSpace<dim>                           &space,
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
    {
      return space.zone(cell) == Spaces::Zone::fe ? space.degree() - 1 : 0;
    }



    template <int dim>
    ProjectedDivergence<dim>::ProjectedDivergence(
      const Spaces::ApproximationSpace<dim>       &space,
      const dealii::TrilinosWrappers::MPI::Vector &solution)
        : space(space)
        , solution(solution)
    {}



    template <int dim>
    double
    ProjectedDivergence<dim>::value(const cell_iterator      &cell,
                                    const dealii::Point<dim> &x)
    {
      if (!has_current || cell != current)
        {
          space.reinit(cell,
                       dealii::QGauss<dim>(space.default_quadrature_points()),
                       cd);
          projection.reinit(dilatation_projection_degree(space, cell),
                            cell->center(),
                            cell->diameter(),
                            cd,
                            cd.gradients);
          LinearAlgebra::cell_coefficients(solution,
                                           cd.dofs,
                                           dim,
                                           coefficients);
          current     = cell;
          has_current = true;
        }
      double divergence = 0;
      for (unsigned int j = 0; j < cd.n_dofs(); ++j)
        for (unsigned int d = 0; d < dim; ++d)
          divergence += coefficients[dim * j + d] *
                        projection.projected_divergence(x, j, d);
      return divergence;
    }



#define MESHBLEND_INSTANTIATE(dim)                                      \
  template class DilatationProjection<dim>;                             \
  template unsigned int dilatation_projection_degree<dim>(              \
    const Spaces::ApproximationSpace<dim> &,                            \
    const typename dealii::Triangulation<dim>::active_cell_iterator &); \
  template class ProjectedDivergence<dim>;
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
