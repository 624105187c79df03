#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/output_parameters.h>
#include <meshblend/io/parameters.h>

#include <climits>

namespace meshblend
{
  namespace App
  {
    void
    OutputParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const OutputParameters defaults;
      prm.enter_subsection("Output");
      declare(prm,
              "Directory",
              defaults.output_directory,
              Anything(),
              "Where summary.json, the CSV tables and the VTU files go (the "
              "command line's --output wins).");
      declare(prm,
              "VTU",
              IO::parameter_text(defaults.vtu),
              Bool(),
              "Write u_h, the error and the zones of every level, a PVD per "
              "method, and the particles of the finest level.");
      declare(prm,
              "Subdivisions",
              IO::parameter_text(defaults.subdivisions),
              Integer(1, 8),
              "Subdivisions of every cell in the VTU output.");
      declare(prm,
              "Probe points",
              "",
              List(List(Double(), 1, 3, ","), 0, UINT_MAX, ";"),
              "Points where u_h and grad u_h are written to probes.csv, e.g. "
              "'0.5, 0.5; 0.25, 0.75'.");
      declare(prm,
              "Probe file",
              defaults.probe_file,
              Anything(),
              "A text file of probe points (dim numbers a line), added to "
              "those above.");
      declare(prm,
              "Timing repeats",
              IO::parameter_text(defaults.timing_repeats),
              Integer(1, 15),
              "Runs of every level; the reported seconds are the medians.");
      declare(prm,
              "Error vs runtime plot",
              IO::parameter_text(defaults.error_vs_runtime),
              Bool(),
              "Write error_vs_runtime.csv and error_vs_runtime.png (L2 and H1 "
              "error against the wall time to the solution, gnuplot), and "
              "time_to_accuracy.csv.");
      declare(prm,
              "Accuracy target",
              IO::parameter_text(defaults.accuracy_target),
              Double(1e-300),
              "The L2 error of time_to_accuracy.csv: per method, the first "
              "level at or below it and its seconds to the solution (with "
              "Error vs runtime plot).");
      declare(prm,
              "CSV digits",
              IO::parameter_text(defaults.csv_digits),
              Integer(0, 17),
              "Significant digits of the numbers in convergence.csv: 0 for "
              "the table's own (8 for steady scenes, 10 for waves, as the "
              "stored references have them), 17 to write every double "
              "exactly (the MPI comparisons, where a value next to a "
              "rounding boundary would flip its last printed digit).");
      prm.leave_subsection();
    }



    void
    OutputParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Output");
      output_directory = prm.get("Directory");
      vtu              = prm.get_bool("VTU");
      subdivisions     = prm.get_integer("Subdivisions");
      probe_points.clear();
      for (const auto &point :
           dealii::Utilities::split_string_list(prm.get("Probe points"), ';'))
        {
          std::vector<double> p;
          for (const auto &c : dealii::Utilities::split_string_list(point))
            p.push_back(dealii::Utilities::string_to_double(c));
          probe_points.push_back(p);
        }
      probe_file       = prm.get("Probe file");
      timing_repeats   = prm.get_integer("Timing repeats");
      error_vs_runtime = prm.get_bool("Error vs runtime plot");
      accuracy_target  = prm.get_double("Accuracy target");
      csv_digits       = prm.get_integer("CSV digits");
      prm.leave_subsection();
    }
  } // namespace App
} // namespace meshblend
