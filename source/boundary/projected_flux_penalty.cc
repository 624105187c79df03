#include <meshblend/boundary/projected_flux_penalty.h>
#include <meshblend/meshfree/polynomial_basis.h>

#include <array>
#include <cmath>

namespace meshblend
{
  namespace Boundary
  {
    namespace
    {
      /// w(dim i + c) = sum_q weight_q phi_i(x_q) n_c(x_q) over the fixed
      /// components c, and the same of g (returned): the moments of the
      /// fixed normal flux against the point weights @p weight.
      template <int dim>
      double
      fixed_flux_moments(const Spaces::CellShapeData<dim> &face,
                         const std::vector<bool>          &mask,
                         const dealii::Function<dim>      &g_function,
                         const std::vector<double>        &weight,
                         dealii::Vector<double>           &w)
      {
        const unsigned int     m = face.n_dofs();
        dealii::Vector<double> g(dim);
        double                 w_g = 0;
        w.reinit(dim * m);
        for (unsigned int q = 0; q < face.n_points(); ++q)
          {
            const auto &nq = face.normals[q];
            g_function.vector_value(face.points[q], g);
            for (unsigned int c = 0; c < dim; ++c)
              if (mask[c])
                {
                  w_g += g[c] * nq[c] * weight[q];
                  for (unsigned int i = 0; i < m; ++i)
                    w(dim * i + c) += face.value(i, q) * nq[c] * weight[q];
                }
          }
        return w_g;
      }

      /// A += s w w^T and b += s w_g w.
      void
      add_rank_one(const double                  s,
                   const dealii::Vector<double> &w,
                   const double                  w_g,
                   dealii::FullMatrix<double>   &A,
                   dealii::Vector<double>       &b)
      {
        for (unsigned int a = 0; a < w.size(); ++a)
          {
            if (w(a) == 0)
              continue;
            b(a) += s * w_g * w(a);
            for (unsigned int c = 0; c < w.size(); ++c)
              A(a, c) += s * w(a) * w(c);
          }
      }
    } // namespace



    template <int dim>
    void
    add_projected_flux_penalty(const Spaces::CellShapeData<dim> &face,
                               const double                      beta,
                               const std::vector<bool>          &mask,
                               const dealii::Function<dim>      &g_function,
                               dealii::FullMatrix<double>       &A,
                               dealii::Vector<double>           &b)
    {
      double area = 0;
      for (unsigned int q = 0; q < face.n_points(); ++q)
        area += face.JxW[q];
      if (area <= 0)
        return;
      dealii::Vector<double> w;
      const double           w_g =
        fixed_flux_moments(face, mask, g_function, face.JxW, w);
      add_rank_one(beta / area, w, w_g, A, b);
    }



    template <int dim>
    std::vector<std::vector<double>>
    orthonormal_face_basis(const Spaces::CellShapeData<dim> &face,
                           const unsigned int                degree)
    {
      const unsigned int n_q  = face.n_points();
      double             area = 0;
      dealii::Point<dim> centre;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          area += face.JxW[q];
          centre += face.JxW[q] * face.points[q];
        }
      std::vector<std::vector<double>> basis;
      if (area <= 0)
        return basis;
      centre /= area;
      double size = 1e-300;
      for (unsigned int q = 0; q < n_q; ++q)
        size = std::max(size, face.points[q].distance(centre));
      const Meshfree::PolynomialBasis<dim> monomials(degree);
      std::vector<std::vector<double>>     phi(monomials.size(),
                                           std::vector<double>(n_q));
      std::array<double, Meshfree::PolynomialBasis<dim>::max_size> p;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          monomials.values(dealii::Point<dim>((face.points[q] - centre) / size),
                           p.data());
          for (unsigned int r = 0; r < monomials.size(); ++r)
            phi[r][q] = p[r];
        }
      const auto dot = [&](const std::vector<double> &f,
                           const std::vector<double> &g) {
        double v = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          v += f[q] * g[q] * face.JxW[q];
        return v;
      };
      for (auto &f : phi)
        {
          const double before = std::sqrt(dot(f, f));
          for (const auto &psi : basis)
            {
              const double c = dot(f, psi);
              for (unsigned int q = 0; q < n_q; ++q)
                f[q] -= c * psi[q];
            }
          const double after = std::sqrt(dot(f, f));
          if (!(after > 1e-8 * before))
            continue;
          for (unsigned int q = 0; q < n_q; ++q)
            f[q] /= after;
          basis.push_back(f);
        }
      return basis;
    }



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
      dealii::Vector<double> w;
      std::vector<double>    weight(face.n_points());
      for (const auto &f : orthonormal_face_basis(face, degree))
        {
          for (unsigned int q = 0; q < face.n_points(); ++q)
            weight[q] = f[q] * face.JxW[q];
          const double w_g =
            fixed_flux_moments(face, mask, g_function, weight, w);
          add_rank_one(beta, w, w_g, A, b);
        }
    }



#define MESHBLEND_INSTANTIATE(dim)                                       \
  template void add_projected_flux_penalty<dim>(                         \
    const Spaces::CellShapeData<dim> &,                                  \
    double,                                                              \
    const std::vector<bool> &,                                           \
    const dealii::Function<dim> &,                                       \
    dealii::FullMatrix<double> &,                                        \
    dealii::Vector<double> &);                                           \
  template std::vector<std::vector<double>> orthonormal_face_basis<dim>( \
    const Spaces::CellShapeData<dim> &, unsigned int);                   \
  template void add_projected_moment_penalty<dim>(                       \
    const Spaces::CellShapeData<dim> &,                                  \
    unsigned int,                                                        \
    double,                                                              \
    const std::vector<bool> &,                                           \
    const dealii::Function<dim> &,                                       \
    dealii::FullMatrix<double> &,                                        \
    dealii::Vector<double> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Boundary
} // namespace meshblend
