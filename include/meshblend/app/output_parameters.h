#ifndef meshblend_app_output_parameters_h
#define meshblend_app_output_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// Output/*: where results go and which files are written.
    struct OutputParameters
    {
      std::string  output_directory = "output";
      bool         vtu              = true;
      unsigned int subdivisions     = 2;
      /// No initialiser: Output/Probe points' default ("") is declared as
      /// text.
      std::vector<std::vector<double>> probe_points;
      std::string                      probe_file;
      unsigned int                     timing_repeats   = 1;
      bool                             error_vs_runtime = false;
      /// The L2 error at which the time-to-accuracy table compares methods.
      double accuracy_target = 1e-6;
      /// Significant digits in convergence.csv; 0: the table's own.
      unsigned int csv_digits = 0;

      /// The digits of a table whose own are @p own.
      unsigned int
      digits(const unsigned int own) const
      {
        return csv_digits > 0 ? csv_digits : own;
      }

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace App
} // namespace meshblend

#endif
