#ifndef meshblend_physics_dilatation_projection_h
#define meshblend_physics_dilatation_projection_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <array>
#include <functional>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The B-bar remedy for volumetric locking: the volumetric strain div u
     * is L2-projected, on each background cell, onto the polynomials of
     * total degree k (P_k) before it meets lambda,
     *
     *   a_vol(u, v) = int lambda (Pi div u) (Pi div v)
     *               = lambda G_v^T M^{-1} G_u,
     *
     * with M_kl = int q_k q_l and G_k(j, d) = int q_k d_d N_j over the cell's
     * quadrature points. k = p - 1 (p the method's degree) on every cell:
     * Hughes' mean dilatation for Q1 (Q1-P0), the stable Q2-P1disc pair
     * for Q2, and for the meshfree and hybrid spaces the same pressure
     * projection on the background cells (Chen, Yoon, Wang & Liu 2000
     * project the pressure of RKPM the same way), over a family of sibling
     * cells where particles live and p >= 2 (DilatationPatches, begin() /
     * add_cell() / finish()). Why it is consistent across zones: the
     * operator is the same on every cell whatever the space, and Pi
     * reproduces div u exactly whenever div u is in P_k, so a displacement
     * of degree k + 1 (the patch tests) is integrated exactly as without
     * the projection.
     *
     * Why the incompressible limit is reached: lambda multiplies only the
     * dim(P_k) projected constraints per cell or patch, not one per
     * quadrature point, so a discrete divergence-free field need not
     * vanish; the constraint count (1 per cell for k = 0, dim + 1 per cell
     * of Q2 or per patch of 2^dim particle cells for k = 1) stays below
     * the DoFs it constrains.
     */
    template <int dim>
    class DilatationProjection
    {
    public:
      /// The projection onto P_@p degree around @p center, with
      /// coordinates scaled by @p size (the cell diameter) so that the
      /// small moment matrix stays well conditioned.
      void
      reinit(unsigned int                               degree,
             const dealii::Point<dim>                  &center,
             double                                     size,
             const Spaces::CellShapeData<dim>          &cd,
             const std::vector<dealii::Tensor<1, dim>> &test_gradients);

      /**
       * The projection over a patch of cells (DilatationPatches): begin()
       * with the patch's @p n_functions scalar functions, add_cell() for
       * each of its cells, with @p to_patch mapping the cell's functions to
       * the patch's (null: the same list), then finish(). reinit() is these
       * three on one cell.
       */
      void
      begin(unsigned int              degree,
            const dealii::Point<dim> &center,
            double                    size,
            unsigned int              n_functions);
      void
      add_cell(const Spaces::CellShapeData<dim>          &cd,
               const std::vector<dealii::Tensor<1, dim>> &test_gradients,
               const std::vector<unsigned int>           *to_patch);
      void
      finish();

      /// A(dim i + c, dim j + d) += lambda (Pi div v_ic, Pi div u_jd) for
      /// the cell of the last reinit().
      void
      add_volumetric_matrix(double lambda, dealii::FullMatrix<double> &A) const;

      /// Pi div of the trial function (j, d) of the cell's DoF list, at
      /// @p x (a point of the cell or of its faces); 0 for j beyond it.
      double
      projected_divergence(const dealii::Point<dim> &x,
                           unsigned int              j,
                           unsigned int              d) const;

      /// D = M^{-1} G_u, the coefficients of Pi div of each trial function
      /// (dim i + c) in the projection's basis, and the test moments G_v;
      /// each n_basis x (dim n_dofs()).
      const dealii::FullMatrix<double> &
      projected_trial_coefficients() const
      {
        return projected_trial;
      }
      const dealii::FullMatrix<double> &
      test_moment_matrix() const
      {
        return test_moments;
      }

      /// M^{-1}, the inverse of the basis' moment matrix (n_basis x
      /// n_basis).
      const dealii::FullMatrix<double> &
      moment_matrix_inverse() const
      {
        return moment_inverse;
      }

      /// The projection's basis q_k at @p x (a point of the cell or of its
      /// faces), k < the number of rows of D.
      void
      basis_values(const dealii::Point<dim> &x, std::vector<double> &q) const
      {
        basis(x, q);
      }

      /// The degree k of the last reinit().
      unsigned int
      projection_degree() const
      {
        return degree;
      }

      /// The cell's number of trial functions (scalar DoFs).
      unsigned int
      n_dofs() const
      {
        return n_scalar;
      }

    private:
      /// q_k(x), k < n_basis().
      void
      basis(const dealii::Point<dim> &x, std::vector<double> &q) const;

      unsigned int                               degree = 0, n_scalar = 0;
      dealii::Point<dim>                         center;
      double                                     size = 1;
      std::vector<std::array<unsigned int, dim>> exponents;
      /// M^{-1} G_u and G_v, each n_basis x (dim n_dofs).
      dealii::FullMatrix<double> projected_trial, test_moments;
      /// M^{-1}.
      dealii::FullMatrix<double> moment_inverse;
      /// M and G_u while cells are added; the number of points added.
      dealii::FullMatrix<double>  M, trial_moments;
      unsigned int                n_points_added = 0;
      mutable std::vector<double> q_scratch;
    };

    /// The degree k of the projection on @p cell: p - 1 (Q1-P0, Q2-P1disc
    /// on FE cells); where particles live and p >= 2 it runs over the
    /// family of sibling cells (DilatationPatches), since a cell-wise P1
    /// would lock again.
    template <int dim>
    unsigned int
    dilatation_projection_degree(
      const Spaces::ApproximationSpace<dim>                           &space,
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell);

    /// The shape data of a patch's cells, their functions merged.
    template <int dim>
    struct PatchShapeData
    {
      std::vector<typename dealii::Triangulation<dim>::active_cell_iterator>
                                                       cells;
      std::vector<Spaces::CellShapeData<dim>>          data;
      std::vector<std::vector<dealii::Tensor<1, dim>>> tests;
      /// The patch's functions, each once, in order of first appearance.
      std::vector<dealii::types::global_dof_index> dofs;
      /// Per cell, the patch index of each of its functions.
      std::vector<std::vector<unsigned int>> to_patch;
    };

    /**
     * Pi div u_h of the interleaved vector @p solution (dim entries per
     * scalar DoF; ghosted, with the DoFs of the cells asked), projected over
     * each cell's Gauss points as the assembly does: the pressure -lambda Pi
     * div u_h that B-bar solutions carry, where lambda div u_h itself is
     * meaningless. The projection of the last cell asked is kept, so that many
     * points of one cell (VTU output) cost one projection.
     */
    template <int dim>
    class ProjectedDivergence
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      ProjectedDivergence(
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution);

      /// A block's correction of the pressure's coefficients (in the
      /// projection's basis) from its @p cells, its functions @p dofs and
      /// its @p projection; empty for none. Nitsche's faces need one
      /// (physics/projected_nitsche.h).
      using BlockCorrection = std::function<std::vector<double>(
        const std::vector<cell_iterator> &,
        const std::vector<dealii::types::global_dof_index> &,
        const DilatationProjection<dim> &)>;

      /// Adds @p correction to every block's Pi div u_h.
      void
      set_correction(BlockCorrection correction)
      {
        block_correction = std::move(correction);
        has_current      = false;
      }

      /// Pi div u_h at @p x, a point of @p cell.
      double
      value(const cell_iterator &cell, const dealii::Point<dim> &x);

    private:
      const Spaces::ApproximationSpace<dim>       &space;
      const dealii::TrilinosWrappers::MPI::Vector &solution;
      /// The coefficients of the current cell's DoFs.
      std::vector<double> coefficients;
      /// The first cell of the current projection's patch (the cell where
      /// not patched), and the cell of the last call.
      cell_iterator              current, last_cell;
      bool                       has_current = false;
      Spaces::CellShapeData<dim> cd;
      DilatationProjection<dim>  projection;
      BlockCorrection            block_correction;
      /// The current block's correction (empty: none), and the basis.
      std::vector<double> correction, q_correction;
      /// The functions of the current projection, and a patch's data.
      std::vector<dealii::types::global_dof_index> dofs;
      PatchShapeData<dim>                          patch;
    };

  } // namespace Physics
} // namespace meshblend

#endif
