#ifndef meshblend_spaces_particle_file_h
#define meshblend_spaces_particle_file_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/tria.h>

#include <deal.II/fe/mapping.h>

#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/spaces/distributed_particles.h>

#include <string>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * The particles of a text file (dim numbers a line; '#' starts a
     * comment), each with support radius dilation * h and volume h^dim, h
     * the size (diameter / sqrt(dim)) of the largest cell that holds it: a
     * particle on a face or at a vertex of @p mesh gets the same h whichever
     * cell a search finds first. Refuses, naming file and line, a line that
     * is not dim finite numbers, a particle outside the mesh and one that
     * repeats another's position (a singular system).
     */
    template <int dim>
    Meshfree::ParticleCloud<dim>
    file_particles(const dealii::Triangulation<dim> &mesh,
                   const dealii::Mapping<dim>       &mapping,
                   const std::string                &file,
                   double                            dilation);

    /**
     * The same particles on a parallel::distributed @p mesh, without any
     * rank holding them all: every rank reads the file as a stream and
     * keeps the particles its own cells hold (a particle on the faces of
     * several ranks' cells goes to the lowest of them, as the cells around
     * it are known to each), numbered in file order within each rank after
     * those of the ranks before it; then the ghost particles whose supports
     * reach its cells arrive as for distributed_vertex_particles(). A
     * particle that no rank holds lies outside the mesh; the first such
     * line is named on every rank.
     */
    template <int dim>
    DistributedParticles<dim>
    distributed_file_particles(const dealii::Triangulation<dim> &mesh,
                               const dealii::Mapping<dim>       &mapping,
                               const std::string                &file,
                               double                            dilation,
                               MPI_Comm                          communicator);
  } // namespace Spaces
} // namespace meshblend

#endif
