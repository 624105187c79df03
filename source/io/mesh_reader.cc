#include <deal.II/base/exceptions.h>

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/manifold_lib.h>

#include <meshblend/io/mesh_reader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace meshblend
{
  namespace IO
  {
    void
    boundary_id_not_in_mesh(const unsigned int               id,
                            const std::vector<unsigned int> &mesh_ids,
                            const std::string               &entry)
    {
      std::string available;
      for (const auto i : mesh_ids)
        available += " " + std::to_string(i);
      AssertThrow(false,
                  dealii::ExcMessage(
                    entry + ": boundary id " + std::to_string(id) +
                    " is not in the mesh, whose boundary ids are:" + available +
                    "."));
      std::abort(); // AssertThrow(false) has thrown
    }



    template <int dim>
    void
    read_gmsh(const std::string          &path,
              dealii::Triangulation<dim> &triangulation)
    {
      AssertThrow(std::filesystem::is_regular_file(path),
                  dealii::ExcMessage(
                    "The mesh file '" + path +
                    "' does not exist. Check the name and path "
                    "(in a scene: Mesh/Mesh file)."));
      std::ifstream in(path);
      AssertThrow(in.good(),
                  dealii::ExcMessage("The mesh file '" + path +
                                     "' cannot be opened for reading."));
      dealii::GridIn<dim> grid_in(triangulation);
      try
        {
          grid_in.read_msh(in);
        }
      catch (const std::exception &e)
        {
          triangulation.clear();
          AssertThrow(
            std::string(e.what()).find("did not find any cells") ==
              std::string::npos,
            dealii::ExcMessage(
              "The mesh file '" + path + "' holds no " + std::to_string(dim) +
              "D cells, only lower-dimensional elements (a "
              "surface or curve mesh). Mesh the volume: gmsh -" +
              std::to_string(dim) + " with a Physical " +
              (dim == 3 ? "Volume" : (dim == 2 ? "Surface" : "Curve")) +
              " for the cells."));
          AssertThrow(false,
                      dealii::ExcMessage(
                        "The mesh file '" + path + "' is not a readable " +
                        std::to_string(dim) +
                        "D gmsh mesh (truncated, wrong format, or cells of "
                        "another dimension). deal.II says:\n" +
                        e.what()));
        }
      AssertThrow(triangulation.n_active_cells() > 0,
                  dealii::ExcMessage("The mesh file '" + path + "' holds no " +
                                     std::to_string(dim) + "D cells."));
    }



    template <int dim>
    void
    attach_spherical_boundary(dealii::Triangulation<dim> &triangulation,
                              const unsigned int          boundary_id,
                              const dealii::Point<dim>   &centre)
    {
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              cell->face(f)->boundary_id() == boundary_id)
            cell->face(f)->set_all_manifold_ids(boundary_id);
      triangulation.set_manifold(boundary_id,
                                 dealii::SphericalManifold<dim>(centre));
    }



    template void
    read_gmsh(const std::string &, dealii::Triangulation<1> &);
    template void
    read_gmsh(const std::string &, dealii::Triangulation<2> &);
    template void
    read_gmsh(const std::string &, dealii::Triangulation<3> &);
    template void
    attach_spherical_boundary(dealii::Triangulation<2> &,
                              unsigned int,
                              const dealii::Point<2> &);
    template void
    attach_spherical_boundary(dealii::Triangulation<3> &,
                              unsigned int,
                              const dealii::Point<3> &);
  } // namespace IO
} // namespace meshblend
