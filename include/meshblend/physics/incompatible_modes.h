#ifndef meshblend_physics_incompatible_modes_h
#define meshblend_physics_incompatible_modes_h

#include <deal.II/base/config.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/full_matrix.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * Incompatible (enhanced) displacement modes on d-linear FE cells: the
     * bubbles M_k = 1 - xi_k^2 (xi in [-1, 1]^dim), one per direction and
     * component, added inside each Q1 cell and condensed out before
     * assembly (Wilson, Taylor, Doherty & Ghaboussi 1973; Taylor, Beresford
     * & Wilson 1976; on parallelograms they are the enhanced strains Q1/E4
     * of Simo & Rifai 1990).
     *
     * Why: a Q1 cell cannot bend. Its bending mode u_x = x y carries a
     * parasitic shear, and under near-incompressibility the lateral strain
     * eps_yy = -eps_xx of bending is out of reach of a bilinear u_y. B-bar
     * removes the volumetric constraint but not these two, so FEM Q1 keeps
     * a constant error factor on bending problems as nu -> 1/2. The modes
     * hold both: the bubble in u_y gives eps_yy linear in y, the bubble in
     * u_x cancels the shear.
     *
     * Why lambda meets the modes pointwise (the cells with modes do without
     * B-bar's projection): the modes' divergence has zero cell mean, so
     * mean dilatation would not see it, and the modes would add volumetric
     * strain at no cost in lambda, a softer material than the given one.
     * With the full lambda div div they are the element of Taylor,
     * Beresford & Wilson, which does not lock on its own: the modes give
     * each cell the extra volumetric freedom that mean dilatation gives by
     * dropping constraints.
     *
     * Why the patch test holds on any cell (Taylor's correction): the mode
     * gradients are taken with the Jacobian J0 at the cell centre and
     * scaled by det J0 / det J(xi),
     *
     *   G_k(x_q) = (det J0 w_q / JxW_q) J0^{-T} grad_xi M_k(xi_q),
     *
     * so sum_q JxW_q G_k(x_q) = det J0 J0^{-T} sum_q w_q grad_xi M_k(xi_q)
     * = 0 for a symmetric rule: a constant stress does no work on the modes,
     * and the modes are not excited by a linear displacement.
     *
     * The modes carry no load (body forces and tractions act on the nodal
     * functions only), as in the references; the solution, its errors and
     * its stresses are those of the conforming Q1 part.
     */
    template <int dim>
    class IncompatibleModes
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      /// Whether @p cell gets the modes: an FE cell whose functions are the
      /// 2^dim d-linear ones, at the points of @p rule.
      static bool
      applies(const Spaces::ApproximationSpace<dim> &space,
              const cell_iterator                   &cell,
              const Spaces::CellShapeData<dim>      &cd,
              const dealii::Quadrature<dim>         &rule);

      /**
       * Condenses the modes into @p A, the cell matrix of the interleaved
       * nodal DoFs (A(dim i + c, dim j + d)): A <- A - K_ua K_aa^{-1} K_au
       * for the bilinear form mu (grad u : grad v + grad u : grad v^T) +
       * @p lambda div u div v. @p cd
       * holds the cell's data at the points of @p rule (the same order);
       * @p test_gradients the test functions' gradients there.
       */
      void
      condense(const cell_iterator                       &cell,
               const dealii::Quadrature<dim>             &rule,
               const Spaces::CellShapeData<dim>          &cd,
               const std::vector<dealii::Tensor<1, dim>> &test_gradients,
               double                                     mu,
               double                                     lambda,
               dealii::FullMatrix<double>                &A);

      /// The Taylor-corrected gradients G_k at the points of @p rule on
      /// @p cell, [q * dim + k], for cells whose JxW are @p JxW.
      static void
      mode_gradients(const cell_iterator                 &cell,
                     const dealii::Quadrature<dim>       &rule,
                     const std::vector<double>           &JxW,
                     std::vector<dealii::Tensor<1, dim>> &gradients);

    private:
      std::vector<dealii::Tensor<1, dim>> modes;
      dealii::FullMatrix<double>          coupling, mode_matrix, reduced;
    };
  } // namespace Physics
} // namespace meshblend

#endif
