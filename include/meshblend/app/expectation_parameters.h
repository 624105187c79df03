#ifndef meshblend_app_expectation_parameters_h
#define meshblend_app_expectation_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// Expectations/*: what a scene asserts about its results (negative
    /// bounds are not checked); the program exits 1 when one fails.
    struct ExpectationParameters
    {
      double expected_l2_rate = -1, expected_h1_rate = -1, rate_tolerance = 0.2;
      double min_l2_rate = -1, min_h1_rate = -1;
      /// Every method's rates within the tolerance of p + 1 (L2) and p (H1).
      bool   optimal_rates = false;
      double max_l2_error = -1, max_h1_error = -1;
      double max_boundary_error = -1, min_boundary_error = -1;
      double max_overshoot              = -1;
      bool   hybrid_boundary_equals_fem = false;
      double max_probe_error            = -1;
      double max_probe_stress_error     = -1;
      double min_probe_stress_rate      = -1;
      /// Elasticity with a Poisson ratio sweep: every method's finest L2,
      /// H1 and energy errors at each nu at most this times those at the
      /// first
      /// nu, and (with rates) its fitted rates at most 0.1 below them.
      double max_locking_growth = -1;
      double expected_time_rate = -1, min_time_rate = -1, max_energy_drift = -1;
      bool   smoothing_reduces_oscillation = false;
      /// Two methods of Method/Compare ("name:degree") and the largest
      /// ratios of the compared one's finest-level errors to the
      /// reference's at the same DoFs (method_comparison.h).
      std::string compared_method, reference_method;
      double      max_l2_ratio = -1, max_h1_ratio = -1, max_boundary_ratio = -1;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace App
} // namespace meshblend

#endif
