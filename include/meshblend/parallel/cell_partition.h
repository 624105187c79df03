#ifndef meshblend_parallel_cell_partition_h
#define meshblend_parallel_cell_partition_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/tria.h>

#include <deal.II/distributed/tria_base.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace meshblend
{
  namespace Parallel
  {
    /**
     * Which MPI rank assembles which background cell.
     *
     * On a parallel deal.II triangulation (the program's
     * parallel::shared::Triangulation, partitioned by METIS with the cells'
     * costs, see Parallel::partition_by_cost) a cell belongs to the rank of
     * its subdomain id. On a serial triangulation shared by several ranks
     * each rank owns a contiguous block of the active cells in their
     * active_cell_index order, which for globally refined meshes are
     * compact patches like deal.II's z-order partition; balance() moves the
     * block boundaries by cost.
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

      /// Whether the cells' owners come from the triangulation (balance()
      /// then leaves them alone).
      bool
      from_triangulation() const
      {
        return !owners.empty();
      }

      /**
       * Moves the block boundaries so that every rank gets about the same
       * sum of @p weights (one per active cell, in active_cell_index
       * order): the cost of a cell varies by far more than its count does
       * (an FE cell of the hybrid against a meshfree one).
       */
      void
      balance(const std::vector<double> &weights)
      {
        if (n_ranks == 1 || weights.empty() || from_triangulation())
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
        if (!owners.empty())
          return owners[active_cell_index];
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
      /// The subdomain id of every active cell of a parallel triangulation.
      std::vector<unsigned int> owners;
    };
  } // namespace Parallel
} // namespace meshblend

#endif
