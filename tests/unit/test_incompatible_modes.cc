#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/physics/incompatible_modes.h>
#include <meshblend/spaces/fe_space.h>

#include <functional>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  using Field = std::function<dealii::Tensor<1, 2>(const dealii::Point<2> &)>;

  /// The cell matrix of mu (grad u : grad v + grad u : grad v^T) on Q1
  /// (interleaved DoFs), and the nodal values of @p u on the cell.
  void
  plain_system(const dealii::Triangulation<2>::active_cell_iterator &cell,
               const Spaces::FESpace<2>                             &space,
               const dealii::Quadrature<2>                          &rule,
               const double                                          mu,
               const Field                                          &u,
               Spaces::CellShapeData<2>                             &cd,
               dealii::FullMatrix<double>                           &A,
               dealii::Vector<double>                               &nodal)
  {
    space.reinit(cell, rule, cd);
    const unsigned int n         = cd.n_dofs();
    const auto         positions = space.dof_positions();
    A.reinit(2 * n, 2 * n);
    nodal.reinit(2 * n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int c = 0; c < 2; ++c)
        nodal[2 * i + c] = u(positions[cd.dofs[i]])[c];
    for (unsigned int q = 0; q < cd.n_points(); ++q)
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            const auto &gi = cd.gradient(i, q), &gj = cd.gradient(j, q);
            for (unsigned int c = 0; c < 2; ++c)
              for (unsigned int d = 0; d < 2; ++d)
                A(2 * i + c, 2 * j + d) +=
                  (mu * gi[d] * gj[c] + (c == d ? mu * (gi * gj) : 0.)) *
                  cd.JxW[q];
          }
  }
} // namespace



// Taylor's correction at work: on distorted cells a linear displacement
// does not excite the modes, so condensing them leaves the cell's response
// to it unchanged (the patch test). A bending field does excite them, so
// the check can fail.
TEST(IncompatibleModes, LeaveLinearFieldsAloneOnDistortedCells)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 4);
  dealii::GridTools::distort_random(0.3, tria, false, 5);
  const Spaces::FESpace<2>      space(tria, 1);
  const dealii::QGauss<2>       rule(2);
  Physics::IncompatibleModes<2> modes;
  Spaces::CellShapeData<2>      cd;
  dealii::FullMatrix<double>    A;
  dealii::Vector<double>        nodal, response(8);
  const Field                   linear = [](const dealii::Point<2> &x) {
    return dealii::Tensor<1, 2>({2 * x[0] - x[1] + 1, 0.5 * x[0] + 3 * x[1]});
  };
  const Field bending = [](const dealii::Point<2> &x) {
    return dealii::Tensor<1, 2>({x[0] * x[1], 0.});
  };
  double worst_linear = 0, least_bending = 1e300;
  for (const auto &cell : tria.active_cell_iterators())
    {
      for (const auto *field : {&linear, &bending})
        {
          plain_system(cell, space, rule, 1., *field, cd, A, nodal);
          ASSERT_TRUE(
            Physics::IncompatibleModes<2>::applies(space, cell, cd, rule));
          dealii::FullMatrix<double> correction(8, 8);
          modes.condense(cell, rule, cd, cd.gradients, 1., 0.5, correction);
          correction.vmult(response, nodal);
          if (field == &linear)
            worst_linear = std::max(worst_linear, response.linfty_norm());
          else
            least_bending = std::min(least_bending, response.linfty_norm());
        }
    }
  EXPECT_LT(worst_linear, 1e-13);
  EXPECT_GT(least_bending, 1e-4);
}



// Why the modes exist: a long Q1 cell [-a, a] x [-b, b] under the bending
// field u = (x y, 0) stores the parasitic shear energy mu int x^2 on
// top of the bending energy 2 mu int y^2. With the modes condensed, the
// cell's energy is the bending energy alone, to round-off (2 Gauss points
// per direction integrate every term exactly on a rectangle).
TEST(IncompatibleModes, RemoveTheParasiticShearOfBending)
{
  const double             a = 2, b = 0.5, mu = 1.5;
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::hyper_rectangle(tria,
                                         dealii::Point<2>(-a, -b),
                                         dealii::Point<2>(a, b));
  const Spaces::FESpace<2>      space(tria, 1);
  const dealii::QGauss<2>       rule(2);
  Spaces::CellShapeData<2>      cd;
  dealii::FullMatrix<double>    A;
  dealii::Vector<double>        nodal, Au(8);
  Physics::IncompatibleModes<2> modes;
  const auto                    cell = tria.begin_active();
  plain_system(
    cell,
    space,
    rule,
    mu,
    [](const dealii::Point<2> &x) {
      return dealii::Tensor<1, 2>({x[0] * x[1], 0.});
    },
    cd,
    A,
    nodal);
  const double bending = 2 * mu * (2 * a) * (2 * b * b * b / 3);
  const double shear   = mu * (2 * b) * (2 * a * a * a / 3);
  A.vmult(Au, nodal);
  EXPECT_NEAR(nodal * Au, bending + shear, 1e-12 * (bending + shear));
  modes.condense(cell, rule, cd, cd.gradients, mu, 0., A);
  A.vmult(Au, nodal);
  EXPECT_NEAR(nodal * Au, bending, 1e-12 * bending);
}
