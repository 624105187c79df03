#include <deal.II/base/exceptions.h>

#include <meshblend/base/hashed_random.h>
#include <meshblend/time/critical_time_step.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>

namespace meshblend
{
  namespace Time
  {
    namespace
    {
      /// The fixed pseudo-random start (zero on fixed DoFs), of unit norm.
      StateVector
      start_vector(const SemiDiscreteWave &system)
      {
        StateVector x;
        system.initialize_vector(x);
        double      *entries = x.begin();
        const auto   names   = system.dof_names();
        unsigned int k       = 0;
        AssertDimension(names.size(), x.locally_owned_size());
        for (const auto i : x.locally_owned_elements())
          {
            entries[k] =
              system.is_fixed(i) ? 0. : Base::uniform_of_name(names[k]);
            ++k;
          }
        const double norm = x.l2_norm();
        AssertThrow(norm > 0,
                    dealii::ExcMessage(
                      "Every DoF of " + system.name() +
                      " is fixed: there is no wave to step in time."));
        x /= norm;
        return x;
      }



      void
      check_finite(const SemiDiscreteWave &system, const double lambda)
      {
        AssertThrow(std::isfinite(lambda),
                    dealii::ExcMessage("The iteration for the critical time "
                                       "step of " +
                                       system.name() +
                                       " produced a non-finite value."));
      }



      /**
       * Records @p estimate in @p result and @p history; true once it has
       * changed by less than @p tolerance (relative, result.change) over the
       * last @p window iterations.
       */
      bool
      record(const double        estimate,
             const unsigned int  window,
             const double        tolerance,
             std::deque<double> &history,
             CriticalTimeStep   &result)
      {
        result.lambda_max = estimate;
        history.push_back(estimate);
        if (history.size() <= window)
          return false;
        history.pop_front();
        result.change = std::abs(history.back() - history.front()) /
                        std::max(std::abs(history.back()), 1e-300);
        return result.change < tolerance;
      }



      /**
       * The largest eigenvalue of the symmetric tridiagonal matrix with
       * diagonal @p a and off-diagonal @p b, by bisection on the Sturm
       * count (the number of eigenvalues below x), from @p lower (known to
       * lie below it) to Gershgorin's bound.
       */
      double
      largest_tridiagonal_eigenvalue(const std::vector<double> &a,
                                     const std::vector<double> &b,
                                     double                     lower)
      {
        const std::size_t k     = a.size();
        double            upper = -1e300;
        for (std::size_t i = 0; i < k; ++i)
          upper = std::max(upper,
                           a[i] + (i > 0 ? std::abs(b[i - 1]) : 0.) +
                             (i + 1 < k ? std::abs(b[i]) : 0.));
        lower            = std::min(lower, upper);
        const auto below = [&](const double x) {
          std::size_t count = 0;
          double      d     = 1;
          for (std::size_t i = 0; i < k; ++i)
            {
              d = a[i] - x - (i > 0 ? b[i - 1] * b[i - 1] / d : 0.);
              if (d == 0)
                d = 1e-300;
              count += d < 0;
            }
          return count;
        };
        for (unsigned int step = 0;
             step < 200 &&
             upper - lower > 1e-15 * std::max(std::abs(upper), 1e-300);
             ++step)
          {
            const double middle                  = 0.5 * (lower + upper);
            (below(middle) == k ? upper : lower) = middle;
          }
        return upper;
      }



      /**
       * Lanczos in the mass inner product, where L = M^-1 K is self-adjoint:
       * the largest Ritz value of the tridiagonal projection. It rises to
       * lambda_max from below, and in a cluster of eigenvalues at the top
       * of the spectrum far faster than the power iteration's Rayleigh
       * quotient (which, for a relative gap delta, gains a factor
       * (1 - delta)^2 per iteration only).
       */
      CriticalTimeStep
      lanczos(const SemiDiscreteWave &system,
              const double            tolerance,
              const unsigned int      max_iterations)
      {
        StateVector q = start_vector(system);
        q /= std::sqrt(system.mass_product(q, q));
        StateVector         previous(q), w(q);
        std::vector<double> alpha, beta;
        std::deque<double>  history;
        CriticalTimeStep    result;
        double              theta = -1e300;
        for (unsigned int k = 1; k <= max_iterations; ++k)
          {
            system.apply(q, w);
            alpha.push_back(system.stiffness_product(q, q));
            w.add(-alpha.back(), q);
            if (!beta.empty())
              w.add(-beta.back(), previous);
            const double norm = std::sqrt(system.mass_product(w, w));
            // A NaN would pass the bisection unnoticed (every comparison
            // with it is false): check the recurrence's own numbers.
            check_finite(system, alpha.back());
            check_finite(system, norm);
            theta = largest_tridiagonal_eigenvalue(alpha, beta, theta);
            check_finite(system, theta);
            result.iterations = k;
            if (record(theta, 10, tolerance, history, result))
              break;
            // An invariant subspace: theta is an eigenvalue of L, and
            // the largest one the start vector reaches.
            if (norm <= 1e-14 * std::abs(theta))
              {
                result.change = 0;
                break;
              }
            beta.push_back(norm);
            previous = q;
            q        = w;
            q /= norm;
          }
        AssertThrow(theta > 0,
                    dealii::ExcMessage("The operator of " + system.name() +
                                       " is zero: no wave can propagate."));
        return result;
      }



      /// The power iteration, for an L that is not self-adjoint in any
      /// inner product at hand (collocation): the norm ratio.
      CriticalTimeStep
      power_iteration(const SemiDiscreteWave &system,
                      const double            tolerance,
                      const unsigned int      max_iterations)
      {
        StateVector        x = start_vector(system), y(x);
        CriticalTimeStep   result;
        std::deque<double> history;
        for (unsigned int k = 1; k <= max_iterations; ++k)
          {
            system.apply(x, y);
            const double lambda = y.l2_norm() / x.l2_norm();
            check_finite(system, lambda);
            result.iterations = k;
            if (record(lambda, 20, tolerance, history, result))
              break;
            const double norm = y.l2_norm();
            AssertThrow(norm > 0,
                        dealii::ExcMessage("The operator of " + system.name() +
                                           " is zero: no wave can propagate."));
            x = y;
            x /= norm;
          }
        return result;
      }
    } // namespace



    CriticalTimeStep
    critical_time_step(const SemiDiscreteWave &system,
                       const double            tolerance,
                       const unsigned int      max_iterations)
    {
      auto result =
        system.is_symmetric()
          ? lanczos(system, tolerance > 0 ? tolerance : 1e-10, max_iterations)
          : power_iteration(system,
                            tolerance > 0 ? tolerance : 1e-6,
                            max_iterations);
      result.dt = 2. / std::sqrt(std::abs(result.lambda_max));
      return result;
    }
  } // namespace Time
} // namespace meshblend
