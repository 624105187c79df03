#ifndef meshblend_spaces_distributed_particles_h
#define meshblend_spaces_distributed_particles_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/tria.h>

#include <meshblend/meshfree/particle_cloud.h>

#include <memory>
#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * The particles one rank of a distributed mesh holds: its own, then the
     * ghost particles of other ranks whose supports may reach its cells,
     * each with the global index of its DoF.
     */
    template <int dim>
    struct DistributedParticles
    {
      /// Owned particles first (in global order), then the ghosts.
      Meshfree::ParticleCloud<dim> cloud;
      /// The global index of every particle of the cloud.
      std::vector<dealii::types::global_dof_index> global_index;
      /// How many of the cloud's particles are this rank's.
      unsigned int n_owned = 0;
      /// The global indices of the owned particles: one contiguous range.
      dealii::IndexSet owned;
      /// The particles of all ranks.
      dealii::types::global_dof_index n_global = 0;
    };

    /**
     * Vertex particles (as vertex_particles() places them, moved by the same
     * @p perturbation drawn by position) on a parallel::distributed @p mesh,
     * without any rank holding them all.
     *
     * A particle sits at each vertex of the locally owned cells; its
     * spacing, nodal volume and support come from the cells around it,
     * which p4est's ghost layer (all cells that share a vertex with an
     * owned one) provides, so they equal the serial ones. It belongs to the
     * lowest rank among the owners of those cells; each rank numbers its
     * own after those of the ranks before it. A rank then sends each own
     * particle whose support box meets another rank's cells (the bounding
     * box of that rank's owned cells, widened by the cell search's 0.1 cell
     * diameter) to that rank (Utilities::MPI::some_to_some), so every
     * particle whose support reaches a cell is known to the rank that owns
     * the cell. A vertex marked in @p skip (the hybrid's FE nodes; empty:
     * none) gets no particle; the marks of the vertices of owned cells
     * must be right. A particle is moved from its vertex as
     * vertex_particles() moves it (perturbed_position(), which draws from
     * where the vertex is), before it travels: its support and volume stay
     * the vertex's.
     *
     * With Particles/Refinement @p mesh is refined_copy() of the mesh the
     * space lives on, @p space_mesh: the particles sit at the copy's
     * vertices, and the ghosts go where the supports reach @p space_mesh's
     * cells.
     */
    template <int dim>
    DistributedParticles<dim>
    distributed_vertex_particles(
      const dealii::Triangulation<dim> &mesh,
      double                            dilation,
      bool                              per_direction,
      const MPI_Comm                    communicator,
      const std::vector<bool>          &skip         = {},
      double                            perturbation = 0,
      unsigned int                      seed         = 1,
      const dealii::Triangulation<dim> *space_mesh   = nullptr);

    /**
     * A copy of the distributed @p mesh refined @p refinement more times on
     * the same partition: each rank owns the children of its cells, and
     * the cells it knows are children of cells it knows (the distributed
     * mesh repartitions only when asked, LinearAlgebra::make_triangulation,
     * and the copy inherits that). Its vertices are where serial runs put
     * the particles of Particles/Refinement (their own refined copy).
     */
    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    refined_copy(const dealii::Triangulation<dim> &mesh,
                 unsigned int                      refinement);

    /**
     * Completes @p particles, whose cloud holds this rank's own particles
     * (n_owned of them, nothing else yet): numbers them after those of the
     * ranks before it (global_index, owned, n_global), then sends each to
     * every other rank whose cells of @p mesh its support may reach and
     * appends the particles the others send as ghosts.
     */
    template <int dim>
    void
    number_and_share_particles(const dealii::Triangulation<dim> &mesh,
                               MPI_Comm                          communicator,
                               DistributedParticles<dim>        &particles);
  } // namespace Spaces
} // namespace meshblend

#endif
