#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/expectation_parameters.h>
#include <meshblend/io/parameters.h>

#include <climits>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// The expectations of wave runs and those comparing two methods.
      void
      declare_time_and_comparison_entries(dealii::ParameterHandler    &prm,
                                          const ExpectationParameters &defaults)
      {
        using namespace dealii::Patterns;
        using IO::declare;
        const std::string off = " Negative: not checked.";
        declare(prm,
                "Time rate",
                IO::parameter_text(defaults.expected_time_rate),
                Double(),
                "Expected fitted temporal rate (2 for leap-frog), within Rate "
                "tolerance." +
                  off);
        declare(prm,
                "Min time rate",
                IO::parameter_text(defaults.min_time_rate),
                Double(),
                "Lower bound on the fitted temporal rate (Wave/Time "
                "refinements)." +
                  off);
        declare(prm,
                "Max energy drift",
                IO::parameter_text(defaults.max_energy_drift),
                Double(),
                "Bound on max_n |E_n / E_0 - 1| (waves; the leap-frog "
                "invariant for Galerkin methods)." +
                  off);
        declare(prm,
                "Smoothing reduces oscillation",
                IO::parameter_text(defaults.smoothing_reduces_oscillation),
                Bool(),
                "Check that every *-smoothed wave method has less energy in "
                "the upper third of the spectrum than its unsmoothed twin at "
                "the last profile time (needs Wave/Profile times).");
        declare(
          prm,
          "Hybrid boundary equals FEM",
          IO::parameter_text(defaults.hybrid_boundary_equals_fem),
          Bool(),
          "Check that the hybrid's Dirichlet boundary error equals FEM's "
          "of the same degree (both are the FE interpolation error of g).");
        declare(prm,
                "Compared method",
                defaults.compared_method,
                Anything(),
                "A method of Method/Compare (name:degree) whose errors the "
                "ratio entries below compare with Reference method's at the "
                "same DoFs: the smaller of the two finest DoF counts, where "
                "the method with more DoFs is interpolated log-log between "
                "its levels.");
        declare(prm,
                "Reference method",
                defaults.reference_method,
                Anything(),
                "The method of Method/Compare (name:degree) that Compared "
                "method is measured against.");
        for (const auto &[error, bound] :
             {std::pair<std::string, double>{"L2", defaults.max_l2_ratio},
              {"H1", defaults.max_h1_ratio},
              {"boundary", defaults.max_boundary_ratio}})
          declare(prm,
                  "Max " + error + " ratio",
                  IO::parameter_text(bound),
                  Double(),
                  "Compared method's " + error +
                    " error over Reference method's at the same DoFs, at "
                    "most this." +
                    off);
      }
    } // namespace



    void
    ExpectationParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const ExpectationParameters defaults;
      prm.enter_subsection("Expectations");
      const std::string off = " Negative: not checked.";
      declare(prm,
              "L2 rate",
              IO::parameter_text(defaults.expected_l2_rate),
              Double(),
              "Expected fitted L2 rate (finest three levels)." + off);
      declare(prm,
              "H1 rate",
              IO::parameter_text(defaults.expected_h1_rate),
              Double(),
              "Expected fitted H1 rate." + off);
      declare(prm,
              "Optimal rates",
              IO::parameter_text(defaults.optimal_rates),
              Bool(),
              "Every method's fitted L2 and H1 rates within the rate "
              "tolerance of p + 1 and p, for its degree p (for scenes that "
              "compare methods of different degrees).");
      declare(prm,
              "Rate tolerance",
              IO::parameter_text(defaults.rate_tolerance),
              Double(0),
              "Allowed distance of the fitted rates from the expected ones.");
      declare(prm,
              "Min L2 rate",
              IO::parameter_text(defaults.min_l2_rate),
              Double(),
              "Lower bound." + off);
      declare(prm,
              "Min H1 rate",
              IO::parameter_text(defaults.min_h1_rate),
              Double(),
              "Lower bound." + off);
      declare(prm,
              "Max L2 error",
              IO::parameter_text(defaults.max_l2_error),
              Double(),
              "Bound on the finest level's L2 error." + off);
      declare(prm,
              "Max H1 error",
              IO::parameter_text(defaults.max_h1_error),
              Double(),
              "Bound on the finest level's H1 error." + off);
      declare(prm,
              "Max boundary error",
              IO::parameter_text(defaults.max_boundary_error),
              Double(),
              "Bound on max |u_h - g| on the Dirichlet boundary." + off);
      declare(prm,
              "Min boundary error",
              IO::parameter_text(defaults.min_boundary_error),
              Double(),
              "Lower bound on it (a visible error, e.g. Nitsche)." + off);
      declare(prm,
              "Max overshoot",
              IO::parameter_text(defaults.max_overshoot),
              Double(),
              "Bound on how far u_h leaves the range of the exact solution "
              "(max u_h - max u, min u - min u_h) on every level." +
                off);
      declare(prm,
              "Max probe error",
              IO::parameter_text(defaults.max_probe_error),
              Double(),
              "Bound on max |u_h - u| at the probe points (needs an exact "
              "solution)." +
                off);
      declare(prm,
              "Max probe stress error",
              IO::parameter_text(defaults.max_probe_stress_error),
              Double(),
              "Elasticity: bound on the finest level's max |sigma_h - "
              "sigma(u)| over the probe points and stress components (needs "
              "an exact displacement; sigma(u) from its gradient)." +
                off);
      declare(prm,
              "Min probe stress rate",
              IO::parameter_text(defaults.min_probe_stress_rate),
              Double(),
              "Elasticity: lower bound on the fitted rate (finest three "
              "levels, against h) of that probe stress error." +
                off);
      declare(prm,
              "Max locking growth",
              IO::parameter_text(defaults.max_locking_growth),
              Double(),
              "Elasticity with a Poisson ratio sweep: bound on every "
              "method's finest L2, H1 and energy errors at each nu over those "
              "at the sweep's first nu (with Elasticity/Locking remedy = B-bar "
              "the energy of the projected operator); with several levels its "
              "fitted L2 and H1 "
              "rates must also stay within 0.1 below those at the first nu." +
                off);
      declare_time_and_comparison_entries(prm, defaults);
      prm.leave_subsection();
    }



    void
    ExpectationParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Expectations");
      expected_l2_rate           = prm.get_double("L2 rate");
      expected_h1_rate           = prm.get_double("H1 rate");
      rate_tolerance             = prm.get_double("Rate tolerance");
      min_l2_rate                = prm.get_double("Min L2 rate");
      min_h1_rate                = prm.get_double("Min H1 rate");
      optimal_rates              = prm.get_bool("Optimal rates");
      max_l2_error               = prm.get_double("Max L2 error");
      max_h1_error               = prm.get_double("Max H1 error");
      max_boundary_error         = prm.get_double("Max boundary error");
      min_boundary_error         = prm.get_double("Min boundary error");
      hybrid_boundary_equals_fem = prm.get_bool("Hybrid boundary equals FEM");
      max_probe_error            = prm.get_double("Max probe error");
      max_probe_stress_error     = prm.get_double("Max probe stress error");
      min_probe_stress_rate      = prm.get_double("Min probe stress rate");
      max_overshoot              = prm.get_double("Max overshoot");
      max_locking_growth         = prm.get_double("Max locking growth");
      expected_time_rate         = prm.get_double("Time rate");
      min_time_rate              = prm.get_double("Min time rate");
      max_energy_drift           = prm.get_double("Max energy drift");
      smoothing_reduces_oscillation =
        prm.get_bool("Smoothing reduces oscillation");
      compared_method    = prm.get("Compared method");
      reference_method   = prm.get("Reference method");
      max_l2_ratio       = prm.get_double("Max L2 ratio");
      max_h1_ratio       = prm.get_double("Max H1 ratio");
      max_boundary_ratio = prm.get_double("Max boundary ratio");
      prm.leave_subsection();
    }
  } // namespace App
} // namespace meshblend
