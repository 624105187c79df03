#ifndef meshblend_io_mesh_reader_h
#define meshblend_io_mesh_reader_h

#include <deal.II/base/config.h>

#include <deal.II/grid/tria.h>

#include <algorithm>
#include <string>
#include <vector>

namespace meshblend
{
  namespace IO
  {
    /// Throws the message of check_boundary_ids() for @p id.
    [[noreturn]] void
    boundary_id_not_in_mesh(unsigned int                     id,
                            const std::vector<unsigned int> &mesh_ids,
                            const std::string               &entry);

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
    /// Throws "<entry>: boundary id N is not in the mesh, whose boundary ids
    /// are: ..." unless every id of @p ids is a boundary id of
    /// @p triangulation: the one check, and the one wording, of every
    /// boundary id a scene or a problem names.
    template <int dim, typename Ids>
    void
    check_boundary_ids(const dealii::Triangulation<dim> &triangulation,
                       const Ids                        &ids,
                       const std::string                &entry)
    {
      const auto mesh_ids = triangulation.get_boundary_ids();
      for (const auto id : ids)
        if (std::find(mesh_ids.begin(), mesh_ids.end(), id) == mesh_ids.end())
          boundary_id_not_in_mesh(static_cast<unsigned int>(id),
                                  std::vector<unsigned int>(mesh_ids.begin(),
                                                            mesh_ids.end()),
                                  entry);
    }

    template <int dim>
    void
    attach_spherical_boundary(dealii::Triangulation<dim> &triangulation,
                              unsigned int                boundary_id,
                              const dealii::Point<dim>   &centre);
  } // namespace IO
} // namespace meshblend

#endif
