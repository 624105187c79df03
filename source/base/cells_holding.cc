#include <deal.II/base/geometry_info.h>

#include <deal.II/fe/mapping.h>

#include <meshblend/base/cells_holding.h>

#include <cmath>
#include <set>

namespace meshblend
{
  namespace Base
  {
    template <int dim>
    std::vector<
      std::pair<typename dealii::Triangulation<dim>::active_cell_iterator,
                dealii::Point<dim>>>
    cells_holding(
      const dealii::GridTools::Cache<dim> &cache,
      const dealii::Point<dim>            &p,
      const double                         tolerance,
      const std::pair<typename dealii::Triangulation<dim>::active_cell_iterator,
                      dealii::Point<dim>> &first)
    {
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;
      std::vector<std::pair<cell_iterator, dealii::Point<dim>>> around{first};
      const auto cell       = first.first;
      bool       on_surface = false;
      for (unsigned int d = 0; d < dim; ++d)
        on_surface |= std::abs(first.second[d] - 0.5) > 0.5 - tolerance;
      if (!on_surface)
        return around;
      const auto             &vertex_to_cells = cache.get_vertex_to_cell_map();
      std::set<cell_iterator> candidates;
      for (const auto v : cell->vertex_indices())
        for (const auto &other : vertex_to_cells[cell->vertex_index(v)])
          if (other != cell)
            candidates.insert(other);
      for (const auto &other : candidates)
        try
          {
            const auto unit =
              cache.get_mapping().transform_real_to_unit_cell(other, p);
            if (dealii::GeometryInfo<dim>::is_inside_unit_cell(unit, tolerance))
              around.emplace_back(other, unit);
          }
        catch (const typename dealii::Mapping<dim>::ExcTransformationFailed &)
          {}
      return around;
    }



#define MESHBLEND_INSTANTIATE(dim)                                             \
  template std::vector<                                                        \
    std::pair<typename dealii::Triangulation<dim>::active_cell_iterator,       \
              dealii::Point<dim>>>                                             \
  cells_holding(                                                               \
    const dealii::GridTools::Cache<dim> &,                                     \
    const dealii::Point<dim> &,                                                \
    double,                                                                    \
    const std::pair<typename dealii::Triangulation<dim>::active_cell_iterator, \
                    dealii::Point<dim>> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Base
} // namespace meshblend
