#include <deal.II/base/exceptions.h>

#include <deal.II/lac/trilinos_vector.h>

#include <meshblend/linear_algebra/sum_over_holders.h>

#include <limits>
#include <string>

namespace meshblend
{
  namespace LinearAlgebra
  {
    namespace
    {
      /// The entries [block * i, block * (i + 1)) of every i of @p dofs.
      dealii::IndexSet
      blocks_of(const dealii::IndexSet &dofs, const unsigned int block)
      {
        // Epetra's global indices are ints.
        AssertThrow(dofs.size() <= static_cast<dealii::types::global_dof_index>(
                                     std::numeric_limits<int>::max() / block),
                    dealii::ExcMessage(
                      "sum_over_holders: " + std::to_string(dofs.size()) +
                      " DoFs times " + std::to_string(block) +
                      " values each exceed Epetra's 32-bit indices."));
        dealii::IndexSet result(dofs.size() * block);
        for (auto range = dofs.begin_intervals(); range != dofs.end_intervals();
             ++range)
          result.add_range(block * *range->begin(),
                           block * (range->last() + 1));
        result.compress();
        return result;
      }
    } // namespace



    void
    sum_over_holders(const dealii::IndexSet &owned,
                     const dealii::IndexSet &held,
                     const unsigned int      block,
                     const MPI_Comm          communicator,
                     std::vector<double>    &values)
    {
      AssertDimension(values.size(), block * held.n_elements());
      Assert(owned.size() == held.size(),
             dealii::ExcDimensionMismatch(owned.size(), held.size()));
      const auto owned_entries = blocks_of(owned, block);
      const auto held_entries  = blocks_of(held, block);
      std::vector<dealii::types::global_dof_index> entries;
      entries.reserve(values.size());
      for (const auto i : held_entries)
        entries.push_back(i);

      dealii::TrilinosWrappers::MPI::Vector shares;
      shares.reinit(owned_entries, held_entries, communicator, true);
      shares = 0;
      shares.add(entries, values);
      shares.compress(dealii::VectorOperation::add);
      dealii::TrilinosWrappers::MPI::Vector totals(owned_entries,
                                                   held_entries,
                                                   communicator);
      totals = shares;
      totals.extract_subvector_to(entries, values);
    }
  } // namespace LinearAlgebra
} // namespace meshblend
