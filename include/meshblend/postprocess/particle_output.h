#ifndef meshblend_postprocess_particle_output_h
#define meshblend_postprocess_particle_output_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>

#include <deal.II/lac/vector.h>

#include <meshblend/meshfree/particle_cloud.h>

#include <string>

namespace meshblend
{
  namespace Postprocess
  {
    /**
     * Writes a particle cloud as a VTU point cloud for ParaView (one vertex
     * cell per particle), with the support radius (largest half-width), the
     * radii per direction, the nodal volume, and, when given, the particle
     * parameters u_j (one per particle). ParaView's "Glyph" filter with a
     * sphere scaled by support_radius shows the supports. Written atomically.
     */
    template <int dim>
    void
    write_particles_vtu(const Meshfree::ParticleCloud<dim> &cloud,
                        const std::string                  &filename,
                        const dealii::Vector<double> *parameters = nullptr);

    /**
     * The particles of several ranks, each writing its @p own particles
     * (with their @p parameters, if given) into the piece stem.RRRR.vtu of
     * @p filename = stem.vtu, and rank 0 the record stem.pvtu that lists the
     * pieces: on a distributed mesh no rank gathers the particles of all.
     */
    template <int dim>
    void
    write_particle_pieces(const Meshfree::ParticleCloud<dim> &own,
                          const std::string                  &filename,
                          const dealii::Vector<double>       *parameters,
                          MPI_Comm                            communicator);
  } // namespace Postprocess
} // namespace meshblend

#endif
