#ifndef meshblend_linear_algebra_local_constraints_h
#define meshblend_linear_algebra_local_constraints_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>

#include <deal.II/grid/tria.h>

#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/spaces/approximation_space.h>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * Empties @p constraints for a new set-up. On a distributed mesh it lets
     * them store the lines of the DoFs of the rank's own cells only
     * (dofs_of_own_cells() with @p components, AffineConstraints' local
     * lines); elsewhere every line, as before.
     *
     * An AffineConstraints without local lines looks its lines up in an
     * array indexed by the global DoF number, as long as the largest line
     * added: on a distributed mesh, where a rank's boundary DoFs may carry
     * any number up to the global count, an array of global length on every
     * rank, from the first boundary line on. With local lines it is as long
     * as the rank's own set. A line outside it is not stored: the spaces
     * ask can_store_line() (deal.II's interpolate_boundary_values does too),
     * which drops the boundary DoFs of ghost cells that no own cell uses.
     *
     * Unknowns after the space's (Lagrange multipliers) that this rank's
     * cells use are @p extra_lines, whose size is the count of every row;
     * they carry no constraint, but the assembly asks about them.
     */
    template <int dim>
    void
    prepare_constraints(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const CellPartition                   &partition,
      unsigned int                           components,
      dealii::AffineConstraints<double>     &constraints,
      const dealii::IndexSet                &extra_lines = dealii::IndexSet());
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
