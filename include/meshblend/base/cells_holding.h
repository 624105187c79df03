#ifndef meshblend_base_cells_holding_h
#define meshblend_base_cells_holding_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>

#include <deal.II/grid/grid_tools_cache.h>
#include <deal.II/grid/tria.h>

#include <utility>
#include <vector>

namespace meshblend
{
  namespace Base
  {
    /**
     * The active cells that hold @p p within @p tolerance in reference
     * coordinates, each with p's reference point there: @p first (one cell
     * holding it, as GridTools::find_active_cell_around_point gives it)
     * and, where p lies on the boundary of that cell (a particle at a mesh
     * vertex), the cells around its vertices that hold p too.
     *
     * Why not deal.II's find_all_active_cells_around_point: in deal.II 9.4
     * it finds the cells around a vertex by a pass over every cell of the
     * mesh, so placing one particle per vertex became quadratic in the
     * number of cells (3.5 s of a nodal integration's set-up at 16641
     * particles). The cache's vertex-to-cell map, built once, answers at
     * once; the cells found are the same (checked on the shipped 2D and 3D
     * scenes, perturbed and on the lattice, and on two ranks).
     */
    template <int dim>
    std::vector<
      std::pair<typename dealii::Triangulation<dim>::active_cell_iterator,
                dealii::Point<dim>>>
    cells_holding(
      const dealii::GridTools::Cache<dim> &cache,
      const dealii::Point<dim>            &p,
      double                               tolerance,
      const std::pair<typename dealii::Triangulation<dim>::active_cell_iterator,
                      dealii::Point<dim>> &first);
  } // namespace Base
} // namespace meshblend

#endif
