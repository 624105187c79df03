#include <deal.II/base/utilities.h>

#include <meshblend/io/parameters.h>

#include <sstream>

namespace meshblend
{
  namespace IO
  {
    void
    declare(dealii::ParameterHandler            &prm,
            const std::string                   &name,
            const std::string                   &default_value,
            const dealii::Patterns::PatternBase &pattern,
            const std::string                   &documentation)
    {
      prm.declare_entry(name,
                        default_value,
                        pattern,
                        documentation + " Allowed: " + pattern.description());
    }



    std::string
    parameter_text(const double value)
    {
      std::ostringstream s;
      s << value;
      return s.str();
    }



    std::set<unsigned int>
    id_set(const std::string &text)
    {
      std::set<unsigned int> ids;
      for (const auto &item : dealii::Utilities::split_string_list(text))
        ids.insert(dealii::Utilities::string_to_int(item));
      return ids;
    }



    std::map<unsigned int, double>
    id_map(const std::string &text)
    {
      std::map<unsigned int, double> values;
      for (const auto &item : dealii::Utilities::split_string_list(text))
        {
          const auto kv = dealii::Utilities::split_string_list(item, ':');
          values[dealii::Utilities::string_to_int(kv[0])] =
            dealii::Utilities::string_to_double(kv[1]);
        }
      return values;
    }



    std::vector<double>
    doubles(const std::string &text)
    {
      std::vector<double> values;
      for (const auto &v : dealii::Utilities::split_string_list(text))
        values.push_back(dealii::Utilities::string_to_double(v));
      return values;
    }
  } // namespace IO
} // namespace meshblend
