#ifndef meshblend_physics_local_systems_h
#define meshblend_physics_local_systems_h

#include <deal.II/base/config.h>

#include <deal.II/base/types.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The local systems one assembly worker produces for a cell: the cell's
     * own and one per boundary face with terms (their shape functions
     * differ in a meshfree space, so a face cannot be folded into the
     * cell's matrix). Parts are reused from cell to cell; only the first
     * n_parts are valid.
     */
    struct LocalSystems
    {
      struct Part
      {
        dealii::FullMatrix<double>                   A;
        dealii::Vector<double>                       b;
        std::vector<dealii::types::global_dof_index> dofs;
      };
      std::vector<Part> parts;
      unsigned int      n_parts = 0;

      /// A zeroed part of size @p n, after the valid ones.
      Part &
      next(const unsigned int n)
      {
        if (n_parts == parts.size())
          parts.emplace_back();
        Part &p = parts[n_parts++];
        p.A.reinit(n, n);
        p.b.reinit(n);
        return p;
      }
    };
  } // namespace Physics
} // namespace meshblend

#endif
