#ifndef meshblend_spaces_particle_settings_h
#define meshblend_spaces_particle_settings_h

#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

namespace meshblend
{
  namespace Spaces
  {
    /// How perturbed particles draw their displacements.
    enum class PerturbationDraws
    {
      /// From one generator seeded by the seed, in the mesh's vertex order:
      /// one process or the shared mesh, where every rank has every vertex.
      sequence,
      /// Per vertex, from where the vertex is and the seed
      /// (perturbed_position()): the same on any number of ranks and in any
      /// vertex order, so a distributed mesh can place them.
      position
    };

    /**
     * What every meshfree space (EFG, the hybrid) needs to place its
     * particles and build their shape functions: one struct, so that a
     * scene fills it once for whichever space a method asks for.
     */
    struct ParticleSettings
    {
      /// Degree the particle basis reproduces (for the hybrid also the
      /// FE_Q degree of the band).
      unsigned int         degree     = 1;
      Meshfree::Correction correction = Meshfree::Correction::mls;
      /// Support radius = dilation * local particle spacing h_j; 0: 2.5 for
      /// degree 1, 3.5 for degree 2 (below these the transition cells'
      /// moment matrices are singular on a lattice, DESIGN §2).
      double dilation = 0;
      /**
       * Hybrid: the dilation of the particles whose supports (at the
       * dilation above) reach no transition cell; 0: the same. Those
       * supports need not bridge the band's missing particles, and a
       * smaller one gives the checkerboard more energy (fewer CG
       * iterations, SOLVER-NOTES); the particles that meet the transition
       * keep the larger support their moment matrices need.
       */
      double                 interior_dilation = 0;
      Meshfree::KernelType   kernel = Meshfree::KernelType::wendland_c2;
      Meshfree::SupportShape shape  = Meshfree::SupportShape::ball;
      /// Particles at the vertices of the mesh refined this many more times
      /// (the background cells stay those of the mesh).
      unsigned int particle_refinement = 0;
      /// Interior particles moved by up to this fraction of their spacing
      /// in each direction (seeded, reproducible); must be below 0.5. Off
      /// a lattice the particle part loses the superconvergence of uniform
      /// layouts.
      double       perturbation = 0;
      unsigned int seed         = 1;
      /// How the perturbation is drawn: a distributed mesh needs position.
      PerturbationDraws perturbation_draws = PerturbationDraws::sequence;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
