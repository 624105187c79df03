#include <deal.II/grid/grid_tools.h>

#include <meshblend/parallel/partition_by_cost.h>

#include <algorithm>

namespace meshblend
{
  namespace Parallel
  {
    template <int dim>
    void
    partition_by_cost(
      dealii::parallel::shared::Triangulation<dim> &triangulation,
      const Spaces::ApproximationSpace<dim>        &space)
    {
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(
        triangulation.get_communicator());
      if (n_ranks == 1)
        return;
      AssertThrow(triangulation.n_active_cells() >= n_ranks,
                  dealii::ExcMessage(
                    "The mesh has " +
                    std::to_string(triangulation.n_active_cells()) +
                    " cells for " + std::to_string(n_ranks) +
                    " MPI ranks: every rank needs a cell. Refine the mesh "
                    "(Mesh/Initial refinement) or run on fewer ranks."));
      std::vector<unsigned int> weights(triangulation.n_active_cells());
      std::vector<dealii::types::global_dof_index> dofs;
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          space.get_dof_indices(cell, dofs);
          const unsigned int n               = dofs.size();
          weights[cell->active_cell_index()] = std::max(1u, n * n + 8 * n);
        }
      dealii::GridTools::partition_triangulation(n_ranks,
                                                 weights,
                                                 triangulation);
    }

    template void
    partition_by_cost(dealii::parallel::shared::Triangulation<1> &,
                      const Spaces::ApproximationSpace<1> &);
    template void
    partition_by_cost(dealii::parallel::shared::Triangulation<2> &,
                      const Spaces::ApproximationSpace<2> &);
    template void
    partition_by_cost(dealii::parallel::shared::Triangulation<3> &,
                      const Spaces::ApproximationSpace<3> &);
  } // namespace Parallel
} // namespace meshblend
