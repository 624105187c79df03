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


    double
    mean_cell_size(const unsigned int n_cells, const unsigned int dim)
    {
      AssertThrow(n_cells > 0 && dim > 0,
                  dealii::ExcMessage("A mean cell size needs cells."));
      return std::pow(static_cast<double>(n_cells), -1.0 / dim);
    }
  } // namespace Postprocess
} // namespace meshblend
