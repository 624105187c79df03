#include <deal.II/base/exceptions.h>

#include <meshblend/spaces/approximation_space.h>

#include <algorithm>

namespace meshblend
{
  namespace Spaces
  {
    template <int dim>
    void
    ApproximationSpace<dim>::make_dirichlet_constraints(
      const std::set<dealii::types::boundary_id> &,
      const dealii::Function<dim> &,
      dealii::AffineConstraints<double> &) const
    {
      AssertThrow(false,
                  dealii::ExcMessage(
                    "The space '" + name() +
                    "' has no boundary DoFs, so Dirichlet data cannot be "
                    "imposed as constraints; use penalty or Nitsche."));
    }



    template <int dim>
    void
    ApproximationSpace<dim>::point_supports(
      const cell_iterator                          &cell,
      const std::vector<dealii::Point<dim>>        &points,
      std::vector<dealii::types::global_dof_index> &dofs,
      std::vector<std::uint64_t>                   &bits) const
    {
      get_dof_indices(cell, dofs);
      bits.assign(dofs.size() * ((points.size() + 63) / 64), ~std::uint64_t(0));
    }



    template <int dim>
    void
    ApproximationSpace<dim>::reinit_values(
      const cell_iterator           &cell,
      const dealii::Quadrature<dim> &quadrature,
      CellShapeData<dim>            &data) const
    {
      reinit(cell, quadrature, data);
    }



    template <int dim>
    void
    ApproximationSpace<dim>::reinit_with_hessians(
      const cell_iterator &,
      const dealii::Quadrature<dim> &,
      CellShapeData<dim> &) const
    {
      AssertThrow(false,
                  dealii::ExcMessage(
                    "The space '" + name() +
                    "' gives no second derivatives of its shape functions, "
                    "which Method/Integration = nodal + least squares needs: "
                    "choose an EFG or hybrid method, or another scheme."));
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    ApproximationSpace<dim>::positions_of(const dealii::IndexSet &dofs) const
    {
      const auto                      all = dof_positions();
      std::vector<dealii::Point<dim>> points;
      points.reserve(dofs.n_elements());
      for (const auto dof : dofs)
        points.push_back(all[dof]);
      return points;
    }



    template <int dim>
    DofPositions<dim>::DofPositions(const dealii::IndexSet &dofs)
        : dofs(dofs)
        , points(dofs.n_elements())
        , found(dofs.n_elements(), false)
    {}



    template <int dim>
    void
    DofPositions<dim>::put(const dealii::types::global_dof_index dof,
                           const dealii::Point<dim>             &x)
    {
      if (dofs.is_element(dof))
        {
          const auto k = dofs.index_within_set(dof);
          points[k]    = x;
          found[k]     = true;
        }
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    DofPositions<dim>::take()
    {
      Assert(std::find(found.begin(), found.end(), false) == found.end(),
             dealii::ExcInternalError());
      return std::move(points);
    }



    template class DofPositions<1>;
    template class DofPositions<2>;
    template class DofPositions<3>;
    template class ApproximationSpace<1>;
    template class ApproximationSpace<2>;
    template class ApproximationSpace<3>;
  } // namespace Spaces
} // namespace meshblend
