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
      // operator<< pads the exponent to two digits (1e-06); parameter
      // files write 1e-6. Drops the exponent's leading zeros, keeping one.
      std::string text = s.str();
      const auto  e    = text.find('e');
      if (e != std::string::npos)
        {
          const auto digits = e + 2; // after the exponent's sign
          while (digits + 1 < text.size() && text[digits] == '0')
            text.erase(digits, 1);
        }
      return text;
    }



    std::string
    parameter_text(const unsigned int value)
    {
      return std::to_string(value);
    }



    std::string
    parameter_text(const bool value)
    {
      return value ? "true" : "false";
    }



    namespace
    {
      /// The items of @p values as @p text writes them, separated by ", ".
      template <typename Container, typename Text>
      std::string
      joined(const Container &values, const Text &text)
      {
        std::string list;
        for (const auto &v : values)
          list += (list.empty() ? "" : ", ") + text(v);
        return list;
      }
    } // namespace



    std::string
    parameter_text(const std::vector<double> &values)
    {
      return joined(values, [](const double v) { return parameter_text(v); });
    }



    std::string
    parameter_text(const std::vector<unsigned int> &values)
    {
      return joined(values,
                    [](const unsigned int v) { return parameter_text(v); });
    }



    std::string
    parameter_text(const std::set<unsigned int> &ids)
    {
      return joined(ids,
                    [](const unsigned int id) { return parameter_text(id); });
    }



    std::string
    parameter_text(const std::map<unsigned int, double> &values)
    {
      return joined(values, [](const std::pair<const unsigned int, double> &v) {
        return parameter_text(v.first) + ":" + parameter_text(v.second);
      });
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
