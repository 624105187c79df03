#include <deal.II/distributed/tria_base.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/base/rank_range.h>
#include <meshblend/boundary/face_multipliers.h>

namespace meshblend
{
  namespace Boundary
  {
    template <int dim>
    void
    FaceMultipliers<dim>::reinit(
      const dealii::Triangulation<dim>           &triangulation,
      const std::set<dealii::types::boundary_id> &boundary_ids,
      const dealii::types::global_dof_index       first_index)
    {
      ids = boundary_ids;
      first.assign(triangulation.n_active_cells(), first_index);
      homes.clear();
      // On a distributed mesh a rank numbers the faces of its own cells,
      // after those of the ranks before it.
      const bool distributed = Base::is_distributed(triangulation);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (!distributed || cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (on_face(cell, f))
              homes.push_back(cell->active_cell_index());
      Base::RankRange range{
        0, static_cast<dealii::types::global_dof_index>(homes.size())};
      if (distributed)
        range = Base::rank_range(
          homes.size(),
          dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(
            triangulation)
            .get_communicator());
      n_global  = range.total;
      first_own = first_index + range.first;
      auto next = first_index + range.first;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (!distributed || cell->is_locally_owned())
          {
            first[cell->active_cell_index()] = next;
            for (const unsigned int f : cell->face_indices())
              if (on_face(cell, f))
                ++next;
          }
    }



    template <int dim>
    void
    FaceMultipliers<dim>::clear()
    {
      ids.clear();
      first.clear();
      homes.clear();
      n_global  = 0;
      first_own = 0;
    }



    template <int dim>
    bool
    FaceMultipliers<dim>::on_face(const cell_iterator &cell,
                                  const unsigned int   f) const
    {
      return cell->face(f)->at_boundary() &&
             ids.count(cell->face(f)->boundary_id()) > 0;
    }



    template class FaceMultipliers<1>;
    template class FaceMultipliers<2>;
    template class FaceMultipliers<3>;
  } // namespace Boundary
} // namespace meshblend
