#ifndef meshblend_boundary_face_multipliers_h
#define meshblend_boundary_face_multipliers_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/types.h>

#include <deal.II/grid/tria.h>

#include <set>
#include <vector>

namespace meshblend
{
  namespace Boundary
  {
    /**
     * The Lagrange multipliers of DirichletMethod::lagrange: one constant
     * per boundary face on the Dirichlet parts, numbered after the space's
     * DoFs in the order of the cell loop, so that setup (sparsity) and
     * assembly (add_multiplier) agree on every index. On a distributed mesh
     * each rank numbers the faces of its own cells, after those of the
     * ranks before it (as LinearAlgebra::DofDistribution expects).
     */
    template <int dim>
    class FaceMultipliers
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      /// Numbers the faces of @p triangulation on the parts @p ids from
      /// @p first on.
      void
      reinit(const dealii::Triangulation<dim>           &triangulation,
             const std::set<dealii::types::boundary_id> &ids,
             dealii::types::global_dof_index             first);

      /// Forgets every multiplier (for the other Dirichlet methods).
      void
      clear();

      /// How many multipliers there are (on all ranks).
      dealii::types::global_dof_index
      size() const
      {
        return n_global;
      }

      /// The multipliers of this rank's cells (all of them but on a
      /// distributed mesh), in an index set of @p n_rows, every row's count.
      dealii::IndexSet
      own(dealii::types::global_dof_index n_rows) const
      {
        dealii::IndexSet set(n_rows);
        set.add_range(first_own, first_own + homes.size());
        return set;
      }

      /// Whether face @p f of @p cell carries a multiplier.
      bool
      on_face(const cell_iterator &cell, unsigned int f) const;

      /// The index of the first multiplier of @p cell's faces; the next
      /// faces (in face order) follow.
      dealii::types::global_dof_index
      first_of(const cell_iterator &cell) const
      {
        return first[cell->active_cell_index()];
      }

      /// The active index of each multiplier's cell, in multiplier order:
      /// where its matrix row lives on several ranks (on a distributed
      /// mesh: this rank's multipliers only).
      const std::vector<unsigned int> &
      home_cells() const
      {
        return homes;
      }

    private:
      std::set<dealii::types::boundary_id>         ids;
      std::vector<dealii::types::global_dof_index> first;
      std::vector<unsigned int>                    homes;
      dealii::types::global_dof_index              n_global  = 0;
      dealii::types::global_dof_index              first_own = 0;
    };
  } // namespace Boundary
} // namespace meshblend

#endif
