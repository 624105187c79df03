#ifndef meshblend_io_mesh_parameters_h
#define meshblend_io_mesh_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace IO
  {
    /// Mesh/*: the coarse mesh (a gmsh file or a deal.II generator) and its
    /// levels.
    struct MeshParameters
    {
      /// A gmsh .msh file, or empty for the deal.II generator below.
      std::string  mesh_file;
      std::string  generator              = "hyper_cube";
      unsigned int generator_subdivisions = 4;
      double       generator_left = 0, generator_right = 1;
      /// hyper_rectangle: corners and cells per direction (the first dim
      /// entries are used).
      std::vector<double> lower_corner = {0, 0, 0}, upper_corner = {1, 1, 1};
      std::vector<unsigned int> rectangle_subdivisions = {4, 4, 4};
      unsigned int              initial_refinement     = 0;
      double                    grading                = 0;
      unsigned int              refinements = 1; ///< number of levels
      std::set<unsigned int>    spherical_boundary_ids;
      std::vector<double>       spherical_center = {0, 0, 0};
      /// auto, shared or distributed (App::parallel_mesh).
      std::string parallel_mesh = "auto";
      /// Whether the ranks' cells are balanced by their cost in the space
      /// (LinearAlgebra::partition_by_cost) rather than by their count.
      bool partition_by_cost = true;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /// Refuses a generated mesh that a problem of dimension @p dim cannot
      /// have (corners, subdivisions, intervals, centres).
      void
      check(unsigned int dim) const;
    };
  } // namespace IO
} // namespace meshblend

#endif
