#ifndef meshblend_linear_algebra_cell_partition_h
#define meshblend_linear_algebra_cell_partition_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/tria.h>

#include <deal.II/distributed/tria_base.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * Which MPI rank assembles which background cell.
     *
     * On a parallel deal.II triangulation (the program's
     * parallel::shared::Triangulation, partitioned by METIS with the cells'
     * costs, see LinearAlgebra::partition_by_cost) a cell belongs to the rank
     * of its subdomain id. On a serial triangulation shared by several ranks
     * each rank owns a contiguous block of the active cells in their
     * active_cell_index order, which for globally refined meshes are
     * compact patches like deal.II's z-order partition.
     *
     * On one rank (or with MPI_COMM_SELF) every cell is owned.
     */
    class CellPartition
    {
    public:
      CellPartition(const unsigned int n_active_cells,
                    const MPI_Comm     communicator)
          : communicator(communicator)
          , n_cells(std::max(1u, n_active_cells))
          , n_ranks(dealii::Utilities::MPI::n_mpi_processes(communicator))
          , rank(dealii::Utilities::MPI::this_mpi_process(communicator))
      {}

      /// The partition of @p triangulation: its subdomain ids where it is a
      /// parallel triangulation, else blocks of cells.
      template <int dim>
      CellPartition(const dealii::Triangulation<dim> &triangulation,
                    const MPI_Comm                    communicator)
          : CellPartition(triangulation.n_active_cells(), communicator)
      {
        if (n_ranks > 1 &&
            dynamic_cast<const dealii::parallel::TriangulationBase<dim> *>(
              &triangulation))
          {
            owners.resize(triangulation.n_active_cells());
            for (const auto &cell : triangulation.active_cell_iterators())
              owners[cell->active_cell_index()] = cell->subdomain_id();
          }
      }

      /// Whether the cells' owners come from the triangulation.
      bool
      from_triangulation() const
      {
        return !owners.empty();
      }

      /// The rank that assembles the cell of this active_cell_index.
      unsigned int
      owner(const unsigned int active_cell_index) const
      {
        if (!owners.empty())
          return owners[active_cell_index];
        return static_cast<unsigned int>(
          static_cast<std::uint64_t>(active_cell_index) * n_ranks / n_cells);
      }

      bool
      is_mine(const unsigned int active_cell_index) const
      {
        return n_ranks == 1 || owner(active_cell_index) == rank;
      }

      MPI_Comm
      comm() const
      {
        return communicator;
      }
      unsigned int
      size() const
      {
        return n_ranks;
      }
      unsigned int
      this_rank() const
      {
        return rank;
      }

    private:
      MPI_Comm     communicator;
      unsigned int n_cells;
      unsigned int n_ranks;
      unsigned int rank;
      /// The subdomain id of every active cell of a parallel triangulation.
      std::vector<unsigned int> owners;
    };
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
