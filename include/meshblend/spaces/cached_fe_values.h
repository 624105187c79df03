#ifndef meshblend_spaces_cached_fe_values_h
#define meshblend_spaces_cached_fe_values_h

#include <deal.II/base/config.h>

#include <deal.II/base/quadrature.h>

#include <deal.II/fe/fe_values.h>

#include <meshblend/spaces/cell_shape_data.h>

#include <memory>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * FEValues and FEFaceValues for one mapping and element, rebuilt only
     * when the requested quadrature differs from the last one. The rule is
     * compared by value, not by address: assembly and error evaluation use
     * different rules that may live at the same stack address in turn.
     */
    template <int dim>
    class CachedFEValues
    {
    public:
      CachedFEValues(const dealii::Mapping<dim>       &mapping,
                     const dealii::FiniteElement<dim> &fe,
                     dealii::UpdateFlags               flags)
          : mapping(mapping)
          , fe(fe)
          , flags(flags)
      {}

      /// FEValues on @p cell (a triangulation or DoFHandler iterator).
      template <typename CellIterator>
      const dealii::FEValues<dim> &
      reinit(const CellIterator &cell, const dealii::Quadrature<dim> &rule)
      {
        if (!cell_values || !(cell_rule == rule))
          {
            cell_values =
              std::make_unique<dealii::FEValues<dim>>(mapping, fe, rule, flags);
            cell_rule = rule;
          }
        cell_values->reinit(cell);
        return *cell_values;
      }

      /// FEFaceValues on face @p face of @p cell, with normal vectors.
      template <typename CellIterator>
      const dealii::FEFaceValues<dim> &
      reinit(const CellIterator                &cell,
             const unsigned int                 face,
             const dealii::Quadrature<dim - 1> &rule)
      {
        if (!face_values || !(face_rule == rule))
          {
            face_values = std::make_unique<dealii::FEFaceValues<dim>>(
              mapping, fe, rule, flags | dealii::update_normal_vectors);
            face_rule = rule;
          }
        face_values->reinit(cell, face);
        return *face_values;
      }

    private:
      const dealii::Mapping<dim>                &mapping;
      const dealii::FiniteElement<dim>          &fe;
      const dealii::UpdateFlags                  flags;
      std::unique_ptr<dealii::FEValues<dim>>     cell_values;
      dealii::Quadrature<dim>                    cell_rule;
      std::unique_ptr<dealii::FEFaceValues<dim>> face_values;
      dealii::Quadrature<dim - 1>                face_rule;
    };

    /**
     * Copies the quadrature points, JxW and (for faces) the normals of
     * @p fe_values into @p data; the shape functions are left to the caller
     * (second derivatives are cleared: only a caller that asks fills them).
     */
    template <int dim>
    void
    copy_geometry(const dealii::FEValuesBase<dim> &fe_values,
                  bool                             with_normals,
                  CellShapeData<dim>              &data)
    {
      data.points = fe_values.get_quadrature_points();
      data.JxW    = fe_values.get_JxW_values();
      data.hessians.clear();
      if (with_normals)
        data.normals = fe_values.get_normal_vectors();
      else
        data.normals.clear();
    }
  } // namespace Spaces
} // namespace meshblend

#endif
