#ifndef meshblend_boundary_face_terms_h
#define meshblend_boundary_face_terms_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/boundary/dirichlet_method.h>
#include <meshblend/boundary/weak_dirichlet_settings.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <functional>
#include <vector>

namespace meshblend
{
  namespace Boundary
  {
    /**
     * The boundary terms of every equation, written once. Each function adds
     * one face's integrals (over the points of @p face, as the space's
     * reinit_face() filled it) to a local matrix and vector already sized
     * for the face's shape functions; the caller owns the local system and
     * its DoF indices. Scalar problems use the operator -div(k grad u),
     * vector problems isotropic elasticity; a vector local system
     * interleaves the components, row dim * i + c.
     */

    /// The length h of the weak terms' beta s / h: the cell diameter over
    /// sqrt(dim), the edge of a square cell.
    template <int dim>
    double
    penalty_length(
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell);

    /**
     * u = g weakly for -div(k grad u): the penalty term
     * int beta (u - g) v with beta = gamma k / h (gamma the penalty of
     * @p weak), or symmetric Nitsche, which adds
     * -int (k dn u v + k dn v (u - g)) and uses gamma = weak.nitsche.
     * @p method is penalty or nitsche; @p k is evaluated at the face points.
     */
    template <int dim>
    void
    add_weak_dirichlet(
      const Spaces::CellShapeData<dim>                        &face,
      DirichletMethod                                          method,
      const WeakDirichletSettings                             &weak,
      double                                                   h,
      const std::function<double(const dealii::Point<dim> &)> &k,
      const dealii::Function<dim>                             &g,
      dealii::FullMatrix<double>                              &A,
      dealii::Vector<double>                                  &b);

    /**
     * The multiplier of one face (one constant lambda per Dirichlet face,
     * the last row and column of the face's local system, of size
     * face.n_dofs() + 1): int lambda v and int mu u, right side int mu g.
     */
    template <int dim>
    void
    add_multiplier(const Spaces::CellShapeData<dim> &face,
                   const dealii::Function<dim>      &g,
                   dealii::FullMatrix<double>       &A,
                   dealii::Vector<double>           &b);

    /// The natural condition k du/dn = @p flux: int flux v.
    template <int dim>
    void
    add_natural(const Spaces::CellShapeData<dim> &face,
                const dealii::Function<dim>      &flux,
                dealii::Vector<double>           &b);

    /// The traction of isotropic elasticity, sigma(phi e_d) n, component
    /// c, of a scalar shape function phi with gradient @p grad: what the
    /// vector Nitsche terms need of the operator.
    struct IsotropicTraction
    {
      double lambda, mu;
      /// With the B-bar remedy (physics/dilatation_projection.h): Pi div of
      /// (phi_i e_d) at the face points, [(q m + i) dim + d] for m face
      /// functions, in place of d_d phi_i in the lambda term, so that the
      /// Nitsche terms are those of the projected operator. Null: plain.
      const std::vector<double> *projected_divergence = nullptr;
      /// The degree k of that projection: lambda's share of the penalty
      /// acts on the moments of the fixed normal flux against P_k(F).
      unsigned int projection_degree = 0;

      /// Component c of sigma(phi_i e_d) n at face point q.
      template <int dim>
      double
      operator()(const dealii::Tensor<1, dim> &grad,
                 const dealii::Tensor<1, dim> &n,
                 const unsigned int            d,
                 const unsigned int            c,
                 const unsigned int            q,
                 const unsigned int            i,
                 const unsigned int            m) const
      {
        const double divergence =
          projected_divergence ? (*projected_divergence)[(q * m + i) * dim + d]
                               : grad[d];
        return lambda * divergence * n[c] +
               mu * ((c == d ? grad * n : 0.) + grad[c] * n[d]);
      }
    };

    /**
     * u_c = g_c weakly on the components @p mask of a vector problem:
     * penalty with beta = gamma (lambda + 2 mu) / h, or symmetric Nitsche,
     * which adds -int (sigma(u) n . v + sigma(v) n . (u - g)) restricted to
     * the masked components. With B-bar (@p traction has a projected
     * divergence) the penalty is gamma 2 mu / h at the points plus
     * gamma lambda / h on the face mean of the fixed normal flux (its
     * P_k moments), without one incompressibility-strength constraint per
     * face point. The elasticity problem uses that for the penalty only:
     * under Nitsche it passes lambda = 0 here and assembles lambda's part
     * per B-bar block as the completed square (physics/projected_nitsche.h),
     * since even the moment penalty locks the meshfree spaces near the
     * boundary as nu -> 1/2.
     */
    template <int dim>
    void
    add_weak_dirichlet(const Spaces::CellShapeData<dim> &face,
                       DirichletMethod                   method,
                       const WeakDirichletSettings      &weak,
                       double                            h,
                       const IsotropicTraction          &traction,
                       const std::vector<bool>          &mask,
                       const dealii::Function<dim>      &g,
                       dealii::FullMatrix<double>       &A,
                       dealii::Vector<double>           &b);

    /// The natural condition sigma(u) n = t of a vector problem:
    /// int t . v, with @p load(x, n, t) giving t at a face point.
    template <int dim>
    void
    add_natural(const Spaces::CellShapeData<dim>                    &face,
                const std::function<void(const dealii::Point<dim> &,
                                         const dealii::Tensor<1, dim> &,
                                         dealii::Vector<double> &)> &load,
                dealii::Vector<double>                              &b);
  } // namespace Boundary
} // namespace meshblend

#endif
