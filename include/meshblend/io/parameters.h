#ifndef meshblend_io_parameters_h
#define meshblend_io_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace IO
  {
    /// Declares an entry whose documentation ends with its allowed values,
    /// so that --print-parameters shows the range next to every entry.
    void
    declare(dealii::ParameterHandler            &prm,
            const std::string                   &name,
            const std::string                   &default_value,
            const dealii::Patterns::PatternBase &pattern,
            const std::string                   &documentation);

    /// A default value as an entry's text ("0.0001", "100", "1e-6"), so
    /// that a struct's member initialiser is the only default: declare an
    /// entry with parameter_text(defaults.member) of a default-constructed
    /// struct. Doubles as operator<< writes them, the exponent unpadded.
    std::string
    parameter_text(double value);

    /// "3", for Integer entries.
    std::string
    parameter_text(unsigned int value);

    /// "true" or "false", for Bool entries.
    std::string
    parameter_text(bool value);

    /// A string is its own text; without this overload a literal would
    /// convert to bool.
    std::string
    parameter_text(const char *value) = delete;

    /// "0, 1.5, 2", the text doubles() reads.
    std::string
    parameter_text(const std::vector<double> &values);

    /// "4, 4, 4", for a list of Integer entries.
    std::string
    parameter_text(const std::vector<unsigned int> &values);

    /// "1, 5", the text id_set() reads.
    std::string
    parameter_text(const std::set<unsigned int> &ids);

    /// "1:0.5, 2:10000", the text id_map() reads.
    std::string
    parameter_text(const std::map<unsigned int, double> &values);

    /// "1, 5" as a set of ids.
    std::set<unsigned int>
    id_set(const std::string &text);

    /// "1:0.5, 2:1e4" as a map from id to value.
    std::map<unsigned int, double>
    id_map(const std::string &text);

    /// "0, 1.5, 2" as numbers.
    std::vector<double>
    doubles(const std::string &text);
  } // namespace IO
} // namespace meshblend

#endif
