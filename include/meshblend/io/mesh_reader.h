#ifndef meshblend_io_mesh_reader_h
#define meshblend_io_mesh_reader_h

#include <deal.II/base/config.h>

#include <deal.II/grid/tria.h>

#include <string>

namespace meshblend
{
  namespace IO
  {
    /**
     * Reads a gmsh .msh file (ASCII format 2 or 4) into @p triangulation.
     * Physical tags of (dim-1)-entities become boundary ids and those of
     * dim-entities material ids. A missing, truncated or cell-less file
     * throws with the path and what is wrong.
     */
    template <int dim>
    void
    read_gmsh(const std::string          &path,
              dealii::Triangulation<dim> &triangulation);

    /**
     * Attaches a spherical manifold centred at @p centre to every boundary
     * face with id @p boundary_id, so that refinement and MappingQ follow
     * the circle (the hole of the plate).
     */
    template <int dim>
    void
    attach_spherical_boundary(dealii::Triangulation<dim> &triangulation,
                              unsigned int                boundary_id,
                              const dealii::Point<dim>   &centre);
  } // namespace IO
} // namespace meshblend

#endif
