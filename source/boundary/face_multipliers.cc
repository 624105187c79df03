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
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          first[cell->active_cell_index()] = first_index + homes.size();
          for (const unsigned int f : cell->face_indices())
            if (on_face(cell, f))
              homes.push_back(cell->active_cell_index());
        }
    }



    template <int dim>
    void
    FaceMultipliers<dim>::clear()
    {
      ids.clear();
      first.clear();
      homes.clear();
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
