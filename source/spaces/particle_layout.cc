#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/parameters.h>
#include <meshblend/spaces/particle_layout.h>

#include <climits>

namespace meshblend
{
  namespace Spaces
  {
    void
    ParticleLayout::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const ParticleLayout defaults;
      prm.enter_subsection("Particles");
      declare(prm,
              "Refinement",
              IO::parameter_text(defaults.particle_refinement),
              Integer(0, 4),
              "Particles at the vertices of the mesh refined this many "
              "more times (EFG: all of them; the hybrid: those that are not "
              "FE nodes, e.g. 1 puts a degree-2 hybrid's particles at the Q2 "
              "nodes outside the band).");
      declare(prm,
              "Perturbation",
              IO::parameter_text(defaults.perturbation),
              Double(0, 0.49),
              "Random interior particle displacement, as a fraction of the "
              "spacing (EFG and the hybrid's particles).");
      declare(prm,
              "Seed",
              IO::parameter_text(defaults.seed),
              Integer(0),
              "Seed of that perturbation.");
      declare(prm,
              "Perturbation draws",
              "sequence",
              Selection("sequence|position"),
              "How the perturbation is drawn: sequence, from one generator "
              "seeded by Seed in the mesh's vertex order (one process, or "
              "the shared mesh on several); position, from each vertex's "
              "position and Seed, the same on any number of ranks and in "
              "any vertex order, so that the distributed mesh (Mesh/"
              "Parallel mesh) can place the particles. The two give "
              "different layouts of the same statistics.");
      declare(prm,
              "File",
              defaults.particle_file,
              Anything(),
              "A text file of particle positions (dim numbers a line) used "
              "instead of the mesh vertices (EFG). Each particle's support "
              "and volume follow the largest cell that holds it.");
      prm.leave_subsection();
    }



    void
    ParticleLayout::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Particles");
      particle_refinement = prm.get_integer("Refinement");
      perturbation        = prm.get_double("Perturbation");
      seed                = prm.get_integer("Seed");
      perturbation_draws  = prm.get("Perturbation draws") == "position"
                              ? PerturbationDraws::position
                              : PerturbationDraws::sequence;
      particle_file       = prm.get("File");
      prm.leave_subsection();
    }
  } // namespace Spaces
} // namespace meshblend
