#include <meshblend/physics/solve_results.h>

#include <limits>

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



    void
    record_space_quality(const double       condition_number,
                         const unsigned int covering,
                         const MPI_Comm     communicator,
                         SolveResults      &results)
    {
      constexpr unsigned int none = std::numeric_limits<unsigned int>::max();
      results.max_condition_number =
        dealii::Utilities::MPI::max(condition_number, communicator);
      results.min_covering =
        dealii::Utilities::MPI::min(covering > 0 ? covering : none,
                                    communicator);
      if (results.min_covering == none)
        results.min_covering = 0;
    }
  } // namespace Physics
} // namespace meshblend
