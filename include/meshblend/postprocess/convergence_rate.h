#ifndef meshblend_postprocess_convergence_rate_h
#define meshblend_postprocess_convergence_rate_h

#include <vector>

namespace meshblend
{
  namespace Postprocess
  {
    /**
     * The least-squares slope of log(error) against log(h) over the last
     * @p n_last levels (the finest ones), the rate that verification tests
     * assert on: fitting several levels is less noisy than one ratio.
     */
    double
    fitted_rate(const std::vector<double> &h,
                const std::vector<double> &error,
                unsigned int               n_last = 3);
  } // namespace Postprocess
} // namespace meshblend

#endif
