#ifndef meshblend_io_short_number_h
#define meshblend_io_short_number_h

#include <sstream>
#include <string>

namespace meshblend
{
  namespace IO
  {
    /// A number as a short label in tables, file names and messages
    /// ("0.4999", "1e+04"): the stream's default six significant digits.
    inline std::string
    short_number(const double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }
  } // namespace IO
} // namespace meshblend

#endif
