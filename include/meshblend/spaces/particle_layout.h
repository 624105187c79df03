#ifndef meshblend_spaces_particle_layout_h
#define meshblend_spaces_particle_layout_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <meshblend/spaces/particle_settings.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /// Particles/*: where the particles of EFG and of the hybrid sit (mesh
    /// vertices, refined vertices, perturbed, or a file).
    struct ParticleLayout
    {
      unsigned int particle_refinement = 0;
      double       perturbation        = 0;
      unsigned int seed                = 1;
      /// How the perturbation is drawn (a sequence: one process or the
      /// shared mesh; by position: any mesh).
      PerturbationDraws perturbation_draws = PerturbationDraws::sequence;
      std::string       particle_file;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Spaces
} // namespace meshblend

#endif
