#include <deal.II/base/exceptions.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <meshblend/physics/collocation_wave_1d.h>

#include <algorithm>
#include <cmath>

namespace meshblend
{
  namespace Physics
  {
    CollocationWave1D::CollocationWave1D(
      const Meshfree::ParticleCloud<1> &cloud,
      const Meshfree::Kernel<1>        &kernel,
      const unsigned int                degree,
      const double                      speed,
      const bool                        left_fixed,
      const bool                        right_fixed)
        : cloud(cloud)
        , n(cloud.size())
        , degree(degree)
        , speed(speed)
        , search(cloud, kernel.shape())
        , evaluator(cloud,
                    kernel,
                    Meshfree::ShapeFunctionEvaluator<1>::AdditionalData(
                      Meshfree::Correction::mls, degree))
    {
      AssertThrow(n >= 3,
                  dealii::ExcMessage(
                    "Collocation of the string needs at least three "
                    "particles."));
      AssertThrow(degree >= 2,
                  dealii::ExcMessage(
                    "Collocation of u_xx needs MLS of degree 2 (a degree-1 "
                    "basis has no second derivative to reproduce); set "
                    "the method as collocation:2."));
      AssertThrow(speed > 0 && std::isfinite(speed),
                  dealii::ExcMessage("The wave speed must be positive."));
      for (unsigned int j = 1; j < n; ++j)
        AssertThrow(cloud.position(j)[0] > cloud.position(j - 1)[0],
                    dealii::ExcMessage("Collocation particles must be sorted "
                                       "by position without duplicates."));

      end_rows.assign(n, false);
      end_rows.front() = end_rows.back() = true;
      dealii::DynamicSparsityPattern         dsp(n, n);
      std::vector<std::vector<unsigned int>> rows(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          rows[i] = search.particles_covering(cloud.position(i));
          for (const auto j : rows[i])
            dsp.add(i, j);
        }
      for (auto *m : {&collocated, &values, &slopes, &curvatures})
        m->reinit(dsp);

      graph.indices.resize(n);
      graph.weights.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const dealii::Point<1> x = cloud.position(i);
          evaluator.reinit({x},
                           rows[i],
                           x,
                           -1,
                           Meshfree::values | Meshfree::gradients |
                             Meshfree::hessians);
          const bool fixed_end =
            (i == 0 && left_fixed) || (i + 1 == n && right_fixed);
          for (unsigned int m = 0; m < rows[i].size(); ++m)
            {
              const unsigned int j   = rows[i][m];
              const double       psi = evaluator.value(0, m);
              const double       d1  = evaluator.gradient(0, m)[0];
              const double       d2  = evaluator.hessian(0, m)[0][0];
              values.set(i, j, psi);
              slopes.set(i, j, d1);
              collocated.set(i, j, end_rows[i] && !fixed_end ? d1 : psi);
              curvatures.set(i, j, end_rows[i] ? 0. : speed * speed * d2);
            }
        }
      for (auto *m : {&collocated, &values, &slopes, &curvatures})
        m->compress(dealii::VectorOperation::insert);
      // Conservative smoothing in its classic 1D form: the nearest
      // neighbours with equal weights, which damps mode k of N by
      // alpha (1 - cos(k pi / N)) per step, so the smooth part of the
      // string is barely touched.
      for (unsigned int i = 1; i + 1 < n; ++i)
        for (const unsigned int j : {i - 1, i + 1})
          if (!end_rows[j])
            {
              graph.indices[i].push_back(j);
              graph.weights[i].push_back(1.);
            }

      // Every rank runs the whole string: its vectors live on the rank.
      const auto all = dealii::complete_index_set(n);
      rhs.reinit(all, MPI_COMM_SELF);
      result.reinit(all, MPI_COMM_SELF);
      solver =
        std::make_unique<dealii::TrilinosWrappers::SolverDirect>(control);
      solver->initialize(collocated);
    }



    std::string
    CollocationWave1D::name() const
    {
      return "collocation-" + std::to_string(degree);
    }



    void
    CollocationWave1D::initialize_vector(Time::StateVector &x) const
    {
      x.reinit(rhs);
    }



    void
    CollocationWave1D::parameters(const Time::StateVector &d,
                                  dealii::Vector<double>  &c) const
    {
      rhs = d;
      solver->solve(result, rhs);
      c.reinit(n);
      c = result;
    }



    void
    CollocationWave1D::apply(const Time::StateVector &x,
                             Time::StateVector       &y) const
    {
      dealii::Vector<double> c, Bc(n);
      parameters(x, c);
      curvatures.vmult(Bc, c);
      if (y.size() != n)
        initialize_vector(y);
      std::transform(Bc.begin(), Bc.end(), y.begin(), [](const double b) {
        return -b;
      });
    }



    double
    CollocationWave1D::mass_product(const Time::StateVector &v,
                                    const Time::StateVector &w) const
    {
      dealii::Vector<double> cv, cw, av(n), aw(n);
      parameters(v, cv);
      parameters(w, cw);
      values.vmult(av, cv);
      values.vmult(aw, cw);
      double sum = 0;
      for (unsigned int i = 0; i < n; ++i)
        sum += cloud.volume(i) * av[i] * aw[i];
      return sum;
    }



    double
    CollocationWave1D::stiffness_product(const Time::StateVector &u,
                                         const Time::StateVector &w) const
    {
      dealii::Vector<double> cu, cw, gu(n), gw(n);
      parameters(u, cu);
      parameters(w, cw);
      slopes.vmult(gu, cu);
      slopes.vmult(gw, cw);
      double sum = 0;
      for (unsigned int i = 0; i < n; ++i)
        sum += cloud.volume(i) * gu[i] * gw[i];
      return speed * speed * sum;
    }



    void
    CollocationWave1D::interpolate(const dealii::Function<1> &f,
                                   Time::StateVector         &state) const
    {
      initialize_vector(state);
      double *entries = state.begin();
      for (unsigned int i = 1; i + 1 < n; ++i)
        entries[i] = f.value(cloud.position(i));
    }



    double
    CollocationWave1D::value(const Time::StateVector &state,
                             const double             x) const
    {
      dealii::Vector<double> c;
      parameters(state, c);
      const dealii::Point<1> p(x);
      const auto             ids = search.particles_covering(p);
      evaluator.reinit({p}, ids, p, -1, Meshfree::values);
      double u = 0;
      for (unsigned int m = 0; m < ids.size(); ++m)
        u += evaluator.value(0, m) * c[ids[m]];
      return u;
    }



    dealii::Vector<double>
    CollocationWave1D::nodal_values(const Time::StateVector &state) const
    {
      dealii::Vector<double> c, u(n);
      parameters(state, c);
      values.vmult(u, c);
      return u;
    }
  } // namespace Physics
} // namespace meshblend
