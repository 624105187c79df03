#ifndef meshblend_spaces_cell_shape_data_h
#define meshblend_spaces_cell_shape_data_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * What every method hands to the weak forms for one background cell (or
     * one of its faces): the global indices of the shape functions that live
     * there and their values and gradients at the quadrature points, with
     * the points, the weights JxW and (on faces) the outward normals. The
     * physics never asks which method filled it (DESIGN §0).
     */
    template <int dim>
    struct CellShapeData
    {
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<dealii::Point<dim>>              points;
      std::vector<double>                          JxW;
      std::vector<dealii::Tensor<1, dim>>          normals;
      /// Indexed [q * n_dofs() + i].
      std::vector<double>                 values;
      std::vector<dealii::Tensor<1, dim>> gradients;
      /// Second derivatives, [q * n_dofs() + i]; empty unless asked for
      /// (ApproximationSpace::reinit_with_hessians()).
      std::vector<dealii::Tensor<2, dim>> hessians;

      unsigned int
      n_dofs() const
      {
        return dofs.size();
      }
      unsigned int
      n_points() const
      {
        return points.size();
      }
      double
      value(const unsigned int i, const unsigned int q) const
      {
        return values[q * dofs.size() + i];
      }
      const dealii::Tensor<1, dim> &
      gradient(const unsigned int i, const unsigned int q) const
      {
        return gradients[q * dofs.size() + i];
      }

      /// Sizes the arrays for @p n_dofs functions at @p n_points points.
      void
      resize(const unsigned int n_dofs, const unsigned int n_points)
      {
        dofs.resize(n_dofs);
        points.resize(n_points);
        JxW.resize(n_points);
        values.assign(n_dofs * n_points, 0.);
        gradients.assign(n_dofs * n_points, dealii::Tensor<1, dim>());
        hessians.clear();
      }
    };
  } // namespace Spaces
} // namespace meshblend

#endif
