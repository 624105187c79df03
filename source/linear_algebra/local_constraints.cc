#include <meshblend/base/distributed_mesh.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/linear_algebra/local_constraints.h>

namespace meshblend
{
  namespace LinearAlgebra
  {
    template <int dim>
    void
    prepare_constraints(const dealii::Triangulation<dim>      &triangulation,
                        const Spaces::ApproximationSpace<dim> &space,
                        const CellPartition                   &partition,
                        const unsigned int                     components,
                        dealii::AffineConstraints<double>     &constraints,
                        const dealii::IndexSet                &extra_lines)
    {
      // reinit() rather than clear(): clear() keeps the local lines of an
      // earlier set-up.
      if (!Base::is_distributed(triangulation))
        {
          constraints.reinit();
          return;
        }
      const auto own =
        dofs_of_own_cells(triangulation, space, partition, components);
      if (extra_lines.size() == 0)
        {
          constraints.reinit(own);
          return;
        }
      dealii::IndexSet lines(extra_lines.size());
      lines.add_indices(own);
      lines.add_indices(extra_lines);
      lines.compress();
      constraints.reinit(lines);
    }



#define MESHBLEND_INSTANTIATE(dim)                                           \
  template void prepare_constraints(const dealii::Triangulation<dim> &,      \
                                    const Spaces::ApproximationSpace<dim> &, \
                                    const CellPartition &,                   \
                                    unsigned int,                            \
                                    dealii::AffineConstraints<double> &,     \
                                    const dealii::IndexSet &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace LinearAlgebra
} // namespace meshblend
