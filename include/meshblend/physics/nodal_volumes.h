#ifndef meshblend_physics_nodal_volumes_h
#define meshblend_physics_nodal_volumes_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>

#include <utility>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The nodal volume of each particle of @p space's cloud (own and ghost
     * particles on a distributed mesh): the measure of the Gauss points of
     * the meshfree cells that lie nearer to it than to any other particle,
     * a Voronoi cell inside the meshfree zone (for particles at the
     * vertices of a uniform mesh: the dual cell). The hybrid's transition
     * cells keep their Gauss points, so their measure is not counted again
     * in the volumes.
     *
     * A Gauss point equidistant from several particles belongs to the one
     * with the lexicographically smallest position, so the volumes do not
     * depend on how the particles are numbered. On a distributed mesh each
     * rank sums its own cells' Gauss points and the partial sums meet at
     * the particles' owners, which return them to the ranks that hold the
     * particle as a ghost: every rank gets the volumes one process gets, to
     * round-off. A rank holds every particle whose support box meets the
     * bounding box of its cells, so a particle it does not hold lies
     * farther from a Gauss point than the smallest support half-width r of
     * all particles plus the point's depth in that box. A point whose
     * nearest held particle lies within that distance has it as its
     * nearest particle; a run with a point where it does not (strongly
     * graded particles near a rank's edge) is refused with a message.
     */
    template <int dim>
    std::vector<double>
    nodal_volumes(const dealii::Triangulation<dim>      &triangulation,
                  const Spaces::ApproximationSpace<dim> &space,
                  const dealii::Quadrature<dim>         &gauss);

    /**
     * Per active cell, the particle points it integrates, in reference
     * coordinates, each with its nodal volume: every particle of positive
     * volume is integrated once, in one cell that holds it, the same cell
     * however the mesh is split (among the cells holding it, a meshfree one
     * before a transition one, then the one whose centre comes first
     * lexicographically). On a distributed
     * mesh a rank lists the points of its own cells only.
     */
    template <int dim>
    std::vector<std::vector<std::pair<dealii::Point<dim>, double>>>
    place_nodal_points(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const std::vector<double>             &volumes);
  } // namespace Physics
} // namespace meshblend

#endif
