#include <deal.II/base/exceptions.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/app/scene_mesh.h>
#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/mesh_reader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#ifndef MESHBLEND_DEFAULT_MESH_DIR
#  define MESHBLEND_DEFAULT_MESH_DIR "build/meshes"
#endif

namespace meshblend
{
  namespace App
  {
    std::vector<std::string>
    search_directories(const Scene &scene)
    {
      std::vector<std::string> directories{scene.scene_directory, "."};
      if (const char *env = std::getenv("MESHBLEND_MESH_DIR"))
        directories.push_back(env);
      directories.push_back(MESHBLEND_DEFAULT_MESH_DIR);
      return directories;
    }



    /// A file named by a scene: absolute, or found in the search path.
    std::string
    resolve_file(const Scene       &scene,
                 const std::string &name,
                 const std::string &what)
    {
      if (name.empty() || name[0] == '/')
        return name;
      std::string looked;
      for (const auto &directory : search_directories(scene))
        {
          const std::string candidate = directory + "/" + name;
          if (std::filesystem::exists(candidate))
            return candidate;
          looked += "\n  " + candidate;
        }
      AssertThrow(false,
                  dealii::ExcMessage(
                    "The " + what + " '" + name +
                    "' was not found; looked for:" + looked +
                    "\nGive an absolute path, or build the gmsh meshes "
                    "(scripts/build.sh writes them to build/meshes)."));
      return name;
    }



    template <int dim>
    void
    SceneMesh<dim>::read(const Scene &scene)
    {
      if (!scene.mesh.mesh_file.empty())
        {
          path_ = resolve_file(scene, scene.mesh.mesh_file, "mesh file");
          IO::read_gmsh(path_, coarse_);
        }
      else if (scene.mesh.generator == "hyper_rectangle")
        {
          dealii::Point<dim>        lower, upper;
          std::vector<unsigned int> cells(dim);
          for (unsigned int d = 0; d < dim; ++d)
            {
              lower[d] = scene.mesh.lower_corner[d];
              upper[d] = scene.mesh.upper_corner[d];
              cells[d] = scene.mesh.rectangle_subdivisions[d];
            }
          dealii::GridGenerator::subdivided_hyper_rectangle(
            coarse_, cells, lower, upper, true);
        }
      else
        dealii::GridGenerator::subdivided_hyper_cube(
          coarse_,
          scene.mesh.generator_subdivisions,
          scene.mesh.generator_left,
          scene.mesh.generator_right,
          true);
      this->scene = &scene;
      check_boundary_ids(scene.mesh.spherical_boundary_ids,
                         "Mesh/Spherical boundary ids");
      if (scene.mesh.grading > 0)
        {
          const auto box     = dealii::GridTools::compute_bounding_box(coarse_);
          double     measure = 0;
          for (const auto &cell : coarse_.active_cell_iterators())
            measure += cell->measure();
          AssertThrow(std::abs(measure / box.volume() - 1) < 1e-10 &&
                        scene.mesh.spherical_boundary_ids.empty(),
                      dealii::ExcMessage(
                        "Mesh/Grading maps the mesh's bounding box onto "
                        "itself, so it needs a box domain without curved "
                        "boundaries; this mesh fills only part of its "
                        "bounding box."));
        }
    }



    template <int dim>
    void
    SceneMesh<dim>::check_boundary_ids(const std::set<unsigned int> &wanted,
                                       const std::string &entry) const
    {
      IO::check_boundary_ids(coarse_, wanted, entry);
    }



    template <int dim>
    void
    SceneMesh<dim>::check_equation_boundary_ids(const Scene &scene) const
    {
      check_boundary_ids(scene.diffusion.dirichlet_ids,
                         "Equation/Dirichlet boundary ids");
      check_boundary_ids(scene.diffusion.neumann_ids,
                         "Equation/Neumann boundary ids");
    }



    template <int dim>
    bool
    SceneMesh<dim>::partition_by_cost(
      const dealii::Triangulation<dim> &tria) const
    {
      return scene->mesh.partition_by_cost &&
             !(scene->mesh.grading > 0 && Base::is_distributed(tria));
    }



    template <int dim>
    void
    SceneMesh<dim>::refine(const unsigned int          level,
                           dealii::Triangulation<dim> &tria) const
    {
      tria.clear();
      tria.copy_triangulation(coarse_);
      if constexpr (dim > 1)
        {
          dealii::Point<dim> centre;
          for (unsigned int d = 0; d < dim; ++d)
            centre[d] = scene->mesh.spherical_center[d];
          for (const auto id : scene->mesh.spherical_boundary_ids)
            IO::attach_spherical_boundary(tria, id, centre);
        }
      const unsigned int n_refinements = level + scene->mesh.initial_refinement;
      if constexpr (dim > 1)
        if (auto *distributed =
              dynamic_cast<dealii::parallel::distributed::Triangulation<dim> *>(
                &tria))
          {
            // The mesh repartitions only when asked
            // (LinearAlgebra::make_triangulation): after every step, as p4est
            // would by itself, so no rank holds more than its share.
            for (unsigned int r = 0; r < n_refinements; ++r)
              {
                tria.refine_global(1);
                distributed->repartition();
              }
          }
      if (!Base::is_distributed(tria))
        tria.refine_global(n_refinements);
      if (scene->mesh.grading > 0)
        {
          // The check in check_inputs() made sure the mesh fills its box.
          const auto   box = dealii::GridTools::compute_bounding_box(coarse_);
          const double p   = 1 + scene->mesh.grading;
          dealii::GridTools::transform(
            [&box, p](const dealii::Point<dim> &x) {
              dealii::Point<dim> y;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const double t =
                    (x[d] - box.lower_bound(d)) / box.side_length(d);
                  y[d] = box.lower_bound(d) +
                         box.side_length(d) * std::pow(std::max(t, 0.), p);
                }
              return y;
            },
            tria);
        }
    }



    template class SceneMesh<1>;
    template class SceneMesh<2>;
    template class SceneMesh<3>;
  } // namespace App
} // namespace meshblend
