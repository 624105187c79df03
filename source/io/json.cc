#include <meshblend/io/json.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace meshblend
{
  namespace IO
  {
    std::string
    json_number(const double x)
    {
      if (!std::isfinite(x))
        return "null";
      std::ostringstream s;
      s << std::setprecision(10) << x;
      return s.str();
    }



    std::string
    json_string(const std::string &text)
    {
      std::string s = "\"";
      for (const char c : text)
        if (c == '"' || c == '\\')
          s += std::string("\\") + c;
        else if (c == '\n')
          s += "\\n";
        else
          s += c;
      return s + "\"";
    }
  } // namespace IO
} // namespace meshblend
