#include <deal.II/base/exceptions.h>

#include <meshblend/time/critical_time_step.h>

#include <cmath>
#include <deque>
#include <random>

namespace meshblend
{
  namespace Time
  {
    CriticalTimeStep
    critical_time_step(const SemiDiscreteWave &system,
                       const double            tolerance,
                       const unsigned int      max_iterations)
    {
      const unsigned int                     n = system.size();
      dealii::Vector<double>                 x(n), y(n);
      std::mt19937                           generator(12345);
      std::uniform_real_distribution<double> uniform(-1., 1.);
      const auto                            &fixed = system.fixed();
      for (unsigned int i = 0; i < n; ++i)
        x[i] = fixed[i] ? 0. : uniform(generator);
      AssertThrow(system.norm(x) > 0,
                  dealii::ExcMessage(
                    "Every DoF of " + system.name() +
                    " is fixed: there is no wave to step in time."));
      x /= system.norm(x);

      CriticalTimeStep   result;
      std::deque<double> history;
      for (unsigned int k = 1; k <= max_iterations; ++k)
        {
          system.apply(x, y);
          // The Rayleigh quotient of the pencil (K, M) where it exists (a
          // lower bound of lambda_max that converges twice as fast as the
          // norm ratio), the norm ratio otherwise.
          const double lambda =
            system.is_symmetric()
              ? system.stiffness_product(x, x) / system.mass_product(x, x)
              : system.norm(y) / system.norm(x);
          AssertThrow(std::isfinite(lambda),
                      dealii::ExcMessage("The power iteration for the "
                                         "critical time step of " +
                                         system.name() +
                                         " produced a non-finite value."));
          result.lambda_max = lambda;
          result.iterations = k;
          history.push_back(lambda);
          if (history.size() > 20)
            {
              history.pop_front();
              result.change = std::abs(history.back() - history.front()) /
                              std::max(std::abs(history.back()), 1e-300);
              if (result.change < tolerance)
                break;
            }
          const double norm = system.norm(y);
          AssertThrow(norm > 0,
                      dealii::ExcMessage("The operator of " + system.name() +
                                         " is zero: no wave can propagate."));
          x = y;
          x /= norm;
        }
      result.dt = 2. / std::sqrt(std::abs(result.lambda_max));
      return result;
    }
  } // namespace Time
} // namespace meshblend
