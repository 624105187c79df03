#include <deal.II/base/geometry_info.h>

#include <meshblend/physics/incompatible_modes.h>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    bool
    IncompatibleModes<dim>::applies(
      const Spaces::ApproximationSpace<dim> &space,
      const cell_iterator                   &cell,
      const Spaces::CellShapeData<dim>      &cd,
      const dealii::Quadrature<dim>         &rule)
    {
      return space.zone(cell) == Spaces::Zone::fe &&
             cd.n_dofs() == dealii::GeometryInfo<dim>::vertices_per_cell &&
             cd.n_points() == rule.size();
    }



    template <int dim>
    void
    IncompatibleModes<dim>::mode_gradients(
      const cell_iterator                 &cell,
      const dealii::Quadrature<dim>       &rule,
      const std::vector<double>           &JxW,
      std::vector<dealii::Tensor<1, dim>> &gradients)
    {
      // J0 = dx/dxi at the centre of the d-linear map through the vertices.
      dealii::Point<dim> centre;
      for (unsigned int d = 0; d < dim; ++d)
        centre[d] = 0.5;
      dealii::Tensor<2, dim> J0;
      for (const unsigned int v : cell->vertex_indices())
        J0 += dealii::outer_product(
          cell->vertex(v),
          dealii::GeometryInfo<dim>::d_linear_shape_function_gradient(centre,
                                                                      v));
      const double det_J0        = dealii::determinant(J0);
      const auto   J0_inverse_tr = dealii::transpose(dealii::invert(J0));
      gradients.resize(rule.size() * dim);
      for (unsigned int q = 0; q < rule.size(); ++q)
        {
          const double scale = det_J0 * rule.weight(q) / JxW[q];
          for (unsigned int k = 0; k < dim; ++k)
            {
              // M_k = 1 - (2 xi_k - 1)^2 on the reference cell [0, 1]^dim.
              dealii::Tensor<1, dim> reference;
              reference[k]           = -4 * (2 * rule.point(q)[k] - 1);
              gradients[q * dim + k] = scale * (J0_inverse_tr * reference);
            }
        }
    }



    template <int dim>
    void
    IncompatibleModes<dim>::condense(
      const cell_iterator                       &cell,
      const dealii::Quadrature<dim>             &rule,
      const Spaces::CellShapeData<dim>          &cd,
      const std::vector<dealii::Tensor<1, dim>> &test_gradients,
      const double                               mu,
      const double                               lambda,
      dealii::FullMatrix<double>                &A)
    {
      Assert(cd.n_points() == rule.size() &&
               cd.n_dofs() == dealii::GeometryInfo<dim>::vertices_per_cell,
             dealii::ExcInternalError());
      mode_gradients(cell, rule, cd.JxW, modes);
      const unsigned int n = cd.n_dofs(), nu = dim * n, na = dim * dim;
      // a(v, u) of a test gradient gv in component c and a trial gradient
      // gu in component d.
      const auto form = [&](const dealii::Tensor<1, dim> &gv,
                            const unsigned int            c,
                            const dealii::Tensor<1, dim> &gu,
                            const unsigned int            d) {
        return mu * gv[d] * gu[c] + (c == d ? mu * (gv * gu) : 0.) +
               lambda * gv[c] * gu[d];
      };
      coupling.reinit(nu, na);
      dealii::FullMatrix<double> transposed_coupling(na, nu);
      mode_matrix.reinit(na, na);
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          const double JxW = cd.JxW[q];
          for (unsigned int k = 0; k < dim; ++k)
            {
              const auto &Gk = modes[q * dim + k];
              for (unsigned int c = 0; c < dim; ++c)
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    for (unsigned int i = 0; i < n; ++i)
                      {
                        coupling(dim * i + c, dim * k + d) +=
                          form(test_gradients[q * n + i], c, Gk, d) * JxW;
                        transposed_coupling(dim * k + c, dim * i + d) +=
                          form(Gk, c, cd.gradient(i, q), d) * JxW;
                      }
                    for (unsigned int l = 0; l < dim; ++l)
                      mode_matrix(dim * k + c, dim * l + d) +=
                        form(Gk, c, modes[q * dim + l], d) * JxW;
                  }
            }
        }
      // mu > 0 makes K_aa positive definite: the modes' gradients are
      // linearly independent at the points of any rule with 2 points per
      // direction.
      mode_matrix.gauss_jordan();
      dealii::FullMatrix<double> solved(na, nu);
      mode_matrix.mmult(solved, transposed_coupling);
      reduced.reinit(nu, nu);
      coupling.mmult(reduced, solved);
      A.add(-1., reduced);
    }



    template class IncompatibleModes<1>;
    template class IncompatibleModes<2>;
    template class IncompatibleModes<3>;
  } // namespace Physics
} // namespace meshblend
