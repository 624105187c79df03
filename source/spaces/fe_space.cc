#include <deal.II/base/exceptions.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/numerics/vector_tools.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/spaces/fe_space.h>

#include <map>

namespace meshblend
{
  namespace Spaces
  {
    template <int dim>
    FESpace<dim>::FESpace(const dealii::Triangulation<dim> &triangulation,
                          const unsigned int                degree)
        : fe(degree)
        , mapping_q(degree)
        , dof_handler(triangulation)
        , fe_values([this]() {
          return std::make_unique<CachedFEValues<dim>>(
            mapping_q,
            fe,
            dealii::update_values | dealii::update_gradients |
              dealii::update_quadrature_points | dealii::update_JxW_values);
        })
    {
      dof_handler.distribute_dofs(fe);
    }



    template <int dim>
    typename dealii::DoFHandler<dim>::active_cell_iterator
    FESpace<dim>::to_dof_cell(const cell_iterator &cell) const
    {
      return {&dof_handler.get_triangulation(),
              cell->level(),
              cell->index(),
              &dof_handler};
    }



    template <int dim>
    std::string
    FESpace<dim>::name() const
    {
      return "fem-q" + std::to_string(fe.degree);
    }



    template <int dim>
    void
    FESpace<dim>::get_dof_indices(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &dofs) const
    {
      const auto dof_cell = to_dof_cell(cell);
      dofs.resize(fe.n_dofs_per_cell());
      dof_cell->get_dof_indices(dofs);
    }



    template <int dim>
    void
    FESpace<dim>::copy_shape_functions(const dealii::FEValuesBase<dim> &values,
                                       const bool          with_normals,
                                       CellShapeData<dim> &data) const
    {
      const unsigned int n  = fe.n_dofs_per_cell(),
                         nq = values.n_quadrature_points;
      data.resize(n, nq);
      copy_geometry(values, with_normals, data);
      for (unsigned int q = 0; q < nq; ++q)
        for (unsigned int i = 0; i < n; ++i)
          {
            data.values[q * n + i]    = values.shape_value(i, q);
            data.gradients[q * n + i] = values.shape_grad(i, q);
          }
    }



    template <int dim>
    void
    FESpace<dim>::reinit(const cell_iterator           &cell,
                         const dealii::Quadrature<dim> &quadrature,
                         CellShapeData<dim>            &data) const
    {
      const auto dof_cell = to_dof_cell(cell);
      copy_shape_functions(fe_values.get().reinit(dof_cell, quadrature),
                           false,
                           data);
      dof_cell->get_dof_indices(data.dofs);
    }



    template <int dim>
    void
    FESpace<dim>::reinit_face(const cell_iterator               &cell,
                              const unsigned int                 face,
                              const dealii::Quadrature<dim - 1> &quadrature,
                              CellShapeData<dim>                &data) const
    {
      const auto dof_cell = to_dof_cell(cell);
      copy_shape_functions(fe_values.get().reinit(dof_cell, face, quadrature),
                           true,
                           data);
      dof_cell->get_dof_indices(data.dofs);
    }



    template <int dim>
    void
    FESpace<dim>::make_dirichlet_constraints(
      const std::set<dealii::types::boundary_id> &ids,
      const dealii::Function<dim>                &g,
      dealii::AffineConstraints<double>          &constraints) const
    {
      std::map<dealii::types::boundary_id, const dealii::Function<dim> *> map;
      for (const auto id : ids)
        map[id] = &g;
      dealii::VectorTools::interpolate_boundary_values(mapping_q,
                                                       dof_handler,
                                                       map,
                                                       constraints);
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    FESpace<dim>::dof_positions() const
    {
      std::vector<dealii::Point<dim>> points(dof_handler.n_dofs());
      dealii::DoFTools::map_dofs_to_support_points(mapping_q,
                                                   dof_handler,
                                                   points);
      return points;
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    FESpace<dim>::positions_of(const dealii::IndexSet &dofs) const
    {
      if (!Base::is_distributed(dof_handler.get_triangulation()))
        return ApproximationSpace<dim>::positions_of(dofs);
      // The support points of the DoFs of the rank's own and ghost cells.
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> known;
      dealii::DoFTools::map_dofs_to_support_points(mapping_q,
                                                   dof_handler,
                                                   known);
      DofPositions<dim> positions(dofs);
      for (const auto &[dof, x] : known)
        positions.put(dof, x);
      return positions.take();
    }



    template <int dim>
    dealii::IndexSet
    FESpace<dim>::locally_owned_dofs() const
    {
      if (Base::is_distributed(dof_handler.get_triangulation()))
        return dof_handler.locally_owned_dofs();
      return {};
    }



    template class FESpace<1>;
    template class FESpace<2>;
    template class FESpace<3>;
  } // namespace Spaces
} // namespace meshblend
