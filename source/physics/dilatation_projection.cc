#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/physics/dilatation_patches.h>
#include <meshblend/physics/dilatation_projection.h>

#include <cmath>
#include <sstream>
#include <utility>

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
      begin(degree_in, center_in, size_in, cd.n_dofs());
      add_cell(cd, test_gradients, nullptr);
      finish();
    }



    template <int dim>
    void
    DilatationProjection<dim>::begin(const unsigned int        degree_in,
                                     const dealii::Point<dim> &center_in,
                                     const double              size_in,
                                     const unsigned int        n_functions)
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
      center               = center_in;
      size                 = size_in;
      n_scalar             = n_functions;
      n_points_added       = 0;
      const unsigned int m = exponents.size(), n = dim * n_scalar;
      M.reinit(m, m);
      trial_moments.reinit(m, n);
      test_moments.reinit(m, n);
    }



    template <int dim>
    void
    DilatationProjection<dim>::add_cell(
      const Spaces::CellShapeData<dim>          &cd,
      const std::vector<dealii::Tensor<1, dim>> &test_gradients,
      const std::vector<unsigned int>           *to_patch)
    {
      const unsigned int m = exponents.size(), n_cell = cd.n_dofs();
      Assert(to_patch || n_cell == n_scalar, dealii::ExcInternalError());
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          basis(cd.points[q], q_scratch);
          const double JxW = cd.JxW[q];
          for (unsigned int k = 0; k < m; ++k)
            {
              const double qk = q_scratch[k] * JxW;
              for (unsigned int l = 0; l < m; ++l)
                M(k, l) += qk * q_scratch[l];
              for (unsigned int j = 0; j < n_cell; ++j)
                {
                  const auto &g  = cd.gradient(j, q);
                  const auto &gt = test_gradients[q * n_cell + j];
                  const auto  J  = to_patch ? (*to_patch)[j] : j;
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      trial_moments(k, dim * J + d) += qk * g[d];
                      test_moments(k, dim * J + d) += qk * gt[d];
                    }
                }
            }
        }
      n_points_added += cd.n_points();
    }



    template <int dim>
    void
    DilatationProjection<dim>::finish()
    {
      const unsigned int m = exponents.size(), n = dim * n_scalar;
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
          s << "Elasticity/Locking remedy = B-bar: the " << n_points_added
            << " integration points of a cell at " << center
            << " do not determine the polynomials of degree " << degree
            << " the volumetric strain is projected on. Use more "
               "Method/Quadrature points.";
          AssertThrow(false, dealii::ExcMessage(s.str()));
        }
      projected_trial.reinit(m, n);
      M_inverse.mmult(projected_trial, trial_moments);
      moment_inverse = std::move(M_inverse);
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
      (void)cell;
      return space.degree() - 1;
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
      // Many points of one cell come in a row (error integrals, VTU): the
      // patch is looked up once per cell, and the patch's first cell names
      // the projection kept.
      if (!has_current || cell != last_cell)
        {
          const DilatationPatches<dim> patches(space);
          const bool                   patched = patches.patched(cell);
          cell_iterator                first   = cell;
          if (patched)
            {
              patches.cells(cell, patch.cells);
              first = patch.cells[0];
            }
          if (!has_current || first != current)
            {
              const dealii::QGauss<dim> rule(space.default_quadrature_points());
              if (!patched)
                {
                  space.reinit(cell, rule, cd);
                  projection.reinit(patches.degree(),
                                    cell->center(),
                                    cell->diameter(),
                                    cd,
                                    cd.gradients);
                  dofs = cd.dofs;
                }
              else
                {
                  project_over_patch<dim>(
                    patches,
                    cell,
                    [this, &rule](const cell_iterator                 &c,
                                  Spaces::CellShapeData<dim>          &d,
                                  std::vector<dealii::Tensor<1, dim>> &tests) {
                      space.reinit(c, rule, d);
                      tests = d.gradients;
                    },
                    patch,
                    projection);
                  dofs = patch.dofs;
                }
              LinearAlgebra::cell_coefficients(solution,
                                               dofs,
                                               dim,
                                               coefficients);
              correction.clear();
              if (block_correction)
                correction =
                  block_correction(patched ? patch.cells
                                           : std::vector<cell_iterator>{cell},
                                   dofs,
                                   projection);
              current = first;
            }
          last_cell   = cell;
          has_current = true;
        }
      double divergence = 0;
      for (unsigned int j = 0; j < dofs.size(); ++j)
        for (unsigned int d = 0; d < dim; ++d)
          divergence += coefficients[dim * j + d] *
                        projection.projected_divergence(x, j, d);
      if (!correction.empty())
        {
          projection.basis_values(x, q_correction);
          for (unsigned int k = 0; k < correction.size(); ++k)
            divergence += q_correction[k] * correction[k];
        }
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
