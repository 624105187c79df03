#include <meshblend/physics/point_couplings.h>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    PointCouplings<dim>::PointCouplings(
      const Spaces::ApproximationSpace<dim> &space,
      const CellIntegration<dim>            &integration,
      const unsigned int                     n_components,
      const bool                             applies)
        : space(space)
        , integration(integration)
        , n_components(n_components)
        , rule(integration.coupling_points(groups))
        , applies(applies && space.particle_cloud() != nullptr)
        , fe(1)
    {
      if (this->applies && rule)
        points = std::make_unique<dealii::FEValues<dim>>(
          space.mapping(), fe, *rule, dealii::update_quadrature_points);
    }



    template <int dim>
    void
    PointCouplings<dim>::group_supports(const std::size_t n_functions,
                                        const std::size_t n_points)
    {
      // One word per function: at most 2^dim groups (SCNI's sub-cells).
      Assert(groups.size() <= 64, dealii::ExcInternalError());
      const std::size_t words = (n_points + 63) / 64;
      grouped.assign(n_functions, 0);
      for (std::size_t i = 0; i < n_functions; ++i)
        for (std::size_t g = 0; g < groups.size(); ++g)
          for (const unsigned int q : groups[g])
            if ((bits[i * words + q / 64] >> (q % 64)) & 1u)
              {
                grouped[i] |= std::uint64_t(1) << g;
                break;
              }
      bits.swap(grouped);
    }



    template <int dim>
    bool
    PointCouplings<dim>::operator()(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &dofs,
      dealii::Table<2, bool>                       &mask)
    {
      if (!applies || cell->at_boundary())
        {
          space.get_dof_indices(cell, dofs);
          mask.reinit(0, 0);
          return false;
        }
      if (rule)
        points->reinit(cell);
      else
        {
          // Nodal and stress points: this cell's own points.
          integration.cell_points(cell, unit_points);
          real_points.resize(unit_points.size());
          for (std::size_t q = 0; q < unit_points.size(); ++q)
            real_points[q] =
              space.mapping().transform_unit_to_real_cell(cell, unit_points[q]);
        }
      const auto &x = rule ? points->get_quadrature_points() : real_points;
      space.point_supports(cell, x, dofs, bits);
      const std::size_t n = dofs.size();
      if (!groups.empty())
        group_supports(n, x.size());
      const std::size_t words =
        groups.empty() ? (x.size() + 63) / 64 : std::size_t(1);
      const unsigned int c = n_components;
      Assert(bits.size() == n * words, dealii::ExcInternalError());
      mask.reinit(c * n, c * n);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i; j < n; ++j)
          {
            bool shared = false;
            for (std::size_t w = 0; w < words && !shared; ++w)
              shared = (bits[i * words + w] & bits[j * words + w]) != 0;
            if (shared)
              for (unsigned int a = 0; a < c; ++a)
                for (unsigned int b = 0; b < c; ++b)
                  {
                    mask(c * i + a, c * j + b) = true;
                    mask(c * j + b, c * i + a) = true;
                  }
          }
      return true;
    }



    template class PointCouplings<1>;
    template class PointCouplings<2>;
    template class PointCouplings<3>;
  } // namespace Physics
} // namespace meshblend
