#include <deal.II/base/exceptions.h>

#include <meshblend/postprocess/convergence_rate.h>

#include <cmath>

namespace meshblend
{
  namespace Postprocess
  {
    double
    fitted_rate(const std::vector<double> &h,
                const std::vector<double> &error,
                const unsigned int         n_last)
    {
      AssertThrow(h.size() == error.size() && h.size() >= 2 && n_last >= 2,
                  dealii::ExcMessage("A convergence rate needs at least two "
                                     "levels with an h and an error each."));
      const std::size_t first = h.size() > n_last ? h.size() - n_last : 0;
      double            sx = 0, sy = 0, sxx = 0, sxy = 0;
      const double      n = h.size() - first;
      for (std::size_t i = first; i < h.size(); ++i)
        {
          const double x = std::log(h[i]), y = std::log(error[i]);
          sx += x;
          sy += y;
          sxx += x * x;
          sxy += x * y;
        }
      return (n * sxy - sx * sy) / (n * sxx - sx * sx);
    }
  } // namespace Postprocess
} // namespace meshblend
