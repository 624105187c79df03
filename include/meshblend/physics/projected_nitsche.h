#ifndef meshblend_physics_projected_nitsche_h
#define meshblend_physics_projected_nitsche_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/types.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/physics/dilatation_projection.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <functional>
#include <map>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The weak Dirichlet faces of a B-bar block (a cell, or a patch of
     * cells with one projection), one entry per moment r of each face:
     * w_r(u), the moment of the fixed normal flux u . n against an
     * L2(F)-orthonormal basis of P_k (k the projection's degree), over the
     * block's DoFs; w_r(g); under Nitsche T's column int_F q_k phi_r over
     * the projection's basis q_k, under the penalty the face's gamma / h.
     */
    struct DirichletFaceMoments
    {
      /// The block's scalar functions: the projection's, then any others
      /// that reach a face but none of the cells' points.
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<std::vector<double>>             w, T;
      std::vector<double>                          w_g, s;

      bool
      empty() const
      {
        return w.empty();
      }
    };

    /// Where and what a weak Dirichlet condition fixes, for
    /// dirichlet_face_moments().
    template <int dim>
    struct DirichletFaces
    {
      /// The fixed components of each Dirichlet boundary id.
      const std::map<dealii::types::boundary_id, std::vector<bool>> *parts =
        nullptr;
      /// g.
      const dealii::Function<dim> *values = nullptr;
      /// Nitsche (T's columns) or the penalty (gamma / h, from
      /// @p penalty).
      bool   nitsche = true;
      double penalty = 0;
      /// The face rule of a cell.
      std::function<const dealii::Quadrature<dim - 1> &(
        const typename dealii::Triangulation<dim>::active_cell_iterator &)>
        face_quadrature;
    };

    /// The moments of the weak Dirichlet faces @p faces of @p cells (one
    /// cell, or a B-bar patch) for the @p projection over
    /// @p projected_dofs; @p fd is scratch.
    template <int dim>
    DirichletFaceMoments
    dirichlet_face_moments(
      const Spaces::ApproximationSpace<dim> &space,
      const std::vector<
        typename dealii::Triangulation<dim>::active_cell_iterator> &cells,
      const std::vector<dealii::types::global_dof_index> &projected_dofs,
      const DilatationProjection<dim>                    &projection,
      const DirichletFaces<dim>                          &faces,
      Spaces::CellShapeData<dim>                         &fd);

    /// The pressure's correction at Nitsche faces for ProjectedDivergence
    /// (of @p solution, in @p space; both must outlive it): -M^{-1} T (w(u_h)
    /// - w(g)) per block, so that outputs and errors see lambda (X u_h -
    /// x_g), the pressure the completed square solves for.
    template <int dim>
    typename ProjectedDivergence<dim>::BlockCorrection
    nitsche_pressure_correction(
      const Spaces::ApproximationSpace<dim>       &space,
      const dealii::TrilinosWrappers::MPI::Vector &solution,
      const DirichletFaces<dim>                   &faces);

    /**
     * Pi div under Nitsche's B-bar terms, the completed square. Nitsche's
     * lambda terms on the block's faces, -lambda int (Pi div v) (u - g) . n
     * and its transpose, see the normal flux only through its moments E u
     * = T w(u) (Pi div is in P_k, so int_F q_k u . n = T w(u)). With the
     * bulk term they are lambda (X v)^T M (X u - x_g) - lambda (E v)^T M^{-1}
     * (E u - e_g), X = M^{-1} (G_u - E), x_g = -M^{-1} e_g. The second part
     * is what lambda's share of a penalty must cancel for coercivity;
     * cancelling it exactly leaves lambda (X v)^T M (X u - x_g): the weak
     * divergence int q div u - int_F q (u - g) . n of the mixed Nitsche
     * formulation of Stokes, positive semi-definite for any Nitsche
     * parameter, with no constraint on the boundary beyond the block's
     * dim(P_k). Why: a lambda / h penalty on the face moments (the previous
     * form) locks the meshfree spaces near the boundary as nu -> 1/2 (on
     * the Timoshenko beam EFG-Nitsche 2's L2 error grew 3.4x from nu = 0.3
     * to 0.4999 with parameter 100, 16.8x with 1000). The test side takes
     * Y = G_v - E (G_v: VCI's test moments where VCI is on).
     */
    struct CorrectedDivergence
    {
      /// n_basis x n: X = M^{-1} (G_u - E) and Y = G_v - E.
      dealii::FullMatrix<double> X, Y;
      /// x_g = -M^{-1} e_g.
      std::vector<double> x_g;
    };

    /// The CorrectedDivergence of the projection's @p D = M^{-1} G_u,
    /// @p G_v and @p M_inverse, with the Nitsche faces @p faces, over the
    /// vector DoFs of faces.dofs (D's and G_v's columns first).
    CorrectedDivergence
    corrected_divergence(const dealii::FullMatrix<double> &D,
                         const dealii::FullMatrix<double> &G_v,
                         const dealii::FullMatrix<double> &M_inverse,
                         const DirichletFaceMoments       &faces);

    /// A += lambda Y^T X, b += lambda Y^T x_g: the block's whole lambda
    /// part under Nitsche.
    void
    add_corrected_volumetric(double                      lambda,
                             const CorrectedDivergence  &divergence,
                             dealii::FullMatrix<double> &A,
                             dealii::Vector<double>     &b);
  } // namespace Physics
} // namespace meshblend

#endif
