#ifndef meshblend_app_scene_mesh_h
#define meshblend_app_scene_mesh_h

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>

#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// Where a scene's relative file names are looked up: next to the
    /// scene, the current directory, $MESHBLEND_MESH_DIR, the build's meshes.
    std::vector<std::string>
    search_directories(const Scene &scene);

    /// A file named by a scene: absolute, or found in search_directories();
    /// throws naming @p what and every place looked at otherwise.
    std::string
    resolve_file(const Scene       &scene,
                 const std::string &name,
                 const std::string &what);

    /**
     * The coarse mesh of a scene (section Mesh: a gmsh file or a deal.II
     * generator), checked on reading, and its levels: refine() makes level
     * @p level with the spherical manifolds and the grading of the scene.
     */
    template <int dim>
    class SceneMesh
    {
    public:
      /// Reads or generates the coarse mesh; throws when a spherical id is
      /// not in it or grading is asked on a mesh that is not a box.
      void
      read(const Scene &scene);

      /// Level @p level in @p tria (cleared first).
      void
      refine(unsigned int level, dealii::Triangulation<dim> &tria) const;

      /**
       * Whether the cells of @p tria (a level made by refine()) may be
       * partitioned by their cost (`Mesh/Partition by cost`). Not on a
       * distributed mesh that refine() graded: p4est's repartition rebuilds
       * the cells a rank receives from their coarse cells, at the ungraded
       * midpoints, so the ranks would disagree on the vertices; such a mesh
       * keeps p4est's partition by cell count.
       */
      bool
      partition_by_cost(const dealii::Triangulation<dim> &tria) const;

      /// Throws, naming @p entry and the mesh's ids, unless every id of
      /// @p ids is a boundary id of the mesh.
      void
      check_boundary_ids(const std::set<unsigned int> &ids,
                         const std::string            &entry) const;
      /// The ids of Equation/Dirichlet and Neumann boundary ids, which the
      /// diffusion and the wave equation read (their fixed and free parts).
      void
      check_equation_boundary_ids(const Scene &scene) const;

      const dealii::Triangulation<dim> &
      coarse() const
      {
        return coarse_;
      }

      /// The gmsh file read, or empty for a generated mesh.
      const std::string &
      path() const
      {
        return path_;
      }

    private:
      const Scene               *scene = nullptr;
      dealii::Triangulation<dim> coarse_;
      std::string                path_;
    };
  } // namespace App
} // namespace meshblend

#endif
