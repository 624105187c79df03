#ifndef meshblend_app_wave_results_h
#define meshblend_app_wave_results_h

#include <meshblend/app/scene.h>

#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// One method on one level.
    struct WaveRecord
    {
      unsigned int  level = 0;
      unsigned long dofs  = 0;
      double        h = 0, dt_critical = 0, dt = 0;
      /// The level's own step (before halvings in the temporal study).
      double       base_dt                  = 0;
      unsigned int critical_step_iterations = 0, steps = 0;
      double       l2 = std::numeric_limits<double>::quiet_NaN(), drift = 0;
      /// To the solution: setup, critical step and stepping (without the
      /// step observers' output); apart: the L2 error and the output.
      double setup_seconds = 0, critical_seconds = 0, stepping_seconds = 0;
      double error_seconds = 0, output_seconds = 0;
      /// On several ranks the mesh the level ran on ("distributed" or
      /// "shared"); empty on one.
      std::string mesh;

      double
      seconds_to_solution() const
      {
        return setup_seconds + critical_seconds + stepping_seconds;
      }
    };

    /// A sampled string at one time (1D).
    struct Profile
    {
      double              time = 0;
      std::vector<double> values;
      double high_frequency  = std::numeric_limits<double>::quiet_NaN(),
             total_variation = std::numeric_limits<double>::quiet_NaN();
    };

    struct MethodRuns
    {
      MethodChoice            choice;
      std::string             label;
      bool                    smoothed = false;
      std::vector<WaveRecord> levels;
      double rate_l2 = std::numeric_limits<double>::quiet_NaN();
      /// Temporal convergence on the finest level: dt and |u_dt - u_dt/2|.
      std::vector<double>  time_steps, time_differences;
      double               time_rate = std::numeric_limits<double>::quiet_NaN();
      std::vector<Profile> profiles;
    };

    /// What a wave study produced, for its writers and checks.
    struct WaveStudyResults
    {
      const Scene &scene;
      unsigned int dim;
      /// The gmsh file read, or the deal.II generator.
      std::string                    mesh;
      std::string                    directory;
      const std::vector<MethodRuns> &methods;
      /// The ends of a 1D string (for its profiles).
      double x_left, x_right;
    };

    /// The convergence table of every method, the temporal study and the
    /// oscillation table of the profiles, as text.
    void
    print_wave_tables(const WaveStudyResults &study, std::ostream &out);
    /// convergence.csv, time_convergence.csv and the profiles.
    void
    write_wave_tables(const WaveStudyResults &study);
    /// profiles.png (gnuplot), when profiles were taken.
    void
    write_profile_plot(const WaveStudyResults &study, std::ostream &out);
    /// Expectations/* on a wave study.
    std::vector<std::pair<std::string, bool>>
    check_wave_expectations(const WaveStudyResults &study);
    /// summary.json of a wave study.
    std::string
    wave_summary_json(const WaveStudyResults                          &study,
                      const std::vector<std::pair<std::string, bool>> &checks);
  } // namespace App
} // namespace meshblend

#endif
