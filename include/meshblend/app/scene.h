#ifndef meshblend_app_scene_h
#define meshblend_app_scene_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <meshblend/app/expectation_parameters.h>
#include <meshblend/app/method_parameters.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/output_parameters.h>
#include <meshblend/boundary/weak_dirichlet_settings.h>
#include <meshblend/io/mesh_parameters.h>
#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/physics/diffusion_parameters.h>
#include <meshblend/physics/elasticity_parameters.h>
#include <meshblend/physics/wave_parameters.h>
#include <meshblend/spaces/particle_layout.h>

#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /**
     * A scene: everything one run of the meshblend program needs, read from
     * a deal.II parameter file. It aggregates the parameter structs of the
     * classes that use them, each of which declares and parses its own
     * entries (with one default and one documentation text each); the Problem
     * section is the scene's own. Every entry is declared with a pattern, so
     * that an unknown entry or a value out of range is an error naming the line
     * and what is allowed (ParameterHandler does that); check() holds the
     * checks that relate several sections, and check_entries_apply() refuses
     * the entries that the chosen equation and methods would ignore.
     */
    struct Scene
    {
      // Problem
      unsigned int dimension = 2;
      std::string  title;
      /// "diffusion", "elasticity" or "wave".
      std::string equation = "diffusion";

      IO::MeshParameters              mesh;
      Physics::DiffusionParameters    diffusion;
      Physics::ElasticityParameters   elasticity;
      Physics::WaveParameters         wave;
      Spaces::ParticleLayout          particles;
      MethodParameters                method;
      Boundary::WeakDirichletSettings weak_dirichlet;
      LinearAlgebra::SolverSettings   solver;
      OutputParameters                output;
      ExpectationParameters           expectations;

      /// The directory relative file names are looked up in first.
      std::string scene_directory = ".";

      /// Declares every entry, with its pattern and documentation.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this scene.
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /// Checks that relate several entries; throws saying what to change.
      void
      check() const;
      /// Refuses an expectation comparing two methods that Method/Compare
      /// does not both hold (before any method runs).
      void
      check_expected_pairs() const;
      /// Throws, naming them, when entries of @p prm that this scene's
      /// equation or methods do not use differ from their defaults.
      void
      check_entries_apply(dealii::ParameterHandler &prm) const;
      /// The entries that decide whether a method can run on a distributed
      /// mesh (why_shared_mesh()).
      DistributedConditions
      distributed_conditions() const;
    };

    /// The default scene (the README's main job) as parameter-file text.
    std::string
    default_scene_text();

    /**
     * Parses a scene file (or the default scene when @p filename is empty),
     * then applies each "Section/Entry=value" of @p overrides. Errors name
     * the file, the line, the entry and the allowed values.
     */
    Scene
    read_scene(const std::string              &filename,
               const std::vector<std::string> &overrides);

    /**
     * Prints every entry of the scene (its values after @p overrides, with
     * documentation and allowed values) as a parameter file that reads back
     * as the same scene.
     */
    void
    print_scene_parameters(const std::string              &filename,
                           const std::vector<std::string> &overrides,
                           std::ostream                   &out);
  } // namespace App
} // namespace meshblend

#endif
