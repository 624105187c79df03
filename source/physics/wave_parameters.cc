#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/parameters.h>
#include <meshblend/physics/wave_parameters.h>

#include <climits>

namespace meshblend
{
  namespace Physics
  {
    namespace
    {
      /// The entries on unstable runs, smoothing and what a run writes.
      void
      declare_stability_and_output_entries(dealii::ParameterHandler &prm,
                                           const WaveParameters     &defaults)
      {
        using namespace dealii::Patterns;
        using IO::declare;
        declare(prm,
                "Allow unstable",
                IO::parameter_text(defaults.allow_unstable),
                Bool(),
                "Run a step above the critical one anyway; the run then stops "
                "with a message when the energy grows beyond the bound.");
        declare(prm,
                "Energy growth bound",
                IO::parameter_text(defaults.energy_growth_bound),
                Double(1),
                "Total energy over its initial value at which a run is called "
                "unstable and stopped.");
        declare(prm,
                "Output every",
                IO::parameter_text(defaults.output_every),
                Integer(0),
                "VTU of the finest level every N steps (and the first and "
                "last). 0: first and last only.");
        declare(prm,
                "Energy every",
                IO::parameter_text(defaults.energy_every),
                Integer(1),
                "Rows of energy_<method>.csv: every N steps.");
        declare(prm,
                "Smoothing parameter",
                IO::parameter_text(defaults.smoothing),
                Double(0, 0.5),
                "alpha of conservative smoothing (Wen, Hicks & Swegle): "
                "v_i += alpha sum_j w_ij (v_j - v_i) / sum_j w_ij after every "
                "step, for the *-smoothed methods.");
        declare(prm,
                "Profile times",
                IO::parameter_text(defaults.profile_times),
                List(Double(0)),
                "Times at which the finest level's u_h is sampled for "
                "profiles.csv, the plot and the oscillation table (1D).");
        declare(prm,
                "Critical step iterations",
                IO::parameter_text(defaults.critical_step_iterations),
                Integer(10),
                "Most iterations of the critical step's eigenvalue estimate "
                "(Lanczos; the power iteration for collocation).");
      }
    } // namespace



    void
    WaveParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const WaveParameters defaults;
      prm.enter_subsection("Wave");
      declare(prm,
              "Wave speed",
              IO::parameter_text(defaults.wave_speed),
              Double(0),
              "c in u_tt = c^2 lap u.");
      declare(prm,
              "Initial displacement",
              defaults.initial_displacement,
              Anything(),
              "u(x, 0), an expression in x (y, z) and the constants.");
      declare(prm,
              "Initial velocity",
              defaults.initial_velocity,
              Anything(),
              "u_t(x, 0).");
      declare(prm,
              "Exact solution",
              defaults.wave_exact,
              Anything(),
              "u(x, t), in x (y, z) and t: L2 errors at the end time. Empty: "
              "none.");
      declare(prm,
              "End time",
              IO::parameter_text(defaults.end_time),
              Double(0),
              "The run ends here.");
      declare(prm,
              "Number of steps",
              IO::parameter_text(defaults.n_steps),
              Integer(0),
              "Run this many steps of each method's own step instead (the end "
              "time is then steps times dt). 0: use End time.");
      declare(prm,
              "Time step",
              IO::parameter_text(defaults.time_step),
              Double(0),
              "The leap-frog step (shortened to end on the end time); it "
              "must lie below the computed critical step. 0: CFL times the "
              "critical step of each method and level.");
      declare(prm,
              "CFL",
              IO::parameter_text(defaults.cfl),
              Double(0),
              "The step as a fraction of the critical one (when Time step "
              "= 0); above 1 is unstable.");
      declare(prm,
              "Time refinements",
              IO::parameter_text(defaults.time_refinements),
              Integer(0, 8),
              "Halve the step this many times on the finest level and fit "
              "the rate of |u_dt - u_dt/2| (temporal convergence).");
      declare(prm,
              "Mass",
              defaults.mass,
              Selection("consistent|lumped"),
              "Galerkin mass matrix; lumped is row-sum lumping (refused "
              "where a row sum is not positive).");
      declare_stability_and_output_entries(prm, defaults);
      prm.leave_subsection();
    }



    void
    WaveParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Wave");
      wave_speed           = prm.get_double("Wave speed");
      initial_displacement = prm.get("Initial displacement");
      initial_velocity     = prm.get("Initial velocity");
      wave_exact           = prm.get("Exact solution");
      end_time             = prm.get_double("End time");
      time_step            = prm.get_double("Time step");
      cfl                  = prm.get_double("CFL");
      time_refinements     = prm.get_integer("Time refinements");
      n_steps              = prm.get_integer("Number of steps");
      mass                 = prm.get("Mass");
      allow_unstable       = prm.get_bool("Allow unstable");
      energy_growth_bound  = prm.get_double("Energy growth bound");
      output_every         = prm.get_integer("Output every");
      energy_every         = prm.get_integer("Energy every");
      smoothing            = prm.get_double("Smoothing parameter");
      profile_times.clear();
      for (const auto &v :
           dealii::Utilities::split_string_list(prm.get("Profile times")))
        profile_times.push_back(dealii::Utilities::string_to_double(v));
      critical_step_iterations = prm.get_integer("Critical step iterations");
      prm.leave_subsection();
    }


    void
    WaveParameters::check() const
    {
      AssertThrow(wave_speed > 0,
                  dealii::ExcMessage("Wave/Wave speed must be positive."));
      AssertThrow(end_time > 0,
                  dealii::ExcMessage("Wave/End time must be positive."));
      AssertThrow(time_step > 0 || cfl > 0,
                  dealii::ExcMessage("Give Wave/Time step or a positive "
                                     "Wave/CFL."));
    }
  } // namespace Physics
} // namespace meshblend
