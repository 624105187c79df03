#include <deal.II/base/exceptions.h>

#include <meshblend/meshfree/exceptions.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

#include <cmath>
#include <sstream>

#include "point_system.h"

namespace meshblend
{
  namespace Meshfree
  {
    using internal::Matrix;
    using internal::max_terms;
    using internal::solve_coefficients;
    using internal::vanishing_tolerance;
    using internal::Vector;

    namespace
    {
      template <int dim>
      std::string
      point_to_string(const dealii::Point<dim> &x)
      {
        std::ostringstream s;
        s.precision(6);
        for (unsigned int k = 0; k < dim; ++k)
          s << (k ? ", " : "") << x[k];
        return s.str();
      }
    } // namespace



    Correction
    correction_from_string(const std::string &name)
    {
      if (name == "mls" || name == "efg")
        return Correction::mls;
      if (name == "rkpm")
        return Correction::rkpm;
      AssertThrow(false,
                  dealii::ExcMessage("Unknown meshfree correction '" + name +
                                     "'; use mls (efg) or rkpm"));
      return Correction::mls;
    }



    std::string
    to_string(const Correction c)
    {
      return c == Correction::mls ? "mls" : "rkpm";
    }



    template <int dim>
    ShapeFunctionEvaluator<dim>::ShapeFunctionEvaluator(
      const ParticleCloud<dim> &cloud,
      const Kernel<dim>        &kernel,
      const AdditionalData     &data)
        : cloud(cloud)
        , kernel(kernel)
        , data(data)
        , poly(data.degree)
    {}



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::reinit(
      const std::vector<dealii::Point<dim>> &points,
      const std::vector<unsigned int>       &particles,
      const dealii::Point<dim>              &centre,
      double                                 scale,
      const unsigned int                     flags,
      const ReproducedPart<dim>             *reproduced)
    {
      const bool want_hessians  = flags & hessians;
      const bool want_gradients = (flags & gradients) || want_hessians;

      n_q                  = points.size();
      particle_ids         = particles;
      const unsigned int n = particles.size();
      const unsigned int m = poly.size();

      psi.assign(n_q * n, 0.);
      grad_psi.assign(want_gradients ? n_q * n : 0, dealii::Tensor<1, dim>());
      hess_psi.assign(want_hessians ? n_q * n : 0, dealii::Tensor<2, dim>());
      point_vanishes.assign(n_q, false);
      covering.assign(n_q, 0);
      w.resize(n);
      dw.resize(n);
      d2w.resize(n);
      p_particles.resize(n * m);

      if (scale <= 0)
        {
          scale = 0;
          for (const unsigned int j : particles)
            for (unsigned int k = 0; k < dim; ++k)
              scale = std::max(scale, cloud.radii(j)[k]);
          if (scale == 0)
            scale = 1;
        }
      const double inv_scale = 1. / scale;

      if (reproduced)
        {
          const unsigned int n_nodes = reproduced->node_positions.size();
          Assert(reproduced->values.size() == n_q * n_nodes,
                 dealii::ExcDimensionMismatch(reproduced->values.size(),
                                              n_q * n_nodes));
          Assert(!want_gradients ||
                   reproduced->gradients.size() == n_q * n_nodes,
                 dealii::ExcInternalError());
          Assert(!want_hessians || reproduced->hessians.size() == n_q * n_nodes,
                 dealii::ExcInternalError());
          (void)n_nodes;
        }

      // Basis at the particles (fixed centre: once per batch).
      if (data.correction == Correction::mls)
        fill_particle_basis(centre, inv_scale);
      const bool batched = data.correction == Correction::mls &&
                           !want_hessians &&
                           kernel.shape() == SupportShape::ball &&
                           kernel.type() != KernelType::gaussian;
      if (batched)
        {
          prepare_batch();
          batched_reinit(points, centre, scale, want_gradients, reproduced);
          return;
        }

      PointSystem s;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const dealii::Point<dim> &x = points[q];
          // RKPM: the basis is centred at the evaluation point itself; the
          // centre is frozen while differentiating, which gives the exact
          // derivatives because the shape functions do not depend on it.
          const dealii::Point<dim> c =
            data.correction == Correction::rkpm ? x : centre;
          if (data.correction == Correction::rkpm)
            fill_particle_basis(c, inv_scale);
          if (!target_basis(
                q, x, c, scale, want_gradients, want_hessians, reproduced, s))
            {
              point_vanishes[q] = true;
              continue;
            }
          covering[q] = moment_matrices(x, want_gradients, want_hessians, s);
          factor_moment_matrix(x, covering[q], s);
          combine(q, want_gradients, want_hessians, s);
        }
    }



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::fill_particle_basis(
      const dealii::Point<dim> &c, const double inv_scale)
    {
      const unsigned int m = poly.size();
      for (unsigned int k = 0; k < particle_ids.size(); ++k)
        {
          const dealii::Point<dim> y((cloud.position(particle_ids[k]) - c) *
                                     inv_scale);
          poly.values(y, &p_particles[k * m]);
        }
    }



    template <int dim>
    bool
    ShapeFunctionEvaluator<dim>::target_basis(
      const unsigned int         q,
      const dealii::Point<dim>  &x,
      const dealii::Point<dim>  &c,
      const double               scale,
      const bool                 want_gradients,
      const bool                 want_hessians,
      const ReproducedPart<dim> *reproduced,
      PointSystem               &s) const
    {
      const unsigned int     m         = poly.size();
      const double           inv_scale = 1. / scale;
      double                 p[max_terms], p_node[max_terms];
      dealii::Tensor<1, dim> dp[max_terms];
      dealii::Tensor<2, dim> d2p[max_terms];
      // b(x) and its derivatives in physical coordinates.
      const dealii::Point<dim> y((x - c) * inv_scale);
      poly.values(y, p);
      s.b.resize(m);
      for (unsigned int i = 0; i < m; ++i)
        s.b[i] = p[i];
      if (want_gradients)
        {
          poly.gradients(y, dp);
          for (unsigned int d = 0; d < dim; ++d)
            {
              s.db[d].resize(m);
              for (unsigned int i = 0; i < m; ++i)
                s.db[d][i] = dp[i][d] * inv_scale;
            }
        }
      if (want_hessians)
        {
          poly.hessians(y, d2p);
          for (unsigned int d = 0; d < dim; ++d)
            for (unsigned int e = 0; e < dim; ++e)
              {
                s.d2b[d][e].resize(m);
                for (unsigned int i = 0; i < m; ++i)
                  s.d2b[d][e][i] = d2p[i][d][e] * inv_scale * inv_scale;
              }
        }
      const unsigned int n_nodes =
        reproduced ? reproduced->node_positions.size() : 0;
      if (n_nodes == 0)
        return true;
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          const unsigned int qi = q * n_nodes + i;
          poly.values(dealii::Point<dim>((reproduced->node_positions[i] - c) *
                                         inv_scale),
                      p_node);
          for (unsigned int t = 0; t < m; ++t)
            {
              s.b[t] -= reproduced->values[qi] * p_node[t];
              if (want_gradients)
                for (unsigned int d = 0; d < dim; ++d)
                  s.db[d][t] -= reproduced->gradients[qi][d] * p_node[t];
              if (want_hessians)
                for (unsigned int d = 0; d < dim; ++d)
                  for (unsigned int e = 0; e < dim; ++e)
                    s.d2b[d][e][t] -=
                      reproduced->hessians[qi][d][e] * p_node[t];
            }
        }
      // Where the FE part reproduces the whole basis, nothing is left for
      // the particles: every psi vanishes at this point.
      double size = s.b.cwiseAbs().maxCoeff();
      if (want_gradients)
        for (unsigned int d = 0; d < dim; ++d)
          size = std::max(size, scale * s.db[d].cwiseAbs().maxCoeff());
      if (want_hessians)
        for (unsigned int d = 0; d < dim; ++d)
          for (unsigned int e = 0; e < dim; ++e)
            size =
              std::max(size, scale * scale * s.d2b[d][e].cwiseAbs().maxCoeff());
      return size >= vanishing_tolerance;
    }



    template <int dim>
    unsigned int
    ShapeFunctionEvaluator<dim>::moment_matrices(const dealii::Point<dim> &x,
                                                 const bool   want_gradients,
                                                 const bool   want_hessians,
                                                 PointSystem &s)
    {
      const unsigned int m = poly.size();
      s.M                  = Matrix::Zero(m, m);
      if (want_gradients)
        for (unsigned int d = 0; d < dim; ++d)
          s.dM[d] = Matrix::Zero(m, m);
      if (want_hessians)
        for (unsigned int d = 0; d < dim; ++d)
          for (unsigned int e = d; e < dim; ++e)
            s.d2M[d][e] = Matrix::Zero(m, m);

      unsigned int n_cover = 0;
      for (unsigned int k = 0; k < particle_ids.size(); ++k)
        {
          const unsigned int     j  = particle_ids[k];
          const KernelValue<dim> kv = kernel.evaluate(x - cloud.position(j),
                                                      cloud.radii(j),
                                                      want_gradients,
                                                      want_hessians);
          const double           factor =
            data.correction == Correction::rkpm ? cloud.volume(j) : 1.;
          w[k] = kv.value * factor;
          if (w[k] == 0)
            continue;
          ++n_cover;
          // The moment matrices are symmetric: accumulate the lower
          // triangle only (LDLT reads no more) and mirror it below.
          const double *pk = &p_particles[k * m];
          if (want_gradients)
            dw[k] = kv.gradient * factor;
          if (want_hessians)
            d2w[k] = kv.hessian * factor;
          for (unsigned int a = 0; a < m; ++a)
            for (unsigned int c = 0; c <= a; ++c)
              {
                const double pp = pk[a] * pk[c];
                s.M(a, c) += w[k] * pp;
                if (want_gradients)
                  for (unsigned int d = 0; d < dim; ++d)
                    s.dM[d](a, c) += dw[k][d] * pp;
                if (want_hessians)
                  for (unsigned int d = 0; d < dim; ++d)
                    for (unsigned int e = d; e < dim; ++e)
                      s.d2M[d][e](a, c) += d2w[k][d][e] * pp;
              }
        }
      const auto mirror = [m](Matrix &A) {
        for (unsigned int a = 0; a < m; ++a)
          for (unsigned int c = 0; c < a; ++c)
            A(c, a) = A(a, c);
      };
      mirror(s.M);
      if (want_gradients)
        for (unsigned int d = 0; d < dim; ++d)
          mirror(s.dM[d]);
      if (want_hessians)
        for (unsigned int d = 0; d < dim; ++d)
          for (unsigned int e = d; e < dim; ++e)
            mirror(s.d2M[d][e]);
      return n_cover;
    }



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::factor_moment_matrix(
      const dealii::Point<dim> &x, const unsigned int n_cover, PointSystem &s)
    {
      // Never invert M with fewer particles than basis terms; Eigen's
      // LDLT passes over zero pivots (its solve then acts as a
      // pseudo-inverse), so the pivots are checked as well as rcond.
      const unsigned int m     = poly.size();
      double             rcond = 0;
      if (n_cover >= m)
        {
          s.ldlt.compute(s.M);
          const auto pivots = s.ldlt.vectorD().cwiseAbs();
          rcond =
            std::min(s.ldlt.rcond(), pivots.minCoeff() / pivots.maxCoeff());
        }
      const bool moment_matrix_is_regular =
        n_cover >= m && s.ldlt.info() == Eigen::Success &&
        s.ldlt.isPositive() && rcond >= data.min_reciprocal_condition;
      if (!moment_matrix_is_regular)
        {
          double ratio = 0;
          if (n_cover > 0)
            {
              const Eigen::SelfAdjointEigenSolver<Matrix> eig(s.M);
              const double lmax = eig.eigenvalues().cwiseAbs().maxCoeff();
              ratio = lmax > 0 ? eig.eigenvalues().minCoeff() / lmax : 0;
            }
          AssertThrow(moment_matrix_is_regular,
                      ExcSingularMomentMatrix(point_to_string(x),
                                              context,
                                              n_cover,
                                              m,
                                              poly.degree(),
                                              ratio,
                                              rcond));
        }
      worst_condition = std::max(worst_condition, 1. / rcond);
      fewest_covering = std::min(fewest_covering, n_cover);
    }



    template <int dim>
    void
    ShapeFunctionEvaluator<dim>::combine(const unsigned int q,
                                         const bool         want_gradients,
                                         const bool         want_hessians,
                                         PointSystem       &s)
    {
      const unsigned int m = poly.size();
      const unsigned int n = particle_ids.size();
      solve_coefficients<dim>(want_gradients, want_hessians, s);

      for (unsigned int k = 0; k < n; ++k)
        {
          if (w[k] == 0)
            continue;
          const double                  *pk_raw = &p_particles[k * m];
          const Eigen::Map<const Vector> pk(pk_raw, m);
          double                         pa = 0;
          for (unsigned int a = 0; a < m; ++a)
            pa += pk_raw[a] * s.alpha[a];
          const unsigned int qk = q * n + k;
          psi[qk]               = w[k] * pa;
          if (!want_gradients)
            continue;
          double pda[dim];
          for (unsigned int d = 0; d < dim; ++d)
            {
              pda[d] = 0;
              for (unsigned int a = 0; a < m; ++a)
                pda[d] += pk_raw[a] * s.dalpha[d][a];
              grad_psi[qk][d] = dw[k][d] * pa + w[k] * pda[d];
            }
          if (!want_hessians)
            continue;
          for (unsigned int d = 0; d < dim; ++d)
            for (unsigned int e = d; e < dim; ++e)
              {
                const double h = d2w[k][d][e] * pa + dw[k][d] * pda[e] +
                                 dw[k][e] * pda[d] +
                                 w[k] * pk.dot(s.d2alpha[d][e]);
                hess_psi[qk][d][e] = h;
                hess_psi[qk][e][d] = h;
              }
        }
    }



    template class ShapeFunctionEvaluator<1>;
    template class ShapeFunctionEvaluator<2>;
    template class ShapeFunctionEvaluator<3>;
  } // namespace Meshfree
} // namespace meshblend
