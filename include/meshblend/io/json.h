#ifndef meshblend_io_json_h
#define meshblend_io_json_h

#include <string>

namespace meshblend
{
  namespace IO
  {
    /// A JSON number, 10 significant digits (null for inf and NaN, which
    /// JSON lacks).
    std::string
    json_number(double x);

    /// A quoted JSON string with quotes, backslashes and newlines escaped.
    std::string
    json_string(const std::string &text);
  } // namespace IO
} // namespace meshblend

#endif
