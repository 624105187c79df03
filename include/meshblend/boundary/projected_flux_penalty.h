#ifndef meshblend_boundary_projected_flux_penalty_h
#define meshblend_boundary_projected_flux_penalty_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <meshblend/spaces/cell_shape_data.h>

#include <vector>

namespace meshblend
{
  namespace Boundary
  {
    /**
     * The lambda part of the weak Dirichlet penalty under B-bar: beta /
     * |F| w(u) w(v) with w(u) = int_F sum_{c fixed} u_c n_c. Why the mean:
     * with a cell-constant Pi div the lambda part of Nitsche's term,
     * int lambda (Pi div v) (u - g) . n, sees only w(u - g), so it is all
     * that coercivity needs; a lambda / h penalty at every face point
     * would add one incompressibility-strength constraint per point and
     * lock the boundary cells again.
     */
    template <int dim>
    void
    add_projected_flux_penalty(const Spaces::CellShapeData<dim> &face,
                               double                            beta,
                               const std::vector<bool>          &mask,
                               const dealii::Function<dim>      &g_function,
                               dealii::FullMatrix<double>       &A,
                               dealii::Vector<double>           &b);

    /// An L2(F)-orthonormal basis of the polynomials of degree
    /// @p degree restricted to the face: Gram-Schmidt over the face's
    /// points and weights of the monomials around its centre (those the
    /// points do not separate drop out); [r][q], the r-th function at
    /// point q. Empty for a face without area.
    template <int dim>
    std::vector<std::vector<double>>
    orthonormal_face_basis(const Spaces::CellShapeData<dim> &face,
                           unsigned int                      degree);

    /**
     * The same for a projection of degree k >= 1 (B-bar over a patch of
     * cells, physics/dilatation_patches.h): Nitsche's lambda term then
     * sees the moments of (u - g) . n against P_k(F), so the penalty is
     * beta sum_r w_r(u) w_r(v) with w_r(u) = int_F sum_{c fixed} u_c n_c
     * phi_r over an L2-orthonormal basis phi_r of P_k restricted to the
     * face (Gram-Schmidt of the monomials on the face points; those that
     * the face's points do not separate drop out).
     */
    template <int dim>
    void
    add_projected_moment_penalty(const Spaces::CellShapeData<dim> &face,
                                 unsigned int                      degree,
                                 double                            beta,
                                 const std::vector<bool>          &mask,
                                 const dealii::Function<dim>      &g_function,
                                 dealii::FullMatrix<double>       &A,
                                 dealii::Vector<double>           &b);
  } // namespace Boundary
} // namespace meshblend

#endif
