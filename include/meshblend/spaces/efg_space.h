#ifndef meshblend_spaces_efg_space_h
#define meshblend_spaces_efg_space_h

#include <deal.II/base/config.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cached_fe_values.h>

#include <memory>

namespace meshblend
{
  namespace Spaces
  {
    /// How the EFG space is built.
    struct EFGSettings
    {
      Meshfree::Correction correction = Meshfree::Correction::mls;
      unsigned int         degree     = 1;
      /// Support radius = dilation * local nodal spacing h_j.
      double                 dilation = 0; // 0: 2.5 for degree 1, 3.5 for 2
      Meshfree::KernelType   kernel   = Meshfree::KernelType::cubic_spline;
      Meshfree::SupportShape shape    = Meshfree::SupportShape::ball;
      /// Degree of the background-cell mapping (curved boundaries).
      unsigned int mapping_degree = 1;
    };

    /**
     * Pure element-free Galerkin: one particle at every vertex of the
     * triangulation, with support radius dilation * h_j (h_j: the largest
     * edge-length scale of the cells around the vertex), MLS or RK shape
     * functions, integrated with Gauss rules on the triangulation's cells.
     * Dirichlet data need penalty or Nitsche terms (no boundary DoFs).
     */
    template <int dim>
    class EFGSpace : public ApproximationSpace<dim>
    {
    public:
      using typename ApproximationSpace<dim>::cell_iterator;

      EFGSpace(const dealii::Triangulation<dim> &triangulation,
               const EFGSettings                &settings);

      std::string
      name() const override;
      dealii::types::global_dof_index
      n_dofs() const override
      {
        return cloud.size();
      }
      unsigned int
      degree() const override
      {
        return settings.degree;
      }
      const dealii::Mapping<dim> &
      mapping() const override
      {
        return mapping_q;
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
      bool
      has_boundary_dofs() const override
      {
        return false;
      }
      double
      max_condition_number() const override
      {
        return evaluator->max_condition_number();
      }
      const Meshfree::ParticleCloud<dim> &
      particles() const
      {
        return cloud;
      }

      /// The dilation used when the settings leave it at 0.
      static double
      default_dilation(unsigned int degree);

    private:
      /// The box whose meeting supports live on @p cell: the vertices' box
      /// widened by a tenth of the diameter, which covers the mapped
      /// quadrature points of curved boundary cells too.
      dealii::BoundingBox<dim>
      cell_box(const cell_iterator &cell) const;

      /// Copies the evaluator's result for @p cell into @p data.
      void
      evaluate(const cell_iterator                   &cell,
               const std::vector<dealii::Point<dim>> &points,
               CellShapeData<dim>                    &data) const;

      EFGSettings                                     settings;
      dealii::MappingQ<dim>                           mapping_q;
      dealii::FE_Q<dim>                               geometry_fe;
      Meshfree::ParticleCloud<dim>                    cloud;
      Meshfree::Kernel<dim>                           kernel;
      std::unique_ptr<Meshfree::NeighbourSearch<dim>> search;
      mutable std::unique_ptr<Meshfree::ShapeFunctionEvaluator<dim>> evaluator;
      mutable CachedFEValues<dim>                                    geometry;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
