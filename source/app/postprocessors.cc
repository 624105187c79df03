#include <meshblend/app/postprocessors.h>
#include <meshblend/app/steady_output.h>
#include <meshblend/io/atomic_file.h>

#include <iomanip>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// probes.csv: the finest level's rows of every method.
      void
      write_probes_csv(const StudyResults &study)
      {
        std::ostringstream csv;
        csv << study.probe_header << std::setprecision(12);
        for (const auto &record : study.records)
          for (const auto &row : record.probes)
            {
              csv << record.label;
              for (const double x : row)
                csv << ',' << x;
              csv << '\n';
            }
        IO::write_file_atomically(study.output_directory + "/probes.csv",
                                  csv.str());
      }
    } // namespace



    bool
    print_expectations(const std::vector<std::pair<std::string, bool>> &checks,
                       std::ostream                                    &out)
    {
      bool passed = true;
      if (!checks.empty())
        out << "\nexpectations\n";
      for (const auto &[what, ok] : checks)
        {
          out << (ok ? "PASS " : "FAIL ") << what << '\n';
          passed = passed && ok;
        }
      return passed;
    }



    SteadyPostprocessors
    make_steady_postprocessors(const StudyResults &study)
    {
      const auto          &scene = study.scene;
      SteadyPostprocessors list;
      list.emplace_back("convergence tables",
                        "",
                        [](const StudyResults &s, std::ostream &out) {
                          print_convergence_tables(s, out);
                        });
      if (scene.equation == "elasticity" &&
          !scene.elasticity.poisson_sweep.empty())
        list.emplace_back("locking table", "locking.csv", write_locking_table);
      // convergence.csv also for one level: it holds the phase times.
      list.emplace_back("convergence.csv",
                        "convergence.csv",
                        [](const StudyResults &s, std::ostream &) {
                          IO::write_file_atomically(s.output_directory +
                                                      "/convergence.csv",
                                                    convergence_csv(s));
                        });
      if (!study.probe_header.empty())
        list.emplace_back("probes",
                          "probes.csv",
                          [](const StudyResults &s, std::ostream &) {
                            write_probes_csv(s);
                          });
      if (scene.output.error_vs_runtime)
        list.emplace_back("error against run time",
                          "error_vs_runtime.{csv,png}",
                          write_error_vs_runtime_plot);
      if (scene.output.error_vs_runtime)
        list.emplace_back("time to accuracy",
                          "time_to_accuracy.csv",
                          write_time_to_accuracy);
      return list;
    }



    WavePostprocessors
    make_wave_postprocessors(const WaveStudyResults &study)
    {
      const auto &wave     = study.scene.wave;
      const bool  profiles = study.dim == 1 && !wave.profile_times.empty();
      WavePostprocessors list;
      list.emplace_back("wave tables",
                        "",
                        [](const WaveStudyResults &s, std::ostream &out) {
                          print_wave_tables(s, out);
                        });
      list.emplace_back("wave CSV files",
                        std::string("convergence.csv") +
                          (wave.time_refinements > 0 ? ", time_convergence.csv"
                                                     : "") +
                          (profiles ? ", profiles.csv, oscillation.csv" : ""),
                        [](const WaveStudyResults &s, std::ostream &) {
                          write_wave_tables(s);
                        });
      if (profiles)
        list.emplace_back("profile plot", "profiles.png", write_profile_plot);
      return list;
    }
  } // namespace App
} // namespace meshblend
