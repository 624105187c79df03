#include <meshblend/postprocess/oscillation.h>

#include <cmath>

namespace meshblend
{
  namespace Postprocess
  {
    double
    high_frequency_fraction(const std::vector<double> &u)
    {
      const unsigned int N   = u.size() - 1;
      double             all = 0, upper = 0;
      for (unsigned int m = 1; m < N; ++m)
        {
          double c = 0;
          for (unsigned int k = 1; k < N; ++k)
            c += u[k] * std::sin(M_PI * m * k / N);
          all += c * c;
          if (3 * m > 2 * N)
            upper += c * c;
        }
      return all > 0 ? upper / all : 0;
    }



    double
    total_variation(const std::vector<double> &u)
    {
      double tv = 0;
      for (unsigned int k = 1; k < u.size(); ++k)
        tv += std::abs(u[k] - u[k - 1]);
      return tv;
    }
  } // namespace Postprocess
} // namespace meshblend
