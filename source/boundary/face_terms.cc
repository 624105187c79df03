#include <meshblend/boundary/face_terms.h>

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



    namespace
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
                                 const double                      beta,
                                 const std::vector<bool>          &mask,
                                 const dealii::Function<dim>      &g_function,
                                 dealii::FullMatrix<double>       &A,
                                 dealii::Vector<double>           &b)
      {
        const unsigned int     m = face.n_dofs();
        dealii::Vector<double> w(dim * m), g(dim);
        double                 area = 0, w_g = 0;
        for (unsigned int q = 0; q < face.n_points(); ++q)
          {
            const auto  &nq  = face.normals[q];
            const double JxW = face.JxW[q];
            area += JxW;
            g_function.vector_value(face.points[q], g);
            for (unsigned int c = 0; c < dim; ++c)
              if (mask[c])
                {
                  w_g += g[c] * nq[c] * JxW;
                  for (unsigned int i = 0; i < m; ++i)
                    w(dim * i + c) += face.value(i, q) * nq[c] * JxW;
                }
          }
        if (area <= 0)
          return;
        const double s = beta / area;
        for (unsigned int a = 0; a < dim * m; ++a)
          {
            if (w(a) == 0)
              continue;
            b(a) += s * w_g * w(a);
            for (unsigned int c = 0; c < dim * m; ++c)
              A(a, c) += s * w(a) * w(c);
          }
      }

      /**
       * The same for a projection of degree k >= 1 (B-bar over a patch):
       * Nitsche's lambda term then sees the moments of (u - g) . n against
       * P_k(F), so the penalty is beta sum_r w_r(u) w_r(v) with w_r(u) =
       * int_F sum_{c fixed} u_c n_c phi_r over an L2-orthonormal basis
       * phi_r of P_k restricted to the face (Gram-Schmidt on the face
       * points; monomials that the face's points do not separate drop out).
       */
      template <int dim>
      void
      add_projected_moment_penalty(const Spaces::CellShapeData<dim> &face,
                                   const unsigned int                degree,
                                   const double                      beta,
                                   const std::vector<bool>          &mask,
                                   const dealii::Function<dim>      &g_function,
                                   dealii::FullMatrix<double>       &A,
                                   dealii::Vector<double>           &b)
      {
        const unsigned int n_q = face.n_points(), m = face.n_dofs();
        double             area = 0;
        dealii::Point<dim> centre;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            area += face.JxW[q];
            centre += face.JxW[q] * face.points[q];
          }
        if (area <= 0)
          return;
        centre /= area;
        double size = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          size = std::max(size, face.points[q].distance(centre));
        size = std::max(size, 1e-300);
        // The monomials of total degree <= k, then Gram-Schmidt.
        std::vector<std::vector<double>> basis;
        const unsigned int               n_tuples = std::pow(degree + 1, dim);
        for (unsigned int t = 0; t < n_tuples; ++t)
          {
            unsigned int                  rest = t, total = 0;
            std::array<unsigned int, dim> e;
            for (unsigned int d = 0; d < dim; ++d)
              {
                e[d] = rest % (degree + 1);
                rest /= degree + 1;
                total += e[d];
              }
            if (total > degree)
              continue;
            std::vector<double> phi(n_q, 1.);
            for (unsigned int q = 0; q < n_q; ++q)
              for (unsigned int d = 0; d < dim; ++d)
                phi[q] *=
                  std::pow((face.points[q][d] - centre[d]) / size, e[d]);
            const auto dot = [&](const std::vector<double> &f,
                                 const std::vector<double> &g) {
              double v = 0;
              for (unsigned int q = 0; q < n_q; ++q)
                v += f[q] * g[q] * face.JxW[q];
              return v;
            };
            const double before = std::sqrt(dot(phi, phi));
            for (const auto &psi : basis)
              {
                const double c = dot(phi, psi);
                for (unsigned int q = 0; q < n_q; ++q)
                  phi[q] -= c * psi[q];
              }
            const double after = std::sqrt(dot(phi, phi));
            if (!(after > 1e-8 * before))
              continue;
            for (auto &v : phi)
              v /= after;
            basis.push_back(std::move(phi));
          }
        dealii::Vector<double> w(dim * m), g(dim);
        for (const auto &phi : basis)
          {
            w          = 0;
            double w_g = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const auto  &nq = face.normals[q];
                const double s  = phi[q] * face.JxW[q];
                g_function.vector_value(face.points[q], g);
                for (unsigned int c = 0; c < dim; ++c)
                  if (mask[c])
                    {
                      w_g += g[c] * nq[c] * s;
                      for (unsigned int i = 0; i < m; ++i)
                        w(dim * i + c) += face.value(i, q) * nq[c] * s;
                    }
              }
            for (unsigned int a = 0; a < dim * m; ++a)
              {
                if (w(a) == 0)
                  continue;
                b(a) += beta * w_g * w(a);
                for (unsigned int c = 0; c < dim * m; ++c)
                  A(a, c) += beta * w(a) * w(c);
              }
          }
      }
    } // namespace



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
