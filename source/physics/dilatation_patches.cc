#include <meshblend/physics/dilatation_patches.h>

#include <unordered_map>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    bool
    DilatationPatches<dim>::patched(const cell_iterator &cell) const
    {
      if (space.degree() < 2 || cell->level() == 0)
        return false;
      const auto parent   = cell->parent();
      bool       meshfree = false;
      for (unsigned int c = 0; c < parent->n_children(); ++c)
        {
          const auto child = parent->child(c);
          if (!child->is_active())
            return false;
          const cell_iterator active(&child->get_triangulation(),
                                     child->level(),
                                     child->index());
          meshfree = meshfree || space.zone(active) != Spaces::Zone::fe;
        }
      return meshfree;
    }



    template <int dim>
    bool
    DilatationPatches<dim>::designated(const cell_iterator &cell) const
    {
      return !patched(cell) || cell->parent()->child(0) == cell;
    }



    template <int dim>
    void
    DilatationPatches<dim>::cells(const cell_iterator        &cell,
                                  std::vector<cell_iterator> &out) const
    {
      out.clear();
      if (!patched(cell))
        {
          out.push_back(cell);
          return;
        }
      const auto parent = cell->parent();
      for (unsigned int c = 0; c < parent->n_children(); ++c)
        {
          const auto child = parent->child(c);
          out.emplace_back(&child->get_triangulation(),
                           child->level(),
                           child->index());
        }
    }



    template <int dim>
    void
    project_over_patch(
      const DilatationPatches<dim>                         &patches,
      const typename DilatationPatches<dim>::cell_iterator &cell,
      const std::function<
        void(const typename DilatationPatches<dim>::cell_iterator &,
             Spaces::CellShapeData<dim> &,
             std::vector<dealii::Tensor<1, dim>> &)> &fill,
      PatchShapeData<dim>                            &patch,
      DilatationProjection<dim>                      &projection)
    {
      patches.cells(cell, patch.cells);
      const unsigned int n = patch.cells.size();
      patch.data.resize(n);
      patch.tests.resize(n);
      patch.to_patch.resize(n);
      patch.dofs.clear();
      std::unordered_map<dealii::types::global_dof_index, unsigned int> index;
      for (unsigned int c = 0; c < n; ++c)
        {
          fill(patch.cells[c], patch.data[c], patch.tests[c]);
          const auto &dofs = patch.data[c].dofs;
          patch.to_patch[c].resize(dofs.size());
          for (unsigned int j = 0; j < dofs.size(); ++j)
            {
              const auto [at, inserted] =
                index.emplace(dofs[j], patch.dofs.size());
              if (inserted)
                patch.dofs.push_back(dofs[j]);
              patch.to_patch[c][j] = at->second;
            }
        }
      using any_cell       = typename dealii::Triangulation<dim>::cell_iterator;
      const any_cell whole = n > 1 ? cell->parent() : any_cell(cell);
      projection.begin(patches.degree(),
                       whole->center(),
                       whole->diameter(),
                       patch.dofs.size());
      for (unsigned int c = 0; c < n; ++c)
        projection.add_cell(patch.data[c], patch.tests[c], &patch.to_patch[c]);
      projection.finish();
    }



#define MESHBLEND_INSTANTIATE(dim)                                 \
  template class DilatationPatches<dim>;                           \
  template void project_over_patch<dim>(                           \
    const DilatationPatches<dim> &,                                \
    const typename DilatationPatches<dim>::cell_iterator &,        \
    const std::function<                                           \
      void(const typename DilatationPatches<dim>::cell_iterator &, \
           Spaces::CellShapeData<dim> &,                           \
           std::vector<dealii::Tensor<1, dim>> &)> &,              \
    PatchShapeData<dim> &,                                         \
    DilatationProjection<dim> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
