#ifndef meshblend_base_rank_range_h
#define meshblend_base_rank_range_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/types.h>

namespace meshblend
{
  namespace Base
  {
    /// A rank's run in a numbering where every rank's items follow those of
    /// the ranks before it: where the run starts, and how many items there
    /// are on all ranks.
    struct RankRange
    {
      dealii::types::global_dof_index first = 0;
      dealii::types::global_dof_index total = 0;
    };

    /// The run of @p count items of this rank (a collective call).
    inline RankRange
    rank_range(const dealii::types::global_dof_index count,
               const MPI_Comm                        communicator)
    {
      const auto counts =
        dealii::Utilities::MPI::all_gather(communicator, count);
      const unsigned int rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      RankRange range;
      for (unsigned int r = 0; r < counts.size(); ++r)
        {
          if (r < rank)
            range.first += counts[r];
          range.total += counts[r];
        }
      return range;
    }
  } // namespace Base
} // namespace meshblend

#endif
