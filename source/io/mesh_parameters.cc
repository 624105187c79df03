#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/mesh_parameters.h>
#include <meshblend/io/parameters.h>

#include <climits>

namespace meshblend
{
  namespace IO
  {
    namespace
    {
      /// The entries of Mesh that matter on several MPI ranks only.
      void
      declare_parallel_parameters(dealii::ParameterHandler &prm,
                                  const MeshParameters     &defaults)
      {
        using namespace dealii::Patterns;
        using IO::declare;
        declare(prm,
                "Parallel mesh",
                defaults.parallel_mesh,
                Selection("auto|shared|distributed"),
                "The mesh on several MPI ranks: distributed (deal.II's "
                "parallel::distributed on p4est: each rank holds its own cells "
                "and a ghost layer, so the memory per rank falls with the "
                "ranks; FEM, the hybrids and EFG with every boundary method, "
                "for every equation in 2D and 3D, with every integration "
                "scheme and particles at the mesh vertices), shared "
                "(parallel::shared: every rank holds the whole mesh, which "
                "every method runs on), or auto (distributed for the methods "
                "that run on it, shared for the others). One rank: the serial "
                "mesh.");
        declare(
          prm,
          "Partition by cost",
          IO::parameter_text(defaults.partition_by_cost),
          Bool(),
          "On several MPI ranks: balance the ranks' cells by what each "
          "costs in the method's space (n^2 + 8 n for its n shape "
          "functions: a meshfree cell of the hybrid costs some 50 times "
          "an FE band cell), with METIS on the shared mesh and p4est's "
          "weighted repartition on the distributed one, where the space "
          "is then built a second time. false: by cell count (METIS "
          "with equal weights; p4est's space-filling curve as refined), as "
          "a graded distributed mesh always is.");
      }
    } // namespace



    void
    MeshParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const MeshParameters defaults;
      prm.enter_subsection("Mesh");
      declare(prm,
              "Mesh file",
              defaults.mesh_file,
              Anything(),
              "A gmsh .msh file (physical tags become boundary and material "
              "ids). A relative name is looked up next to the scene, in the "
              "current directory and in the build's generated meshes "
              "(meshes/*.geo). Empty: the deal.II generator below.");
      declare(prm,
              "Generator",
              defaults.generator,
              Selection("hyper_cube|hyper_rectangle"),
              "deal.II GridGenerator shape when no mesh file is given. "
              "hyper_cube: [left, right]^dim; hyper_rectangle: the box "
              "between the corners. Boundary ids 0..2dim-1 (0: x minimal, "
              "1: x maximal, 2: y minimal, ...).");
      declare(prm,
              "Generator subdivisions",
              IO::parameter_text(defaults.generator_subdivisions),
              Integer(1, 1000),
              "Cells per direction of the hyper_cube.");
      declare(prm,
              "Generator left",
              IO::parameter_text(defaults.generator_left),
              Double(),
              "hyper_cube: lower end.");
      declare(prm,
              "Generator right",
              IO::parameter_text(defaults.generator_right),
              Double(),
              "hyper_cube: upper end.");
      declare(prm,
              "Lower corner",
              IO::parameter_text(defaults.lower_corner),
              List(Double(), 1, 3),
              "hyper_rectangle: lower corner (the first dim numbers).");
      declare(prm,
              "Upper corner",
              IO::parameter_text(defaults.upper_corner),
              List(Double(), 1, 3),
              "hyper_rectangle: upper corner.");
      declare(prm,
              "Rectangle subdivisions",
              IO::parameter_text(defaults.rectangle_subdivisions),
              List(Integer(1, 1000), 1, 3),
              "hyper_rectangle: cells per direction.");
      declare(prm,
              "Initial refinement",
              IO::parameter_text(defaults.initial_refinement),
              Integer(0, 12),
              "Global refinements before the first level.");
      declare(prm,
              "Refinements",
              IO::parameter_text(defaults.refinements),
              Integer(1, 12),
              "Number of levels, each refined once more; with more than one, "
              "a convergence table with rates is printed and written.");
      declare(prm,
              "Spherical boundary ids",
              IO::parameter_text(defaults.spherical_boundary_ids),
              List(Integer(0, 255)),
              "Boundary ids of circular (spherical) boundary parts, which get "
              "a SphericalManifold so that refinement follows the curve.");
      declare(prm,
              "Spherical boundary center",
              IO::parameter_text(defaults.spherical_center),
              List(Double(), 1, 3),
              "Centre of those circles (the first dim numbers are used).");
      declare(prm,
              "Grading",
              IO::parameter_text(defaults.grading),
              Double(0, 4),
              "Grades a box domain's mesh (on every level, after refining) "
              "towards its lower corner: each box coordinate t goes to "
              "t^(1 + grading), so that cells and vertex particles cluster "
              "there (the far cells grow to 1 + grading times the uniform "
              "size). 0: off.");
      declare_parallel_parameters(prm, defaults);
      prm.leave_subsection();
    }



    void
    MeshParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Mesh");
      mesh_file              = prm.get("Mesh file");
      generator              = prm.get("Generator");
      generator_subdivisions = prm.get_integer("Generator subdivisions");
      generator_left         = prm.get_double("Generator left");
      generator_right        = prm.get_double("Generator right");
      lower_corner.clear();
      upper_corner.clear();
      rectangle_subdivisions.clear();
      for (const auto &v :
           dealii::Utilities::split_string_list(prm.get("Lower corner")))
        lower_corner.push_back(dealii::Utilities::string_to_double(v));
      for (const auto &v :
           dealii::Utilities::split_string_list(prm.get("Upper corner")))
        upper_corner.push_back(dealii::Utilities::string_to_double(v));
      for (const auto &v : dealii::Utilities::split_string_list(
             prm.get("Rectangle subdivisions")))
        rectangle_subdivisions.push_back(dealii::Utilities::string_to_int(v));
      initial_refinement     = prm.get_integer("Initial refinement");
      refinements            = prm.get_integer("Refinements");
      spherical_boundary_ids = id_set(prm.get("Spherical boundary ids"));
      spherical_center.clear();
      for (const auto &c : dealii::Utilities::split_string_list(
             prm.get("Spherical boundary center")))
        spherical_center.push_back(dealii::Utilities::string_to_double(c));
      grading           = prm.get_double("Grading");
      parallel_mesh     = prm.get("Parallel mesh");
      partition_by_cost = prm.get_bool("Partition by cost");
      prm.leave_subsection();
    }


    void
    MeshParameters::check(const unsigned int dim) const
    {
      if (generator == "hyper_rectangle" && mesh_file.empty())
        {
          AssertThrow(lower_corner.size() >= dim &&
                        upper_corner.size() >= dim &&
                        rectangle_subdivisions.size() >= dim,
                      dealii::ExcMessage(
                        "Mesh/Lower corner, Upper corner and Rectangle "
                        "subdivisions need " +
                        std::to_string(dim) + " entries each."));
          for (unsigned int d = 0; d < dim; ++d)
            AssertThrow(lower_corner[d] < upper_corner[d],
                        dealii::ExcMessage("Mesh/Lower corner must be below "
                                           "Mesh/Upper corner in every "
                                           "direction."));
        }
      AssertThrow(generator_left < generator_right,
                  dealii::ExcMessage(
                    "Mesh/Generator left must be below Mesh/Generator right."));
      AssertThrow(spherical_center.size() >= dim ||
                    spherical_boundary_ids.empty(),
                  dealii::ExcMessage("Mesh/Spherical boundary center needs " +
                                     std::to_string(dim) + " coordinates."));
    }
  } // namespace IO
} // namespace meshblend
