#ifndef meshblend_postprocess_solution_output_h
#define meshblend_postprocess_solution_output_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace Postprocess
  {
    /**
     * The file a PVD record should name for the output written to
     * stem.vtu: stem.vtu itself, or on a parallel triangulation shared by
     * several ranks stem.pvtu, the record of the ranks' pieces
     * stem.RRRR.vtu.
     */
    template <int dim>
    std::string
    vtu_file_name(const dealii::Triangulation<dim> &triangulation,
                  const std::string                &stem);

    /**
     * Writes u_h of any space to a VTU file for ParaView: u_h is sampled at
     * the support points of FE_DGQ(max(1, degree)) on every background cell
     * (through the space's own shape data, so FE, EFG and the hybrid are
     * written alike), with the error u_h - u where @p exact is given and the
     * material id per cell, any further per-cell fields (e.g. the zone of
     * the hybrid), and patches subdivided @p subdivisions times along the
     * space's mapping. The file is written atomically. On a parallel
     * triangulation every rank writes its own cells into a piece and rank
     * 0 the PVTU record (see vtu_file_name()).
     */
    template <int dim, typename VectorType>
    void
    write_vtu(const dealii::Triangulation<dim>      &triangulation,
              const Spaces::ApproximationSpace<dim> &space,
              const VectorType                      &coefficients,
              const dealii::Function<dim>           *exact,
              const std::string                     &filename,
              unsigned int                           subdivisions = 2,
              const std::vector<std::pair<std::string, dealii::Vector<float>>>
                &cell_fields = {});

    /// The fields write_fields_vtu() writes at a point x of a cell, from
    /// the components of u_h and their gradients there (the cell, for
    /// fields that need more than the point: its material, a projection).
    template <int dim>
    using PointFields = std::function<
      void(const dealii::Point<dim> &,
           const typename dealii::Triangulation<dim>::active_cell_iterator &,
           const std::vector<double> &,
           const std::vector<dealii::Tensor<1, dim>> &,
           std::vector<double> &)>;

    /**
     * Writes fields computed from a vector solution of any space: the
     * coefficients are interleaved [n_components * i + c] over the space's
     * DoFs i. At the support points of FE_DGQ(max(1, degree)) on every cell,
     * @p evaluate gets the point, the cell's material id, the values and the
     * gradients of the n_components components and fills the fields named
     * by @p names (a name repeated dim times in a row is written as a
     * vector, e.g. the displacement for ParaView's Warp By Vector).
     */
    template <int dim, typename VectorType>
    void
    write_fields_vtu(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const VectorType                      &coefficients,
      unsigned int                           n_components,
      const std::vector<std::string>        &names,
      const PointFields<dim>                &evaluate,
      const std::string                     &filename,
      unsigned int                           subdivisions = 2,
      const std::vector<std::pair<std::string, dealii::Vector<float>>>
        &cell_fields = {});

    /// u_h and its gradient at one point.
    template <int dim>
    struct PointValue
    {
      dealii::Point<dim>     point;
      double                 value = 0;
      dealii::Tensor<1, dim> gradient;
    };

    /**
     * Component @p component of u_h and its gradient, of any space, at
     * @p points (probes), for coefficients interleaved over
     * @p n_components ([n_components * i + c]). A point outside the mesh
     * is an error that names it.
     */
    template <int dim, typename VectorType>
    std::vector<PointValue<dim>>
    evaluate_at_points(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const VectorType                      &coefficients,
                       const std::vector<dealii::Point<dim>> &points,
                       unsigned int                           n_components = 1,
                       unsigned int                           component    = 0);
  } // namespace Postprocess
} // namespace meshblend

#endif
