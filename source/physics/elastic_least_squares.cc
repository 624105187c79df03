#include <meshblend/physics/elastic_least_squares.h>

#include <cmath>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    void
    add_elastic_least_squares(const Spaces::CellShapeData<dim> &cd,
                              const double                      alpha,
                              const double                      lambda,
                              const double                      mu,
                              const dealii::Function<dim>      *body_force,
                              dealii::Vector<double>           &force,
                              LocalSystems::Part               &part)
    {
      const unsigned int n = cd.n_dofs();
      // (div sigma(phi_j e_d))_c, at [(dim * j + d) * dim + c].
      std::vector<double> residual(dim * n * dim);
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          const double V = cd.JxW[q];
          const double weight =
            alpha * std::pow(V, 2. / dim) / (lambda + 2 * mu) * V;
          for (unsigned int j = 0; j < n; ++j)
            {
              const auto  &H   = cd.hessians[q * n + j];
              const double lap = dealii::trace(H);
              for (unsigned int d = 0; d < dim; ++d)
                for (unsigned int c = 0; c < dim; ++c)
                  residual[(dim * j + d) * dim + c] =
                    (c == d ? mu * lap : 0.) + (lambda + mu) * H[c][d];
            }
          if (body_force)
            body_force->vector_value(cd.points[q], force);
          for (unsigned int a = 0; a < dim * n; ++a)
            {
              const double *r_a = &residual[a * dim];
              for (unsigned int b = 0; b < dim * n; ++b)
                {
                  const double *r_b = &residual[b * dim];
                  double        rr  = 0;
                  for (unsigned int c = 0; c < dim; ++c)
                    rr += r_a[c] * r_b[c];
                  part.A(a, b) += weight * rr;
                }
              if (body_force)
                for (unsigned int c = 0; c < dim; ++c)
                  part.b(a) -= weight * force[c] * r_a[c];
            }
        }
    }



#define MESHBLEND_INSTANTIATE(dim)              \
  template void add_elastic_least_squares<dim>( \
    const Spaces::CellShapeData<dim> &,         \
    double,                                     \
    double,                                     \
    double,                                     \
    const dealii::Function<dim> *,              \
    dealii::Vector<double> &,                   \
    LocalSystems::Part &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
