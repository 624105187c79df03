#ifndef meshblend_time_leap_frog_h
#define meshblend_time_leap_frog_h

#include <deal.II/base/exceptions.h>

#include <meshblend/time/semi_discrete_wave.h>

#include <functional>
#include <string>

namespace meshblend
{
  namespace Time
  {
    struct LeapFrogSettings
    {
      double time_step = 0;
      double end_time  = 0;
      /// Conservative smoothing of the velocity after every step (0: off).
      double smoothing = 0;
      /**
       * The run stops with ExcUnstableTimeStep when the total energy grows
       * beyond this factor times its initial value (or beyond the largest
       * initial one of kinetic and strain energy, when the start is at
       * rest and unstrained).
       */
      double energy_growth_bound = 10;
    };

    /// The energies at an integer step n (v_n = (v_{n-1/2} + v_{n+1/2})/2).
    struct EnergyRecord
    {
      unsigned int step    = 0;
      double       time    = 0;
      double       kinetic = 0, strain = 0;
      double
      total() const
      {
        return kinetic + strain;
      }
      /**
       * The leap-frog invariant 1/2 v_{n+1/2}.M v_{n+1/2} +
       * 1/2 u_n.K u_{n+1}: constant to round-off for a symmetric system
       * below the critical step (it equals the total energy up to
       * O(dt^2 omega^2)). NaN for non-symmetric systems.
       */
      double invariant = 0;
    };

    DeclException4(ExcUnstableTimeStep,
                   std::string,
                   double,
                   unsigned int,
                   double,
                   << "The run of " << arg1 << " is unstable: at t = " << arg2
                   << " (step " << arg3 << ") the total energy has grown to "
                   << arg4
                   << " times its initial value. The time step is above the "
                      "critical one; lower the time step or the CFL number "
                      "(Wave/CFL), or switch off Wave/Allow unstable.");

    /**
     * Central differences (leap-frog) for u'' = -L u:
     * v_{n+1/2} = v_{n-1/2} - dt L u_n, u_{n+1} = u_n + dt v_{n+1/2},
     * started with v_{1/2} = v_0 - dt/2 L u_0.
     */
    class LeapFrog
    {
    public:
      LeapFrog(const SemiDiscreteWave &system,
               const LeapFrogSettings &settings);

      /**
       * Runs from (u0, v0) to the end time. @p observer is called at every
       * integer step with the displacement, the velocity v_n and the
       * energies; it may stop the run early by returning false.
       */
      void
      run(StateVector                                    &u,
          StateVector                                    &v,
          const std::function<bool(const EnergyRecord &,
                                   const StateVector &,
                                   const StateVector &)> &observer);

      unsigned int
      n_steps() const;
      /// The step used: the given one, shortened to end on the end time.
      double
      time_step() const;

    private:
      const SemiDiscreteWave &system;
      LeapFrogSettings        settings;
    };
  } // namespace Time
} // namespace meshblend

#endif
