#ifndef meshblend_physics_point_couplings_h
#define meshblend_physics_point_couplings_h

#include <deal.II/base/config.h>

#include <deal.II/base/table.h>

#include <deal.II/grid/tria.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <meshblend/physics/cell_integration.h>
#include <meshblend/spaces/approximation_space.h>

#include <memory>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The sparsity of a cell's local system from the points of its
     * assembly rule: two of the cell's functions are coupled only where
     * they share a point (Spaces::ApproximationSpace::point_supports).
     * The supports of two particles can both meet a cell and share none
     * of its quadrature points; with the cell clique those entries were
     * stored zeros, 36 % of all entries of the 2D degree-1 hybrid on the
     * unit square (64 instead of 100 a row), and every matrix-vector
     * product, the
     * AMG set-up and the memory paid for them.
     *
     * It applies to Gauss, nodal and stress points (each point alone; the
     * nodal and stress points of each cell as CellIntegration::cell_points
     * gives them), and to SCNI, whose entries sum over the
     * face midpoints of a sub-cell (CellIntegration::coupling_points: two
     * functions couple where both reach a midpoint of a common sub-cell;
     * with the whole-cell pattern 29 % of the entries of SCNI's EFG matrix
     * were stored zeros), to spaces with particles (FE functions are
     * nonzero at every point of their cells), and not on cells at the
     * boundary (their face terms integrate elsewhere); a caller whose
     * terms couple a whole cell (VCI's gradient corrections, a B-bar
     * projection) asks for the clique with @p applies false.
     */
    template <int dim>
    class PointCouplings
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      /// @p n_components unknowns per scalar DoF of @p space, interleaved.
      PointCouplings(const Spaces::ApproximationSpace<dim> &space,
                     const CellIntegration<dim>            &integration,
                     unsigned int                           n_components,
                     bool                                   applies);

      /**
       * The space's DoFs on @p cell (as get_dof_indices() gives them) in
       * @p dofs, and in @p mask which pairs of the cell's local system
       * share a point. Returns false, with @p mask empty (couple every
       * pair), where the rule does not apply.
       */
      bool
      operator()(const cell_iterator                          &cell,
                 std::vector<dealii::types::global_dof_index> &dofs,
                 dealii::Table<2, bool>                       &mask);

    private:
      /// Replaces the point bits of each function by one word of group
      /// bits: bit g where the function reaches a point of group g.
      void
      group_supports(std::size_t n_functions, std::size_t n_points);

      const Spaces::ApproximationSpace<dim> &space;
      const CellIntegration<dim>            &integration;
      const unsigned int                     n_components;
      /// The points that decide the couplings (null: the whole cell) and
      /// the groups an entry sums over (empty: each point alone).
      std::vector<std::vector<unsigned int>> groups;
      const dealii::Quadrature<dim>         *rule;
      const bool                             applies;
      dealii::FE_Q<dim>                      fe;
      /// The assembly rule's points on a cell (null where it does not
      /// apply).
      std::unique_ptr<dealii::FEValues<dim>> points;
      std::vector<std::uint64_t>             bits, grouped;
      /// A cell's own points (nodal and stress points).
      std::vector<dealii::Point<dim>> unit_points, real_points;
    };
  } // namespace Physics
} // namespace meshblend

#endif
