/*
 * The stability suite's report: runs the cases of a cases file (a shipped
 * scene each, with overrides and an expectation), and writes one table,
 * stability_report.csv and stability_report.md, with per case and method
 * the errors, fitted rates, solver iterations and residual, the largest
 * moment-matrix condition number, the fewest particles covering a
 * quadrature point, and pass/fail against the case's expectation.
 *
 *   stability_report [--cases FILE] [--case NAME] [--output DIR]
 *
 * Each line of the cases file reads
 *   name | scene.prm | Section/Entry=value; ... | expectation
 * where the scene is relative to the cases file, and the expectation is
 * "pass" (the scene's own Expectations hold), "error: TEXT" (the run must
 * stop with a message containing TEXT, e.g. a singular moment matrix),
 * "fails: TEXT" (the run completes and one of the scene's checks whose
 * wording contains TEXT fails, while no run stops: a method shown failing in
 * the way that is expected of it, e.g. an unstable integration), or
 * "same as: CASE scaled S" (scale invariance: the scene is CASE on a domain
 * scaled by S, and every method's relative errors, L2 / S^(d/2) and
 * H1 / S^(d/2 - 1) for a solution of unit amplitude, must equal CASE's to
 * 1e-8 relative; CASE is run first when it has not been).
 */
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/error_message.h>
#include <meshblend/io/progress.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#ifndef MESHBLEND_STABILITY_CASES
#  define MESHBLEND_STABILITY_CASES "examples/scenes/stability/cases.txt"
#endif

using namespace meshblend;

namespace
{
  struct Case
  {
    std::string              name, scene, expectation;
    std::vector<std::string> overrides;
  };

  std::vector<Case>
  read_cases(const std::string &filename)
  {
    std::ifstream in(filename);
    AssertThrow(in,
                dealii::ExcMessage("Cannot read the cases file '" + filename +
                                   "'."));
    const auto        slash = filename.rfind('/');
    const std::string directory =
      slash == std::string::npos ? "." : filename.substr(0, slash);
    std::vector<Case> cases;
    unsigned int      number = 0;
    for (std::string line; std::getline(in, line);)
      {
        ++number;
        if (line.find('#') == 0 || dealii::Utilities::trim(line).empty())
          continue;
        const auto fields = dealii::Utilities::split_string_list(line, '|');
        AssertThrow(fields.size() == 4,
                    dealii::ExcMessage(
                      filename + ", line " + std::to_string(number) +
                      ": expected 'name | scene | overrides | expectation'."));
        Case c{fields[0], directory + "/" + fields[1], fields[3], {}};
        for (const auto &o :
             dealii::Utilities::split_string_list(fields[2], ';'))
          c.overrides.push_back(o);
        AssertThrow(c.expectation == "pass" ||
                      c.expectation.rfind("error:", 0) == 0 ||
                      c.expectation.rfind("fails:", 0) == 0 ||
                      c.expectation.rfind("same as:", 0) == 0,
                    dealii::ExcMessage(filename + ", line " +
                                       std::to_string(number) +
                                       ": the expectation is 'pass', "
                                       "'error: TEXT', 'fails: TEXT' or "
                                       "'same as: CASE scaled S'."));
        cases.push_back(c);
      }
    return cases;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      std::string cases_file = MESHBLEND_STABILITY_CASES, only,
                  output     = "output/stability";
      for (int i = 1; i + 1 < argc; i += 2)
        {
          const std::string arg = argv[i];
          if (arg == "--cases")
            cases_file = argv[i + 1];
          else if (arg == "--case")
            only = argv[i + 1];
          else if (arg == "--output")
            output = argv[i + 1];
          else
            throw std::runtime_error("Unknown option " + arg +
                                     "; use --cases, --case, --output.");
        }
      IO::Progress::set_enabled(false);
      std::ostringstream csv, md;
      csv << "case,parameters,method,dofs,l2,h1,rate_l2,rate_h1,iterations,"
             "residual,"
             "max_condition_number,min_covering_particles,overshoot,"
             "expectation,"
             "result\n"
          << std::setprecision(6);
      md << "| case | parameters | method | DoFs | L2 | H1 | L2 rate | H1 rate "
            "| it. | cond(M) max | min cover | overshoot | expected | result "
            "|\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
         << std::setprecision(3);
      bool       all_passed = true, found = false;
      const auto cases = read_cases(cases_file);
      struct Outcome
      {
        App::SceneReport report;
        std::string      error, log;
        int              status    = 0;
        unsigned int     dimension = 2;
      };
      std::map<std::string, Outcome>                     outcomes;
      const std::function<const Outcome &(const Case &)> run =
        [&](const Case &c) -> const Outcome & {
        if (const auto it = outcomes.find(c.name); it != outcomes.end())
          return it->second;
        Outcome            o;
        std::ostringstream log;
        try
          {
            const auto      scene = App::read_scene(c.scene, c.overrides);
            App::RunOptions options;
            options.output_directory = output + "/" + c.name;
            o.dimension              = scene.dimension;
            o.status = App::run_scene(scene, options, log, &o.report);
          }
        catch (const std::exception &e)
          {
            o.error = IO::error_message(e);
          }
        o.log                   = log.str();
        return outcomes[c.name] = o;
      };
      for (const auto &c : cases)
        {
          if (!only.empty() && c.name != only)
            continue;
          found                     = true;
          const Outcome     &o      = run(c);
          const auto        &report = o.report;
          const std::string &error  = o.error;
          const int          status = o.status;
          bool               passed;
          std::string        comparison;
          if (c.expectation == "pass")
            passed = error.empty() && status == 0;
          else if (c.expectation.rfind("same as:", 0) == 0)
            {
              // "same as: CASE scaled S"
              std::istringstream words(c.expectation.substr(8));
              std::string        reference_name, scaled;
              double             scale = 0;
              words >> reference_name >> scaled >> scale;
              AssertThrow(scaled == "scaled" && scale > 0,
                          dealii::ExcMessage("Case " + c.name +
                                             ": expected 'same as: CASE "
                                             "scaled S', got '" +
                                             c.expectation + "'."));
              const Case *reference = nullptr;
              for (const auto &other : cases)
                if (other.name == reference_name)
                  reference = &other;
              AssertThrow(reference,
                          dealii::ExcMessage("Case " + c.name +
                                             ": no case named '" +
                                             reference_name + "'."));
              const Outcome &r = run(*reference);
              passed = error.empty() && status == 0 && r.error.empty() &&
                       r.report.methods.size() == report.methods.size();
              std::ostringstream differences;
              differences << std::setprecision(2);
              const double d = o.dimension;
              for (unsigned int m = 0; passed && m < report.methods.size(); ++m)
                {
                  const auto  &a = report.methods[m];
                  const auto  &b = r.report.methods[m];
                  const double l2 =
                    std::abs(a.l2 / std::pow(scale, d / 2) / b.l2 - 1);
                  const double h1 =
                    std::abs(a.h1 / std::pow(scale, d / 2 - 1) / b.h1 - 1);
                  differences << ' ' << a.method << " L2 " << l2 << " H1 "
                              << h1;
                  passed = passed && l2 <= 1e-8 && h1 <= 1e-8;
                }
              comparison = "relative differences to " + reference_name + ":" +
                           differences.str();
            }
          else if (c.expectation.rfind("fails:", 0) == 0)
            {
              const std::string text =
                dealii::Utilities::trim(c.expectation.substr(6));
              passed             = error.empty() && status != 0;
              bool found_failure = false;
              for (const auto &[what, ok] : report.checks)
                found_failure = found_failure ||
                                (!ok && what.find(text) != std::string::npos);
              passed = passed && found_failure;
            }
          else
            {
              const std::string text =
                dealii::Utilities::trim(c.expectation.substr(6));
              passed = !error.empty() && error.find(text) != std::string::npos;
            }
          all_passed = all_passed && passed;
          const std::string result =
            std::string(passed ? "PASS" : "FAIL") +
            (error.empty() ? "" : " (stopped with a message)");
          std::cout << result << "  " << c.name
                    << (comparison.empty() ? "" : "  (" + comparison + ")")
                    << '\n';
          if (!passed)
            std::cout << o.log << (error.empty() ? "" : error + "\n");
          for (const auto &[what, ok] : report.checks)
            if (!ok)
              std::cout << "  FAIL " << what << '\n';
          // The case's overrides, as the table's parameters column.
          std::string parameters;
          for (const auto &o : c.overrides)
            parameters += (parameters.empty() ? "" : "; ") + o;
          const std::string csv_parameters = "\"" + parameters + "\"";
          if (report.methods.empty())
            {
              csv << c.name << ",,,,,,,,,,,," << c.expectation << ',' << result
                  << '\n';
              md << "| " << c.name << " | - | | | | | | | | | | "
                 << c.expectation << " | " << result << " |\n";
            }
          for (const auto &m : report.methods)
            {
              csv << c.name << ',' << csv_parameters << ',' << m.method << ','
                  << m.dofs << ',' << m.l2 << ',' << m.h1 << ',' << m.rate_l2
                  << ',' << m.rate_h1 << ',' << m.iterations << ','
                  << m.residual << ',' << m.max_condition_number << ','
                  << m.min_covering << ',' << m.overshoot << ','
                  << c.expectation << ',' << result << '\n';
              md << "| " << c.name << " | " << parameters << " | " << m.method
                 << " | " << m.dofs << " | " << std::scientific << m.l2 << " | "
                 << m.h1 << " | " << std::fixed << std::setprecision(2)
                 << m.rate_l2 << " | " << m.rate_h1 << " | " << m.iterations
                 << " | " << std::scientific << std::setprecision(1)
                 << m.max_condition_number << " | " << m.min_covering << " | "
                 << m.overshoot << " | " << c.expectation << " | " << result
                 << " |\n"
                 << std::defaultfloat << std::setprecision(3);
            }
        }
      AssertThrow(found,
                  dealii::ExcMessage("No case named '" + only + "' in " +
                                     cases_file + "."));
      const std::string suffix = only.empty() ? "" : "_" + only;
      IO::write_file_atomically(output + "/stability_report" + suffix + ".csv",
                                csv.str());
      IO::write_file_atomically(output + "/stability_report" + suffix + ".md",
                                md.str());
      std::cout << "\n" << md.str();
      return all_passed ? 0 : 1;
    }
  catch (const std::exception &e)
    {
      std::cerr << "stability_report: error: " << IO::error_message(e) << '\n';
      return 2;
    }
}
