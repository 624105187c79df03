#ifndef meshblend_spaces_vertex_particles_h
#define meshblend_spaces_vertex_particles_h

#include <deal.II/base/config.h>

#include <deal.II/base/bounding_box.h>

#include <deal.II/grid/tria.h>

#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/spaces/particle_settings.h>

#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * One particle at every used vertex of @p mesh whose entry in @p skip is
     * false (all of them for an empty @p skip), with support radius
     * dilation * h_j, h_j the largest cell size (diameter / sqrt(dim))
     * around the vertex, so that every cell the vertex touches lies well
     * inside its support, and nodal volume the share of the adjacent cells'
     * measures. Interior particles are moved by up to perturbation * h_j per
     * direction, drawn as @p draws says; boundary particles stay.
     *
     * With @p per_direction (box supports) the half-width in direction d is
     * dilation times the largest extent in d of the adjacent cells' bounding
     * boxes instead: on stretched cells an isotropic radius follows the long
     * side, so a box would reach over many rows of particles across it.
     */
    template <int dim>
    Meshfree::ParticleCloud<dim>
    vertex_particles(const dealii::Triangulation<dim> &mesh,
                     double                            dilation,
                     double                            perturbation  = 0,
                     unsigned int                      seed          = 1,
                     const std::vector<bool>          &skip          = {},
                     bool                              per_direction = false,
                     PerturbationDraws draws = PerturbationDraws::sequence);

    /**
     * @p vertex moved by up to @p amplitude per direction, by numbers drawn
     * from where the vertex is and @p seed (Base::name_of_point), not from
     * a sequence: every rank of a distributed mesh moves the vertices of
     * its cells as one process would, without the others' draws.
     */
    template <int dim>
    dealii::Point<dim>
    perturbed_position(const dealii::Point<dim> &vertex,
                       double                    amplitude,
                       unsigned int              seed);

    /**
     * The box whose meeting particle supports live on @p cell: the
     * vertices' box widened by a tenth of the diameter, which also covers
     * the mapped quadrature points of curved boundary cells. Sparsity and
     * shape data use the same box, so they agree on each cell's particles.
     */
    template <int dim>
    dealii::BoundingBox<dim>
    particle_query_box(
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
    {
      auto box = cell->bounding_box();
      box.extend(0.1 * cell->diameter());
      return box;
    }
  } // namespace Spaces
} // namespace meshblend

#endif
