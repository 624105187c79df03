#ifndef meshblend_physics_error_integrator_h
#define meshblend_physics_error_integrator_h

#include <deal.II/base/config.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/physics/solve_results.h>
#include <meshblend/spaces/approximation_space.h>

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// What one error evaluation measured (squares summed over the ranks,
    /// then rooted).
    struct ErrorNorms
    {
      double l2 = 0, h1 = 0, energy = 0, boundary_max = 0;
      /// The L2 norm and H1 seminorm of u_h itself, over the same points:
      /// the scale on which two runs' errors are compared.
      double                solution_l2 = 0, solution_h1 = 0;
      std::array<double, 3> l2_by_zone{{0, 0, 0}}, h1_by_zone{{0, 0, 0}};
      /// Of a scalar problem: the range of the exact solution at the cell
      /// points and of the Dirichlet data at the face points, and that of
      /// u_h at the cell points.
      double exact_min    = std::numeric_limits<double>::max();
      double exact_max    = -std::numeric_limits<double>::max();
      double solution_min = std::numeric_limits<double>::max();
      double solution_max = -std::numeric_limits<double>::max();

      /// How far u_h leaves the exact range (0 when it stays inside).
      double
      overshoot() const;

      /// Copies the norms (not the ranges) into @p results.
      void
      store_in(SolveResults &results) const;
    };

    /**
     * What the error of one problem is measured against. @p exact, when
     * given, provides values and gradients of every component; without it
     * only the boundary error is measured. @p energy_density gives the
     * integrand of the energy norm squared from the error e and its
     * gradient at a point (null: no energy norm). The boundary error is
     * max |u_c - g_c| on the faces of @p dirichlet_parts, for the
     * components each part's mask selects.
     */
    template <int dim>
    struct ErrorIntegrand
    {
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      const dealii::Function<dim> *exact = nullptr;
      /// Whether @p exact has gradients: without them only the L2 error
      /// is measured in the cells.
      bool with_gradients = true;
      std::function<double(const cell_iterator &,
                           const dealii::Point<dim> &,
                           dealii::ArrayView<const double>,
                           dealii::ArrayView<const dealii::Tensor<1, dim>>)>
                                   energy_density;
      const dealii::Function<dim> *dirichlet = nullptr;
      std::map<dealii::types::boundary_id, std::vector<bool>> dirichlet_parts;
    };

    /**
     * The one error integral of every problem: L2, H1 and energy norms of
     * u_h - u over this rank's cells at the points of @p quadrature (with
     * their split by zone), and the boundary error at the points of
     * @p face_quadrature, for a solution with @p n_components unknowns per
     * scalar DoF (interleaved, [n_components * i + c]). Each cell's share
     * is added in cell order, so the result does not depend on
     * @p threads; the ranks of @p partition are summed. @p VectorType is
     * dealii::Vector<double> (every entry) or a ghosted
     * dealii::TrilinosWrappers::MPI::Vector holding the DoFs of this
     * rank's cells.
     */
    template <int dim, typename VectorType>
    ErrorNorms
    integrate_errors(const dealii::Triangulation<dim>      &triangulation,
                     const Spaces::ApproximationSpace<dim> &space,
                     const LinearAlgebra::CellPartition    &partition,
                     unsigned int                           threads,
                     unsigned int                           n_components,
                     const VectorType                      &coefficients,
                     const dealii::Quadrature<dim>         &quadrature,
                     const dealii::Quadrature<dim - 1>     &face_quadrature,
                     const ErrorIntegrand<dim>             &integrand);
  } // namespace Physics
} // namespace meshblend

#endif
