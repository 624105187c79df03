#ifndef meshblend_app_postprocessors_h
#define meshblend_app_postprocessors_h

#include <meshblend/app/study_results.h>
#include <meshblend/app/wave_results.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /**
     * One output of a finished study (ASPECT's postprocessors): a table
     * printed, a CSV file, a plot. The drivers build only those the scene
     * names (make_steady_postprocessors, make_wave_postprocessors) and run
     * them in order after every solve succeeded; summary.json is written
     * after them, last, so that a run stopped by an error leaves the
     * previous summary as it was.
     */
    template <typename Results>
    class Postprocessor
    {
    public:
      using Action = std::function<void(const Results &, std::ostream &)>;

      Postprocessor(std::string name, std::string files, Action action)
          : name_(std::move(name))
          , files_(std::move(files))
          , action(std::move(action))
      {}

      /// What it is, for messages ("convergence tables", "probes").
      const std::string &
      name() const
      {
        return name_;
      }
      /// The files it writes in the output directory (empty: it prints).
      const std::string &
      files() const
      {
        return files_;
      }
      void
      execute(const Results &results, std::ostream &out) const
      {
        action(results, out);
      }

    private:
      std::string name_, files_;
      Action      action;
    };

    using SteadyPostprocessors = std::vector<Postprocessor<StudyResults>>;
    using WavePostprocessors   = std::vector<Postprocessor<WaveStudyResults>>;

    /// The outputs a steady study's scene asks for: the convergence tables
    /// and convergence.csv always; locking.csv with a Poisson ratio sweep,
    /// probes.csv with probe points, error_vs_runtime with
    /// Output/Error vs runtime.
    SteadyPostprocessors
    make_steady_postprocessors(const StudyResults &study);

    /// The outputs of a wave study: its tables and CSV files always, the
    /// profile plot for a 1D string with Wave/Profile times.
    WavePostprocessors
    make_wave_postprocessors(const WaveStudyResults &study);

    /// Prints every expectation as PASS or FAIL; whether all passed.
    bool
    print_expectations(const std::vector<std::pair<std::string, bool>> &checks,
                       std::ostream                                    &out);

    /// ", a, b" for the closing "wrote ..." line: the files of @p list.
    template <typename Results>
    std::string
    files_written(const std::vector<Postprocessor<Results>> &list)
    {
      std::string files;
      for (const auto &p : list)
        if (!p.files().empty())
          files += ", " + p.files();
      return files;
    }
  } // namespace App
} // namespace meshblend

#endif
