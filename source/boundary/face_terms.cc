#include <meshblend/boundary/face_terms.h>
#include <meshblend/boundary/projected_flux_penalty.h>

#include <array>
#include <cmath>

namespace meshblend
{
  namespace Boundary
  {
    template <int dim>
    double
    penalty_length(
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
    {
      return cell->diameter() / std::sqrt(double(dim));
    }



    template <int dim>
    void
    add_weak_dirichlet(
      const Spaces::CellShapeData<dim>                        &face,
      const DirichletMethod                                    method,
      const WeakDirichletSettings                             &weak,
      const double                                             h,
      const std::function<double(const dealii::Point<dim> &)> &k_at,
      const dealii::Function<dim>                             &g_function,
      dealii::FullMatrix<double>                              &A,
      dealii::Vector<double>                                  &b)
    {
      const bool         nitsche = method == DirichletMethod::nitsche;
      const double       gamma   = nitsche ? weak.nitsche : weak.penalty;
      const unsigned int m       = face.n_dofs();
      for (unsigned int q = 0; q < face.n_points(); ++q)
        {
          const auto  &x    = face.points[q];
          const auto  &n    = face.normals[q];
          const double JxW  = face.JxW[q];
          const double g    = g_function.value(x);
          const double k    = k_at(x);
          const double beta = gamma * k / h;
          for (unsigned int i = 0; i < m; ++i)
            {
              const double phi_i = face.value(i, q);
              const double dn_i  = k * (face.gradient(i, q) * n);
              for (unsigned int j = 0; j < m; ++j)
                {
                  const double phi_j = face.value(j, q);
                  double       a     = beta * phi_i * phi_j;
                  if (nitsche)
                    a -= dn_i * phi_j + k * (face.gradient(j, q) * n) * phi_i;
                  A(i, j) += a * JxW;
                }
              double r = beta * g * phi_i;
              if (nitsche)
                r -= dn_i * g;
              b(i) += r * JxW;
            }
        }
    }



    template <int dim>
    void
    add_multiplier(const Spaces::CellShapeData<dim> &face,
                   const dealii::Function<dim>      &g,
                   dealii::FullMatrix<double>       &A,
                   dealii::Vector<double>           &b)
    {
      const unsigned int n_shape    = face.n_dofs();
      const unsigned int multiplier = n_shape;
      for (unsigned int q = 0; q < face.n_points(); ++q)
        {
          const double JxW = face.JxW[q];
          for (unsigned int i = 0; i < n_shape; ++i)
            {
              const double phi_i = face.value(i, q);
              A(i, multiplier) += phi_i * JxW;
              A(multiplier, i) += phi_i * JxW;
            }
          b(multiplier) += g.value(face.points[q]) * JxW;
        }
    }



    template <int dim>
    void
    add_natural(const Spaces::CellShapeData<dim> &face,
                const dealii::Function<dim>      &flux,
                dealii::Vector<double>           &b)
    {
      for (unsigned int q = 0; q < face.n_points(); ++q)
        {
          const double hx = flux.value(face.points[q]) * face.JxW[q];
          for (unsigned int i = 0; i < face.n_dofs(); ++i)
            b(i) += hx * face.value(i, q);
        }
    }



    template <int dim>
    void
    add_weak_dirichlet(const Spaces::CellShapeData<dim> &face,
                       const DirichletMethod             method,
                       const WeakDirichletSettings      &weak,
                       const double                      h,
                       const IsotropicTraction          &traction,
                       const std::vector<bool>          &mask,
                       const dealii::Function<dim>      &g_function,
                       dealii::FullMatrix<double>       &A,
                       dealii::Vector<double>           &b)
    {
      const bool   nitsche   = method == DirichletMethod::nitsche;
      const double gamma     = nitsche ? weak.nitsche : weak.penalty;
      const bool   projected = traction.projected_divergence != nullptr;
      // With B-bar lambda's share of the penalty acts on the face mean of
      // the fixed normal flux only (add_projected_flux_penalty).
      const double beta =
        gamma * ((projected ? 0. : traction.lambda) + 2 * traction.mu) / h;
      const unsigned int     m = face.n_dofs();
      dealii::Vector<double> g(dim);
      if (projected && traction.projection_degree == 0)
        add_projected_flux_penalty(
          face, gamma * traction.lambda / h, mask, g_function, A, b);
      else if (projected)
        add_projected_moment_penalty(face,
                                     traction.projection_degree,
                                     gamma * traction.lambda / h,
                                     mask,
                                     g_function,
                                     A,
                                     b);
      for (unsigned int q = 0; q < face.n_points(); ++q)
        {
          const auto  &nq  = face.normals[q];
          const double JxW = face.JxW[q];
          g_function.vector_value(face.points[q], g);
          for (unsigned int i = 0; i < m; ++i)
            {
              const double phi_i = face.value(i, q);
              const auto  &gi    = face.gradient(i, q);
              for (unsigned int a = 0; a < dim; ++a)
                {
                  double r = mask[a] ? beta * g[a] * phi_i : 0.;
                  if (nitsche)
                    for (unsigned int c = 0; c < dim; ++c)
                      if (mask[c])
                        r -= g[c] * traction(gi, nq, a, c, q, i, m);
                  b(dim * i + a) += r * JxW;
                  for (unsigned int j = 0; j < m; ++j)
                    {
                      const double phi_j = face.value(j, q);
                      const auto  &gj    = face.gradient(j, q);
                      for (unsigned int bb = 0; bb < dim; ++bb)
                        {
                          double v =
                            (a == bb && mask[a]) ? beta * phi_i * phi_j : 0.;
                          if (nitsche)
                            {
                              if (mask[a])
                                v -= phi_i * traction(gj, nq, bb, a, q, j, m);
                              if (mask[bb])
                                v -= phi_j * traction(gi, nq, a, bb, q, i, m);
                            }
                          A(dim * i + a, dim * j + bb) += v * JxW;
                        }
                    }
                }
            }
        }
    }



    template <int dim>
    void
    add_natural(const Spaces::CellShapeData<dim>                    &face,
                const std::function<void(const dealii::Point<dim> &,
                                         const dealii::Tensor<1, dim> &,
                                         dealii::Vector<double> &)> &load_at,
                dealii::Vector<double>                              &b)
    {
      dealii::Vector<double> load(dim);
      for (unsigned int q = 0; q < face.n_points(); ++q)
        {
          const double JxW = face.JxW[q];
          load_at(face.points[q], face.normals[q], load);
          for (unsigned int i = 0; i < face.n_dofs(); ++i)
            for (unsigned int c = 0; c < dim; ++c)
              b(dim * i + c) += load[c] * face.value(i, q) * JxW;
        }
    }



#define MESHBLEND_INSTANTIATE(dim)                                          \
  template double penalty_length<dim>(                                      \
    const dealii::Triangulation<dim>::active_cell_iterator &);              \
  template void add_weak_dirichlet<dim>(                                    \
    const Spaces::CellShapeData<dim> &,                                     \
    DirichletMethod,                                                        \
    const WeakDirichletSettings &,                                          \
    double,                                                                 \
    const std::function<double(const dealii::Point<dim> &)> &,              \
    const dealii::Function<dim> &,                                          \
    dealii::FullMatrix<double> &,                                           \
    dealii::Vector<double> &);                                              \
  template void add_multiplier<dim>(const Spaces::CellShapeData<dim> &,     \
                                    const dealii::Function<dim> &,          \
                                    dealii::FullMatrix<double> &,           \
                                    dealii::Vector<double> &);              \
  template void add_natural<dim>(const Spaces::CellShapeData<dim> &,        \
                                 const dealii::Function<dim> &,             \
                                 dealii::Vector<double> &);                 \
  template void add_weak_dirichlet<dim>(const Spaces::CellShapeData<dim> &, \
                                        DirichletMethod,                    \
                                        const WeakDirichletSettings &,      \
                                        double,                             \
                                        const IsotropicTraction &,          \
                                        const std::vector<bool> &,          \
                                        const dealii::Function<dim> &,      \
                                        dealii::FullMatrix<double> &,       \
                                        dealii::Vector<double> &);          \
  template void add_natural<dim>(                                           \
    const Spaces::CellShapeData<dim> &,                                     \
    const std::function<void(const dealii::Point<dim> &,                    \
                             const dealii::Tensor<1, dim> &,                \
                             dealii::Vector<double> &)> &,                  \
    dealii::Vector<double> &);

    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Boundary
} // namespace meshblend
