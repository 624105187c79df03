#ifndef meshblend_parallel_cell_partition_h
#define meshblend_parallel_cell_partition_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace meshblend
{
  namespace Parallel
  {
    /**
     * Which MPI rank assembles which background cell. Every rank holds the
     * whole (replicated) mesh and particle cloud, as with
     * parallel::shared::Triangulation, and owns a contiguous block of the
     * active cells in their active_cell_index order. For meshes refined
     * globally from a coarse mesh that order follows the coarse cells and
     * then their children recursively, so the blocks are compact patches,
     * like deal.II's z-order partition.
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

      /**
       * Moves the block boundaries so that every rank gets about the same
       * sum of @p weights (one per active cell, in active_cell_index
       * order): the cost of a cell varies by far more than its count does
       * (an FE cell of the hybrid against a meshfree one).
       */
      void
      balance(const std::vector<double> &weights)
      {
        if (n_ranks == 1 || weights.empty())
          return;
        double total = 0;
        for (const double w : weights)
          total += w;
        first_cell.assign(n_ranks + 1,
                          static_cast<unsigned int>(weights.size()));
        first_cell[0]    = 0;
        double       sum = 0;
        unsigned int r   = 1;
        for (unsigned int c = 0; c < weights.size() && r < n_ranks; ++c)
          {
            sum += weights[c];
            while (r < n_ranks && sum >= total * r / n_ranks)
              first_cell[r++] = c + 1;
          }
      }

      /// The rank that assembles the cell of this active_cell_index.
      unsigned int
      owner(const unsigned int active_cell_index) const
      {
        if (!first_cell.empty())
          return static_cast<unsigned int>(
                   std::upper_bound(first_cell.begin() + 1,
                                    first_cell.end() - 1,
                                    active_cell_index) -
                   first_cell.begin()) -
                 1;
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
      /// After balance(): rank r owns cells [first_cell[r], first_cell[r+1]).
      std::vector<unsigned int> first_cell;
    };
  } // namespace Parallel
} // namespace meshblend

#endif
