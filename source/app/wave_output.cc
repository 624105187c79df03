#include <deal.II/base/convergence_table.h>

#include <meshblend/app/methods.h>
#include <meshblend/app/summary_json.h>
#include <meshblend/app/wave_results.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/postprocess/convergence_rate.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#ifndef MESHBLEND_GNUPLOT
#  define MESHBLEND_GNUPLOT ""
#endif

namespace meshblend
{
  namespace App
  {
    namespace
    {
      using IO::json_number;
      using IO::json_string;
      const double nan = std::numeric_limits<double>::quiet_NaN();
    } // namespace



    void
    print_wave_tables(const WaveStudyResults &study, std::ostream &out)
    {
      out << '\n'
          << std::left << std::setw(28) << "method" << std::right
          << std::setw(6) << "level" << std::setw(9) << "DoFs" << std::setw(12)
          << "dt_crit" << std::setw(12) << "dt" << std::setw(8) << "steps"
          << std::setw(12) << "L2 error" << std::setw(7) << "rate"
          << std::setw(12) << "drift" << std::setw(12) << "solution s"
          << std::setw(10) << "errors s" << '\n';
      for (const auto &m : study.methods)
        for (unsigned int l = 0; l < m.levels.size(); ++l)
          {
            const auto &r = m.levels[l];
            out << std::left << std::setw(28) << m.label << std::right
                << std::setw(6) << r.level << std::setw(9) << r.dofs
                << std::setprecision(3) << std::scientific << std::setw(12)
                << r.dt_critical << std::setw(12) << r.dt << std::setw(8)
                << r.steps << std::setw(12) << r.l2 << std::fixed
                << std::setprecision(2) << std::setw(7)
                << (l > 0 && std::isfinite(r.l2)
                      ? std::log(m.levels[l - 1].l2 / r.l2) /
                          std::log(m.levels[l - 1].h / r.h)
                      : nan)
                << std::scientific << std::setprecision(2) << std::setw(12)
                << r.drift << std::fixed << std::setw(12)
                << r.seconds_to_solution() << std::setw(10)
                << r.error_seconds + r.output_seconds << std::defaultfloat
                << '\n';
          }
      for (const auto &m : study.methods)
        if (std::isfinite(m.rate_l2))
          out << m.label << ": fitted L2 rate (finest three levels) "
              << std::setprecision(3) << m.rate_l2 << '\n';
      for (const auto &m : study.methods)
        if (!m.time_differences.empty())
          {
            out << m.label << ": |u_dt - u_dt/2| on the finest level:";
            for (const double e : m.time_differences)
              out << ' ' << std::setprecision(3) << e;
            out << ", fitted temporal rate " << m.time_rate << '\n';
          }
      bool header = false;
      for (const auto &m : study.methods)
        for (const auto &p : m.profiles)
          {
            if (!header)
              out << "\nnode-to-node oscillation (finest level)\n"
                  << std::left << std::setw(28) << "method" << std::right
                  << std::setw(12) << "time" << std::setw(16) << "upper-third E"
                  << std::setw(14) << "total var.\n";
            header = true;
            out << std::left << std::setw(28) << m.label << std::right
                << std::setprecision(4) << std::setw(12) << p.time
                << std::setw(16) << p.high_frequency << std::setw(14)
                << p.total_variation << '\n';
          }
    }



    void
    write_wave_tables(const WaveStudyResults &study)
    {
      std::ostringstream csv;
      csv
        << "method,level,dofs,h,dt_critical,critical_step_iterations,dt,steps,"
           "l2,energy_drift,setup_seconds,critical_seconds,"
           "stepping_seconds,seconds_to_solution,seconds_errors,"
           "seconds_output\n"
        << std::setprecision(study.scene.output.digits(10));
      for (const auto &m : study.methods)
        for (const auto &r : m.levels)
          csv << m.label << ',' << r.level << ',' << r.dofs << ',' << r.h << ','
              << r.dt_critical << ',' << r.critical_step_iterations << ','
              << r.dt << ',' << r.steps << ',' << r.l2 << ',' << r.drift << ','
              << r.setup_seconds << ',' << r.critical_seconds << ','
              << r.stepping_seconds << ',' << r.seconds_to_solution() << ','
              << r.error_seconds << ',' << r.output_seconds << '\n';
      IO::write_file_atomically(study.directory + "/convergence.csv",
                                csv.str());

      if (study.scene.wave.time_refinements > 0)
        {
          std::ostringstream t;
          t << "method,dt,difference_to_half_step\n" << std::setprecision(10);
          for (const auto &m : study.methods)
            for (unsigned int k = 0; k < m.time_differences.size(); ++k)
              t << m.label << ',' << m.time_steps[k] << ','
                << m.time_differences[k] << '\n';
          IO::write_file_atomically(study.directory + "/time_convergence.csv",
                                    t.str());
        }
      if (study.dim == 1 && !study.scene.wave.profile_times.empty())
        {
          std::ostringstream o;
          o << "method,time,upper_third_energy_fraction,total_variation\n"
            << std::setprecision(8);
          for (const auto &m : study.methods)
            for (const auto &p : m.profiles)
              o << m.label << ',' << p.time << ',' << p.high_frequency << ','
                << p.total_variation << '\n';
          IO::write_file_atomically(study.directory + "/oscillation.csv",
                                    o.str());

          // One column per method and time, one row per sample point; the
          // finest levels may differ in N between study.methods.
          std::ostringstream p;
          p << "# method time: x u_h (blocks of gnuplot's index)\n"
            << std::setprecision(10);
          for (const auto &m : study.methods)
            for (const auto &profile : m.profiles)
              {
                p << "# " << m.label << " t=" << profile.time << '\n';
                const unsigned int N = profile.values.size() - 1;
                for (unsigned int k = 0; k <= N; ++k)
                  p << study.x_left + (study.x_right - study.x_left) * k / N
                    << ' ' << profile.values[k] << '\n';
                p << "\n\n";
              }
          IO::write_file_atomically(study.directory + "/profiles.dat", p.str());
          std::ostringstream c;
          c << "method,time,x,u\n" << std::setprecision(10);
          for (const auto &m : study.methods)
            for (const auto &profile : m.profiles)
              {
                const unsigned int N = profile.values.size() - 1;
                for (unsigned int k = 0; k <= N; ++k)
                  c << m.label << ',' << profile.time << ','
                    << study.x_left + (study.x_right - study.x_left) * k / N
                    << ',' << profile.values[k] << '\n';
              }
          IO::write_file_atomically(study.directory + "/profiles.csv", c.str());
        }
    }



    void
    write_profile_plot(const WaveStudyResults &study, std::ostream &out)
    {
      const std::string gnuplot = MESHBLEND_GNUPLOT;
      if (gnuplot.empty())
        {
          out << "(gnuplot not found at configure time: profiles.png not "
                 "drawn; profiles.dat has the data)\n";
          return;
        }
      const unsigned int n_times = study.scene.wave.profile_times.size();
      std::ostringstream script;
      script << "set terminal png size " << 450 * n_times << ",420\n"
             << "set output 'profiles.png.tmp'\n"
             << "set multiplot layout 1," << n_times << " title '"
             << study.scene.title << "'\n"
             << "set grid\nset key bottom left font ',8'\nset xlabel 'x'\n"
             << "set ylabel 'u'\n";
      for (unsigned int t = 0; t < n_times; ++t)
        {
          script << "set title 't = " << study.scene.wave.profile_times[t]
                 << "'\nplot ";
          unsigned int block = 0;
          bool         first = true;
          for (const auto &m : study.methods)
            for (unsigned int k = 0; k < m.profiles.size(); ++k, ++block)
              if (k == t)
                {
                  script << (first ? "" : ", ") << "'profiles.dat' index "
                         << block << " using 1:2 with lines lw 2 title '"
                         << m.label << "'";
                  first = false;
                }
          script << (first ? "0 notitle" : "") << '\n';
        }
      script << "unset multiplot\n";
      IO::run_gnuplot(gnuplot, study.directory, "profiles", script.str());
    }



    std::vector<std::pair<std::string, bool>>
    check_wave_expectations(const WaveStudyResults &study)
    {
      std::vector<std::pair<std::string, bool>> checks;
      const auto                                number = [](const double x) {
        std::ostringstream s;
        s << std::setprecision(4) << x;
        return s.str();
      };
      for (const auto &m : study.methods)
        {
          const auto &finest = m.levels.back();
          if (study.scene.expectations.min_l2_rate >= 0)
            checks.emplace_back(
              m.label + ": fitted L2 rate " + number(m.rate_l2) +
                " >= " + number(study.scene.expectations.min_l2_rate),
              m.rate_l2 >= study.scene.expectations.min_l2_rate);
          if (study.scene.expectations.expected_l2_rate >= 0)
            checks.emplace_back(
              m.label + ": fitted L2 rate " + number(m.rate_l2) + " = " +
                number(study.scene.expectations.expected_l2_rate) + " +- " +
                number(study.scene.expectations.rate_tolerance),
              std::abs(m.rate_l2 - study.scene.expectations.expected_l2_rate) <=
                study.scene.expectations.rate_tolerance);
          if (study.scene.expectations.max_l2_error >= 0)
            checks.emplace_back(
              m.label + ": L2 error at the end time " + number(finest.l2) +
                " <= " + number(study.scene.expectations.max_l2_error),
              finest.l2 <= study.scene.expectations.max_l2_error);
          if (study.scene.expectations.expected_time_rate >= 0)
            checks.emplace_back(
              m.label + ": fitted temporal rate " + number(m.time_rate) +
                " = " + number(study.scene.expectations.expected_time_rate) +
                " +- " + number(study.scene.expectations.rate_tolerance),
              std::abs(m.time_rate -
                       study.scene.expectations.expected_time_rate) <=
                study.scene.expectations.rate_tolerance);
          if (study.scene.expectations.min_time_rate >= 0)
            checks.emplace_back(
              m.label + ": fitted temporal rate " + number(m.time_rate) +
                " >= " + number(study.scene.expectations.min_time_rate),
              m.time_rate >= study.scene.expectations.min_time_rate);
          if (study.scene.expectations.max_energy_drift >= 0)
            {
              double drift = 0;
              for (const auto &r : m.levels)
                drift = std::max(drift, r.drift);
              checks.emplace_back(
                m.label + ": energy drift " + number(drift) +
                  " <= " + number(study.scene.expectations.max_energy_drift),
                drift <= study.scene.expectations.max_energy_drift);
            }
        }
      if (study.scene.expectations.smoothing_reduces_oscillation)
        for (const auto &m : study.methods)
          if (m.smoothed)
            for (const auto &twin : study.methods)
              if (!twin.smoothed &&
                  find_method(m.choice.name).twin == twin.choice.name &&
                  twin.choice.degree == m.choice.degree &&
                  !m.profiles.empty() && !twin.profiles.empty())
                {
                  const double a = m.profiles.back().high_frequency,
                               b = twin.profiles.back().high_frequency;
                  checks.emplace_back(m.label +
                                        ": upper-third energy fraction " +
                                        number(a) + " < " + number(b) + " of " +
                                        twin.label,
                                      a < b);
                }
      return checks;
    }



    std::string
    wave_summary_json(const WaveStudyResults                          &study,
                      const std::vector<std::pair<std::string, bool>> &checks)
    {
      const auto        &wave = study.scene.wave;
      std::ostringstream scene_fields;
      scene_fields << ", \"wave\": {\"speed\": " << json_number(wave.wave_speed)
                   << ", \"end_time\": " << json_number(wave.end_time)
                   << ", \"mass\": " << json_string(wave.mass) << "}";
      std::vector<std::string> methods;
      for (const auto &m : study.methods)
        {
          std::ostringstream j;
          j << "{\"method\": " << json_string(m.label)
            << ", \"base\": " << json_string(m.choice.name)
            << ", \"degree\": " << m.choice.degree << ", \"dim\": " << study.dim
            << ", \"smoothing\": "
            << json_number(m.smoothed ? wave.smoothing : 0)
            << ",\n     \"rates\": {\"L2\": " << json_number(m.rate_l2)
            << ", \"time\": " << json_number(m.time_rate)
            << "},\n     \"levels\": [";
          for (unsigned int l = 0; l < m.levels.size(); ++l)
            {
              const auto &r = m.levels[l];
              j << (l ? "," : "") << "\n      {\"level\": " << r.level
                << ", \"max_cell_diameter\": " << json_number(r.h)
                << ", \"dofs\": {\"total\": " << r.dofs << "}";
              if (!r.mesh.empty())
                j << ", \"ranks\": {\"mesh\": " << json_string(r.mesh) << "}";
              j << ",\n       \"errors\": {\"L2\": " << json_number(r.l2)
                << ", \"energy_drift\": " << json_number(r.drift) << "}"
                << ",\n       \"time_step\": {\"critical\": "
                << json_number(r.dt_critical)
                << ", \"critical_step_iterations\": "
                << r.critical_step_iterations
                << ", \"used\": " << json_number(r.dt)
                << ", \"steps\": " << r.steps << "}"
                << ",\n       \"seconds\": {\"setup\": "
                << json_number(r.setup_seconds)
                << ", \"critical step\": " << json_number(r.critical_seconds)
                << ", \"stepping\": " << json_number(r.stepping_seconds)
                << ", \"to solution\": " << json_number(r.seconds_to_solution())
                << ", \"errors\": " << json_number(r.error_seconds)
                << ", \"output\": " << json_number(r.output_seconds) << "}}";
            }
          j << "],\n     \"oscillation\": [";
          for (unsigned int k = 0; k < m.profiles.size(); ++k)
            j << (k ? ", " : "")
              << "{\"time\": " << json_number(m.profiles[k].time)
              << ", \"upper_third_energy\": "
              << json_number(m.profiles[k].high_frequency)
              << ", \"total_variation\": "
              << json_number(m.profiles[k].total_variation) << "}";
          j << "]}";
          methods.push_back(j.str());
        }
      return summary_json(study.scene,
                          study.dim,
                          study.mesh,
                          scene_fields.str(),
                          methods,
                          checks);
    }
  } // namespace App
} // namespace meshblend
