#include <deal.II/base/exceptions.h>

#include <meshblend/time/leap_frog.h>

#include <cmath>
#include <limits>

namespace meshblend
{
  namespace Time
  {
    LeapFrog::LeapFrog(const SemiDiscreteWave &system,
                       const LeapFrogSettings &settings)
        : system(system)
        , settings(settings)
    {
      AssertThrow(settings.time_step > 0 && std::isfinite(settings.time_step),
                  dealii::ExcMessage("The time step must be positive."));
      AssertThrow(settings.end_time > 0,
                  dealii::ExcMessage("The end time must be positive."));
      AssertThrow(settings.smoothing >= 0 && settings.smoothing <= 0.5,
                  dealii::ExcMessage(
                    "The smoothing parameter must lie in [0, 0.5]."));
      // The step is shortened so that the run ends on the end time.
      this->settings.time_step = settings.end_time / n_steps();
    }



    unsigned int
    LeapFrog::n_steps() const
    {
      return static_cast<unsigned int>(
        std::ceil(settings.end_time / settings.time_step * (1 - 1e-12)));
    }



    double
    LeapFrog::time_step() const
    {
      return settings.time_step;
    }



    void
    LeapFrog::run(StateVector                                    &u,
                  StateVector                                    &v,
                  const std::function<bool(const EnergyRecord &,
                                           const StateVector &,
                                           const StateVector &)> &observer)
    {
      const double       dt        = settings.time_step;
      const unsigned int N         = n_steps();
      const bool         symmetric = system.is_symmetric();

      StateVector a, v_half(v), v_next, v_mean;
      for (auto *w : {&a, &v_next, &v_mean})
        w->reinit(u);
      system.apply(u, a);
      v_half.add(-0.5 * dt, a);

      const auto record = [&](const unsigned int step,
                              const StateVector &velocity) {
        EnergyRecord r;
        r.step    = step;
        r.time    = step * dt;
        r.kinetic = 0.5 * system.mass_product(velocity, velocity);
        // u.Ku once: the strain energy and the invariant both need it, and
        // each product is a matrix-vector product (or two solves for
        // collocation) in every step.
        const double uKu = system.stiffness_product(u, u);
        r.strain         = 0.5 * uKu;
        r.invariant =
          symmetric ? 0.5 * system.mass_product(v_half, v_half) +
                        0.5 * (uKu + dt * system.stiffness_product(u, v_half))
                    : std::numeric_limits<double>::quiet_NaN();
        return r;
      };

      const EnergyRecord first = record(0, v);
      if (!observer(first, u, v))
        return;
      const double reference = first.total();

      for (unsigned int n = 0; n < N; ++n)
        {
          u.add(dt, v_half);
          system.apply(u, a);
          v_next = v_half;
          v_next.add(-dt, a);
          system.smooth(settings.smoothing, v_next);
          v_mean = v_half;
          v_mean += v_next;
          v_mean *= 0.5;
          v_half = v_next;

          const EnergyRecord r = record(n + 1, v_mean);
          const double       growth =
            reference > 0 ? r.total() / reference : (r.total() > 0 ? 1e300 : 0);
          const bool keep_going = observer(r, u, v_mean);
          AssertThrow(
            std::isfinite(r.total()) && growth <= settings.energy_growth_bound,
            ExcUnstableTimeStep(system.name(),
                                r.time,
                                r.step,
                                std::isfinite(growth)
                                  ? growth
                                  : std::numeric_limits<double>::infinity()));
          if (!keep_going)
            return;
        }
    }
  } // namespace Time
} // namespace meshblend
