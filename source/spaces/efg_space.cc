#include <deal.II/base/exceptions.h>

#include <deal.II/grid/grid_tools.h>

#include <meshblend/spaces/efg_space.h>

#include <cmath>

namespace meshblend
{
  namespace Spaces
  {
    template <int dim>
    double
    EFGSpace<dim>::default_dilation(const unsigned int degree)
    {
      return degree <= 1 ? 2.5 : 3.5;
    }



    template <int dim>
    EFGSpace<dim>::EFGSpace(const dealii::Triangulation<dim> &triangulation,
                            const EFGSettings                &s)
        : settings(s)
        , mapping_q(s.mapping_degree)
        , geometry_fe(1)
        , kernel(s.kernel, s.shape)
        , geometry(mapping_q,
                   geometry_fe,
                   dealii::update_quadrature_points | dealii::update_JxW_values)
    {
      if (settings.dilation <= 0)
        settings.dilation = default_dilation(settings.degree);
      AssertThrow(settings.dilation >= 1.0,
                  dealii::ExcMessage(
                    "The EFG support dilation must be at least 1 (got " +
                    std::to_string(settings.dilation) + ")."));

      // Nodal spacing per vertex: the largest cell size around it, so that
      // every cell the vertex touches lies well inside its support.
      const auto         &vertices = triangulation.get_vertices();
      std::vector<double> spacing(vertices.size(), 0.);
      std::vector<double> volume(vertices.size(), 0.);
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          const double h = cell->diameter() / std::sqrt(double(dim));
          for (const unsigned int v : cell->vertex_indices())
            {
              spacing[cell->vertex_index(v)] =
                std::max(spacing[cell->vertex_index(v)], h);
              volume[cell->vertex_index(v)] +=
                cell->measure() / cell->n_vertices();
            }
        }
      const auto used = triangulation.get_used_vertices();
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (used[v] && spacing[v] > 0)
          cloud.add(vertices[v], settings.dilation * spacing[v], volume[v]);
      search =
        std::make_unique<Meshfree::NeighbourSearch<dim>>(cloud, settings.shape);
      evaluator = std::make_unique<Meshfree::ShapeFunctionEvaluator<dim>>(
        cloud,
        kernel,
        typename Meshfree::ShapeFunctionEvaluator<dim>::AdditionalData(
          settings.correction, settings.degree));
    }



    template <int dim>
    std::string
    EFGSpace<dim>::name() const
    {
      return "efg-" + Meshfree::to_string(settings.correction) + "-" +
             std::to_string(settings.degree);
    }



    template <int dim>
    dealii::BoundingBox<dim>
    EFGSpace<dim>::cell_box(const cell_iterator &cell) const
    {
      auto box = cell->bounding_box();
      box.extend(0.1 * cell->diameter());
      return box;
    }



    template <int dim>
    void
    EFGSpace<dim>::get_dof_indices(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &dofs) const
    {
      const auto ids = search->particles_meeting(cell_box(cell));
      dofs.assign(ids.begin(), ids.end());
    }



    template <int dim>
    void
    EFGSpace<dim>::evaluate(const cell_iterator                   &cell,
                            const std::vector<dealii::Point<dim>> &points,
                            CellShapeData<dim>                    &data) const
    {
      const auto ids = search->particles_meeting(cell_box(cell));
      evaluator->set_context("cell " + cell->id().to_string());
      evaluator->reinit(points,
                        ids,
                        cell->center(),
                        -1,
                        Meshfree::values | Meshfree::gradients);
      const unsigned int n = ids.size(), nq = points.size();
      data.dofs.assign(ids.begin(), ids.end());
      data.values.resize(n * nq);
      data.gradients.resize(n * nq);
      for (unsigned int q = 0; q < nq; ++q)
        for (unsigned int k = 0; k < n; ++k)
          {
            data.values[q * n + k]    = evaluator->value(q, k);
            data.gradients[q * n + k] = evaluator->gradient(q, k);
          }
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit(const cell_iterator           &cell,
                          const dealii::Quadrature<dim> &quadrature,
                          CellShapeData<dim>            &data) const
    {
      copy_geometry(geometry.reinit(cell, quadrature), false, data);
      evaluate(cell, data.points, data);
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit_face(const cell_iterator               &cell,
                               const unsigned int                 face,
                               const dealii::Quadrature<dim - 1> &quadrature,
                               CellShapeData<dim>                &data) const
    {
      copy_geometry(geometry.reinit(cell, face, quadrature), true, data);
      evaluate(cell, data.points, data);
    }



    template class EFGSpace<1>;
    template class EFGSpace<2>;
    template class EFGSpace<3>;
  } // namespace Spaces
} // namespace meshblend
