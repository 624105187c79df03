#ifndef meshblend_spaces_checkerboard_h
#define meshblend_spaces_checkerboard_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>

#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * The node-to-node (checkerboard) pattern on the DoFs of @p dofs: +1 or
     * -1 for each, in the set's order, the colour of the mesh vertex
     * nearest to where the DoF sits in a two-colouring of the vertices
     * along the cells' edges. For particles at the vertices this is the
     * (-1)^(i + j) of a lattice; FE nodes between vertices take the colour
     * of one of their vertices.
     *
     * Why: this pattern is the mode that MLS functions of a wide support
     * nearly cannot see (SOLVER-NOTES: its energy is 2e-5 of the largest
     * for the cubic spline at dilation 2.5), and an AMG smoother cannot
     * damp what the matrix gives no energy. Its Rayleigh quotient
     * (LinearAlgebra::checkerboard_quotient) says so before the iteration
     * count does.
     *
     * A mesh whose vertex graph has odd cycles (a triangle of quads at a
     * hole, before refinement) has no two-colouring; the breadth-first
     * colouring then disagrees along a seam, and the pattern is a
     * checkerboard everywhere else. Particles at the vertices of a refined
     * copy (Particles/Refinement) sit between the mesh's vertices: the
     * pattern is then the mesh's checkerboard, not the particles' highest
     * mode. Empty on a parallel::distributed mesh,
     * where no rank sees every vertex to colour them alike.
     */
    template <int dim>
    std::vector<double>
    checkerboard_signs(const dealii::Triangulation<dim> &triangulation,
                       const ApproximationSpace<dim>    &space,
                       const dealii::IndexSet           &dofs);
  } // namespace Spaces
} // namespace meshblend

#endif
