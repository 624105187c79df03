#include <meshblend/physics/solve_results.h>

namespace meshblend
{
  namespace Physics
  {
    void
    record_seconds(const dealii::TimerOutput           &timer,
                   const std::map<std::string, double> &space_phases,
                   SolveResults                        &results)
    {
      results.seconds =
        timer.get_summary_data(dealii::TimerOutput::total_wall_time);
      double total = 0;
      for (const auto &phase : results.seconds)
        total += phase.second;
      results.seconds["total"]             = total;
      results.seconds["preconditioner"]    = results.solver.setup_seconds;
      results.seconds["solver iterations"] = results.solver.solve_seconds;
      for (const auto &[phase, seconds] : space_phases)
        results.seconds[phase] = seconds;
    }
  } // namespace Physics
} // namespace meshblend
