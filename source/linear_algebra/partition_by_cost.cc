#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/linear_algebra/partition_by_cost.h>

#include <algorithm>

namespace meshblend
{
  namespace LinearAlgebra
  {
    template <int dim>
    void
    partition_by_cost(dealii::Triangulation<dim>            &mesh,
                      const Spaces::ApproximationSpace<dim> &space)
    {
      auto *shared =
        dynamic_cast<dealii::parallel::shared::Triangulation<dim> *>(&mesh);
      if (!shared)
        return;
      auto              &triangulation = *shared;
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

    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    make_triangulation(const MPI_Comm communicator, const ParallelMesh kind)
    {
      const bool parallel =
        dealii::Utilities::MPI::job_supports_mpi() &&
        dealii::Utilities::MPI::n_mpi_processes(communicator) > 1;
      if constexpr (dim > 1)
        if (parallel && kind == ParallelMesh::distributed)
          return std::make_unique<
            dealii::parallel::distributed::Triangulation<dim>>(communicator);
      Assert(kind == ParallelMesh::shared || dim > 1,
             dealii::ExcMessage("p4est meshes have two or three dimensions."));
      if (parallel)
        return std::make_unique<dealii::parallel::shared::Triangulation<dim>>(
          communicator,
          dealii::Triangulation<dim>::none,
          false,
          dealii::parallel::shared::Triangulation<
            dim>::partition_custom_signal);
      return std::make_unique<dealii::Triangulation<dim>>();
    }



    template void
    partition_by_cost(dealii::Triangulation<1> &,
                      const Spaces::ApproximationSpace<1> &);
    template std::unique_ptr<dealii::Triangulation<1>>
      make_triangulation(MPI_Comm, ParallelMesh);
    template void
    partition_by_cost(dealii::Triangulation<2> &,
                      const Spaces::ApproximationSpace<2> &);
    template std::unique_ptr<dealii::Triangulation<2>>
      make_triangulation(MPI_Comm, ParallelMesh);
    template void
    partition_by_cost(dealii::Triangulation<3> &,
                      const Spaces::ApproximationSpace<3> &);
    template std::unique_ptr<dealii::Triangulation<3>>
      make_triangulation(MPI_Comm, ParallelMesh);
  } // namespace LinearAlgebra
} // namespace meshblend
