#ifndef meshblend_app_steady_output_h
#define meshblend_app_steady_output_h

#include <meshblend/app/study_results.h>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// A ConvergenceTable per method and the side-by-side table of the
    /// finest level, as text.
    void
    print_convergence_tables(const StudyResults &study, std::ostream &out);

    /// The finest level of every method side by side (errors, rates, phase
    /// times), the best of each compared column in bold.
    void
    print_side_by_side(const StudyResults &study, std::ostream &out);

    /// convergence.csv: a row per method and level, errors, sizes and the
    /// seconds of every phase.
    std::string
    convergence_csv(const StudyResults &study);

    /// summary.json: the scene, every method's rates and levels, and the
    /// expectations @p checks with whether all passed.
    std::string
    summary_json(const StudyResults                              &study,
                 const std::vector<std::pair<std::string, bool>> &checks);

    /// locking.csv and its table: every method's finest-level errors
    /// against the Poisson ratios of Elasticity/Poisson ratio sweep.
    void
    write_locking_table(const StudyResults &study, std::ostream &out);

    /// error_vs_runtime.{csv,dat,png} (the plot when gnuplot was found at
    /// configure time and the equation has an exact solution).
    void
    write_error_vs_runtime_plot(const StudyResults &study, std::ostream &out);

    /// time_to_accuracy.csv and its table: per method, the first level
    /// whose L2 error is at most Output/Accuracy target, its seconds to the
    /// solution (error evaluation and output not counted) and the time
    /// interpolated log-log between it and the level before; the fastest
    /// method is marked.
    void
    write_time_to_accuracy(const StudyResults &study, std::ostream &out);
  } // namespace App
} // namespace meshblend

#endif
