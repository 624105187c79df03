#include <meshblend/linear_algebra/local_constraints.h>

namespace meshblend
{
  namespace LinearAlgebra
  {
    void
    localize_constraints(const dealii::IndexSet            &relevant,
                         dealii::AffineConstraints<double> &constraints)
    {
      dealii::IndexSet lines = relevant;
      for (const auto &line : constraints.get_lines())
        {
          lines.add_index(line.index);
          for (const auto &entry : line.entries)
            lines.add_index(entry.first);
        }
      lines.compress();
      dealii::AffineConstraints<double> local(lines);
      for (const auto &line : constraints.get_lines())
        {
          local.add_line(line.index);
          local.add_entries(line.index, line.entries);
          local.set_inhomogeneity(line.index, line.inhomogeneity);
        }
      local.close();
      // clear() gives the global-length array back (copy_from alone
      // would keep its capacity).
      constraints.clear();
      constraints.copy_from(local);
    }
  } // namespace LinearAlgebra
} // namespace meshblend
