#ifndef meshblend_physics_variationally_consistent_integration_h
#define meshblend_physics_variationally_consistent_integration_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/physics/cell_integration.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <algorithm>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * Variationally consistent integration of order k (Chen, Hillman & Ruter
     * 2013) for any approximation space.
     *
     * Gauss quadrature of rational meshfree shape functions has an error
     * that does not shrink with h, so Galerkin exactness for polynomials,
     * and with it the optimal rate, is lost on fine levels. VCI restores it
     * by correcting the test gradients,
     *
     *   d~_i psi_I(x) = d_i psi_I(x) + sum_a xi_{I,i,a} q_a(x),
     *
     * on the cells where psi_I is present, with q_a the monomials of degree
     * below k centred and scaled at the first such cell. The xi are chosen so
     * that the discrete divergence identity
     *
     *   sum_q [d~_i psi_I q_a + psi_I d_i q_a] JxW
     *     = sum_{boundary q} psi_I q_a n_i JxW
     *
     * holds under the very rules the assembly uses, for every q_a. Then, for
     * every exact solution u of degree k with constant coefficients, the
     * discrete equations hold exactly (the patch test passes on any cells).
     *
     * The correction is constant per cell over the support for k = 1 and
     * linear for k = 2; it is not weighted by psi_I, because for quadratic
     * reproduction the psi_I-weighted second moments vanish on uniform
     * layouts and the correction would be singular.
     *
     * Only test gradients are corrected (Petrov-Galerkin), so the system is
     * not symmetric.
     */
    template <int dim>
    class VariationallyConsistentIntegration
    {
    public:
      VariationallyConsistentIntegration() = default;

      /**
       * Computes the corrections of every DoF of @p space for Gauss rules of
       * @p n_points per direction on cells and faces (the assembly's rules),
       * so that polynomials up to degree @p order (1 or 2) are integrated
       * consistently. With a @p partition, each rank integrates its own
       * cells and the sums are shared: on a distributed mesh a rank gets
       * the corrections of the DoFs of its own cells (the ranks that hold
       * a DoF exchange its sums, LinearAlgebra::sum_over_holders), on any
       * other mesh every rank gets all of them.
       *
       * The pass over the cells runs on @p threads as the assembly does
       * (Base::run_cell_loop: 1 serially); the sums are added in cell
       * order, so they do not depend on the number of threads.
       */
      void
      initialize(const dealii::Triangulation<dim>      &triangulation,
                 const Spaces::ApproximationSpace<dim> &space,
                 unsigned int                           n_points,
                 unsigned int                           order,
                 const LinearAlgebra::CellPartition    *partition   = nullptr,
                 const CellIntegration<dim>            *integration = nullptr,
                 unsigned int                           threads     = 0);

      /// Whether initialize() was called.
      bool
      active() const
      {
        return order > 0;
      }

      /// The exactness degree the corrections were built for.
      unsigned int
      exactness_degree() const
      {
        return order;
      }

      /**
       * The corrected gradients of the shape functions in @p data (filled by
       * the space with the rule of initialize()), indexed like
       * data.gradients.
       */
      void
      corrected_gradients(const Spaces::CellShapeData<dim>    &data,
                          std::vector<dealii::Tensor<1, dim>> &gradients) const;

      /// The largest |xi| over the DoFs this rank holds, scaled to gradient
      /// units.
      double
      max_correction() const;

      /// The number of monomials q_a (1 for k = 1, dim + 1 for k = 2).
      unsigned int
      n_monomials() const
      {
        return order <= 1 ? 1 : dim + 1;
      }

    private:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      /// Sets @p held: every DoF, or with @p owned (the space's own DoFs on
      /// a distributed mesh) those and the DoFs of this rank's own cells.
      void
      hold_dofs(const dealii::Triangulation<dim>      &triangulation,
                const Spaces::ApproximationSpace<dim> &space,
                const dealii::IndexSet                &owned);
      /// Where the DoF @p dof's values are kept (its index within @p held).
      unsigned int
      slot(const dealii::types::global_dof_index dof) const
      {
        return held.index_within_set(dof);
      }
      /// Centres and scales the monomials of the DoF in slot @p k at
      /// @p cell if it has none yet.
      void
      touch(unsigned int k, const cell_iterator &cell);
      /// What one cell adds: for each present DoF (its slot) its moment
      /// matrix and defect from the cell, and the defects of its boundary
      /// faces.
      struct CellSums
      {
        unsigned int                        cell_index = 0;
        std::vector<unsigned int>           cell_slots, face_slots;
        std::vector<double>                 moments;
        std::vector<dealii::Tensor<1, dim>> cell_defect, face_defect;

        void
        clear()
        {
          cell_slots.clear();
          face_slots.clear();
          moments.clear();
          cell_defect.clear();
          face_defect.clear();
        }
      };
      struct CellScratch
      {
        Spaces::CellShapeData<dim> cd;
      };
      /// The pass over the cells: every present DoF's moment matrix and
      /// defect, summed over this rank's cells into @p moments and
      /// @p defect (by slot).
      void
      integrate_cells(const dealii::Triangulation<dim>      &triangulation,
                      const Spaces::ApproximationSpace<dim> &space,
                      unsigned int                           n_points,
                      const LinearAlgebra::CellPartition    *partition,
                      const CellIntegration<dim>            *integration,
                      unsigned int                           threads,
                      std::vector<double>                   &moments,
                      std::vector<dealii::Tensor<1, dim>>   &defect) const;
      /// A cell's share of every present DoF's moment matrix and of the
      /// domain terms of its defect.
      void
      add_cell_integrals(const Spaces::CellShapeData<dim> &cd,
                         CellSums                         &sums) const;
      /// A boundary face's share of the defects (the boundary term).
      void
      add_face_integrals(const Spaces::CellShapeData<dim> &cd,
                         CellSums                         &sums) const;
      /// On a distributed mesh (@p owned: the space's own DoFs), where a
      /// rank knows only the cells near its own: every DoF takes the mean
      /// of the centres and scales the ranks touching it gave it, so that
      /// all ranks' integrals of it use the same monomials.
      void
      agree_on_centres(const dealii::IndexSet &owned, MPI_Comm comm);
      /// The integrals of all ranks, summed: between the ranks holding
      /// each DoF on a distributed mesh (@p owned not empty), else by an
      /// all-reduce.
      void
      sum_over_ranks(const dealii::IndexSet              &owned,
                     MPI_Comm                             comm,
                     std::vector<double>                 &moments,
                     std::vector<dealii::Tensor<1, dim>> &defect) const;
      /// Values of the monomials q_a of the DoF in slot @p k at @p x.
      void
      monomials(unsigned int k, const dealii::Point<dim> &x, double *q) const;

      unsigned int order = 0;
      /// The DoFs whose corrections this rank keeps, in slots 0, 1, ...:
      /// every DoF, or on a distributed mesh those of its own cells and
      /// its owned ones.
      dealii::IndexSet                held;
      std::vector<dealii::Point<dim>> centre;
      std::vector<double>             scale;
      /// [slot * n_monomials() + a]: the correction of every direction.
      std::vector<dealii::Tensor<1, dim>> xi;
    };

    /**
     * The Gauss points per direction to use with VCI when the scene leaves
     * the choice to the space: half of the space's default for degree 2
     * and above (12 -> 6 for degree-2 particles), never fewer than
     * degree + 1. Without VCI the meshfree defaults must be high because the
     * quadrature error does not shrink with h; with it, consistency no
     * longer depends on the rule (the quadratic patch test holds with 2
     * points), and on the gmsh square the hybrid Q2 + 2's L2 error with 6
     * points is that with 12 to within 3 % on 1024 to 16384 cells.
     */
    inline unsigned int
    quadrature_points_with_vci(const unsigned int default_points,
                               const unsigned int degree)
    {
      return degree >= 2 ? std::max(degree + 1, default_points / 2)
                         : default_points;
    }

    /// Whether shape function @p i lives at any point of @p data (the
    /// criterion for "present in this cell").
    template <int dim>
    bool
    is_present(const Spaces::CellShapeData<dim> &data, unsigned int i);
  } // namespace Physics
} // namespace meshblend

#endif
