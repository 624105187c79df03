#ifndef meshblend_app_steady_expectations_h
#define meshblend_app_steady_expectations_h

#include <meshblend/app/study_results.h>

#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// Evaluates Expectations/* on a steady study: a line per check (what,
    /// the measured value) and whether it holds.
    std::vector<std::pair<std::string, bool>>
    check_expectations(const StudyResults &study);
  } // namespace App
} // namespace meshblend

#endif
