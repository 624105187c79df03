#ifndef meshblend_base_distributed_mesh_h
#define meshblend_base_distributed_mesh_h

#include <deal.II/base/config.h>

#include <deal.II/grid/tria.h>

#include <deal.II/distributed/tria_base.h>

namespace meshblend
{
  namespace Base
  {
    /**
     * Whether @p triangulation is distributed (p4est): no rank sees every
     * cell, so counts and extrema over cells need a sum or a maximum over
     * the ranks, and a DoF is known only near the rank's own cells.
     */
    template <int dim>
    bool
    is_distributed(const dealii::Triangulation<dim> &triangulation)
    {
      return dynamic_cast<
               const dealii::parallel::DistributedTriangulationBase<dim> *>(
               &triangulation) != nullptr;
    }
  } // namespace Base
} // namespace meshblend

#endif
