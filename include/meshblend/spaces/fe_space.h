#ifndef meshblend_spaces_fe_space_h
#define meshblend_spaces_fe_space_h

#include <deal.II/base/config.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <meshblend/base/per_thread.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cached_fe_values.h>

#include <memory>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * Pure FEM: deal.II FE_Q(p) on every cell, with a MappingQ(p) so that
     * curved boundaries are resolved at the element's order.
     */
    template <int dim>
    class FESpace : public ApproximationSpace<dim>
    {
    public:
      using typename ApproximationSpace<dim>::cell_iterator;

      FESpace(const dealii::Triangulation<dim> &triangulation,
              unsigned int                      degree);

      std::string
      name() const override;
      dealii::types::global_dof_index
      n_dofs() const override
      {
        return dof_handler.n_dofs();
      }
      unsigned int
      degree() const override
      {
        return fe.degree;
      }
      const dealii::Mapping<dim> &
      mapping() const override
      {
        return mapping_q;
      }
      /// degree + 1: exact for the stiffness on affine cells.
      unsigned int
      default_quadrature_points() const override
      {
        return fe.degree + 1;
      }
      void
      get_dof_indices(
        const cell_iterator                          &cell,
        std::vector<dealii::types::global_dof_index> &dofs) const override;
      void
      reinit(const cell_iterator           &cell,
             const dealii::Quadrature<dim> &quadrature,
             CellShapeData<dim>            &data) const override;
      void
      reinit_face(const cell_iterator               &cell,
                  unsigned int                       face,
                  const dealii::Quadrature<dim - 1> &quadrature,
                  CellShapeData<dim>                &data) const override;
      std::vector<dealii::Point<dim>>
      dof_positions() const override;
      std::vector<dealii::Point<dim>>
      positions_of(const dealii::IndexSet &dofs) const override;
      /// The DoFHandler's own DoFs on a distributed mesh, else empty.
      dealii::IndexSet
      locally_owned_dofs() const override;
      bool
      has_boundary_dofs() const override
      {
        return true;
      }
      Zone
      zone(const cell_iterator &) const override
      {
        return Zone::fe;
      }
      dealii::types::global_dof_index
      n_fe_dofs() const override
      {
        return this->n_dofs();
      }
      void
      make_dirichlet_constraints(
        const std::set<dealii::types::boundary_id> &ids,
        const dealii::Function<dim>                &g,
        dealii::AffineConstraints<double>          &constraints) const override;

      const dealii::DoFHandler<dim> &
      get_dof_handler() const
      {
        return dof_handler;
      }

    private:
      /// The DoFHandler's view of a triangulation cell.
      typename dealii::DoFHandler<dim>::active_cell_iterator
      to_dof_cell(const cell_iterator &cell) const;

      dealii::FE_Q<dim>       fe;
      dealii::MappingQ<dim>   mapping_q;
      dealii::DoFHandler<dim> dof_handler;
      /// One FEValues per thread: reinit() may run in WorkStream workers.
      Base::PerThread<CachedFEValues<dim>> fe_values;
      /// Copies the shape values and gradients from @p values into @p data.
      void
      copy_shape_functions(const dealii::FEValuesBase<dim> &values,
                           bool                             with_normals,
                           CellShapeData<dim>              &data) const;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
