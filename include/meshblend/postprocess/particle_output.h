#ifndef meshblend_postprocess_particle_output_h
#define meshblend_postprocess_particle_output_h

#include <deal.II/base/config.h>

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
  } // namespace Postprocess
} // namespace meshblend

#endif
