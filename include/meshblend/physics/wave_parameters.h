#ifndef meshblend_physics_wave_parameters_h
#define meshblend_physics_wave_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// Wave/*: u_tt = c^2 lap u, u = 0 on the fixed parts (Equation/Dirichlet
    /// boundary ids), free on the rest; leap-frog stepping and its outputs.
    struct WaveParameters
    {
      // boundary ids), free (du/dn = 0) on the rest of the boundary.
      double              wave_speed           = 1;
      std::string         initial_displacement = "0", initial_velocity = "0";
      std::string         wave_exact; ///< in x (y, z) and t; empty: none
      double              end_time = 1, time_step = 0, cfl = 0.5;
      unsigned int        time_refinements    = 0;
      unsigned int        n_steps             = 0; ///< 0: from end_time
      std::string         mass                = "consistent";
      bool                allow_unstable      = false;
      double              energy_growth_bound = 10;
      unsigned int        output_every = 0, energy_every = 1;
      double              smoothing = 0.1;
      std::vector<double> profile_times;
      unsigned int        critical_step_iterations = 20000;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /// Refuses a wave speed, end time or step no run can use.
      void
      check() const;
    };
  } // namespace Physics
} // namespace meshblend

#endif
