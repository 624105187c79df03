#include <deal.II/base/convergence_table.h>

#include <meshblend/app/steady_output.h>
#include <meshblend/app/summary_json.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/io/short_number.h>
#include <meshblend/postprocess/convergence_rate.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#ifndef MESHBLEND_GNUPLOT
#  define MESHBLEND_GNUPLOT ""
#endif

namespace meshblend
{
  namespace App
  {
    namespace
    {
      using IO::json_number;
      using IO::json_string;

      using IO::short_number;

      /// The seconds of @p phase on a level, 0 where it did not run.
      double
      phase_seconds(const LevelRecord &lr, const std::string &phase)
      {
        const auto it = lr.seconds.find(phase);
        return it == lr.seconds.end() ? 0. : it->second;
      }

      std::string
      ranks_json(const Physics::SolveResults &r)
      {
        if (r.owned_dofs_per_rank.empty())
          return "null";
        std::ostringstream j;
        const auto         list = [&j](const auto &values) {
          j << '[';
          for (unsigned int k = 0; k < values.size(); ++k)
            j << (k ? ", " : "") << values[k];
          j << ']';
        };
        j << "{\"mesh\": \"" << (r.distributed_mesh ? "distributed" : "shared")
          << "\", \"owned_dofs\": ";
        list(r.owned_dofs_per_rank);
        j << ", \"ghost_dofs\": ";
        list(r.ghost_dofs_per_rank);
        if (!r.cost_per_rank.empty())
          {
            j << ", \"cell_cost\": ";
            list(r.cost_per_rank);
          }
        j << '}';
        return j.str();
      }
    } // namespace



    void
    print_convergence_tables(const StudyResults &study, std::ostream &out)
    {
      for (const auto &record : study.records)
        {
          dealii::ConvergenceTable table;
          for (const auto &lr : record.levels)
            {
              const auto &r = lr.results;
              table.add_value("cells", r.n_cells);
              table.add_value("dofs", r.n_dofs);
              table.add_value("h", r.h);
              if (study.has_exact)
                {
                  table.add_value("L2", r.l2);
                  table.add_value("H1", r.h1);
                }
              if (study.has_essential)
                table.add_value("boundary max", r.boundary_max);
              if (study.has_probe_stress)
                table.add_value("probe stress", lr.probe_stress_error);
              table.add_value("iterations", r.solver.iterations);
              table.add_value("solution s", lr.seconds.at("to solution"));
              table.add_value("errors s", phase_seconds(lr, "errors"));
            }
          table.set_scientific("h", true);
          table.set_precision("h", 3);
          table.set_precision("solution s", 3);
          table.set_precision("errors s", 3);
          for (const char *column : {"L2", "H1", "boundary max"})
            if ((study.has_exact || std::string(column) == "boundary max") &&
                !(std::string(column) == "boundary max" &&
                  !study.has_essential))
              {
                table.set_scientific(column, true);
                table.set_precision(column, 3);
              }
          if (study.has_probe_stress)
            {
              table.set_scientific("probe stress", true);
              table.set_precision("probe stress", 3);
            }
          if (study.has_exact && record.levels.size() > 1)
            for (const char *column : {"L2", "H1"})
              table.evaluate_convergence_rates(
                column,
                "cells",
                dealii::ConvergenceTable::reduction_rate_log2,
                study.dim);
          out << "\n" << record.label << ", " << study.dim << "D\n";
          table.write_text(out, dealii::TableHandler::org_mode_table);
        }
      print_side_by_side(study, out);
    }



    void
    print_side_by_side(const StudyResults &study, std::ostream &out)
    {
      // The best value of each compared column in bold (with two methods or
      // more): the lowest errors and the shortest time to the solution.
      const auto &records = study.records;
      const auto  finest  = [&records](const unsigned int m) -> const auto &
      {
        return records[m].levels.back();
      };
      using Column = std::function<double(const LevelRecord &)>;
      const std::vector<Column> columns{
        [](const LevelRecord &lr) { return lr.results.l2; },
        [](const LevelRecord &lr) { return lr.results.h1; },
        [](const LevelRecord &lr) { return lr.results.boundary_max; },
        [](const LevelRecord &lr) { return phase_seconds(lr, "to solution"); }};
      std::vector<double> best(columns.size(),
                               std::numeric_limits<double>::infinity());
      for (unsigned int m = 0; m < records.size(); ++m)
        for (unsigned int c = 0; c < columns.size(); ++c)
          if (std::isfinite(columns[c](finest(m))))
            best[c] = std::min(best[c], columns[c](finest(m)));
      const auto cell = [&](const unsigned int m, const unsigned int c) {
        const double       x = columns[c](finest(m));
        std::ostringstream text;
        text << std::scientific << std::setprecision(3);
        if (c == 3)
          text << std::fixed;
        text << x;
        return records.size() > 1 && x == best[c] ? "**" + text.str() + "**"
                                                  : text.str();
      };
      out << "\nside by side, finest level (best of each compared column in "
             "bold)\n"
          << "| method | DoFs | L2 | H1 | boundary max | L2 rate | H1 rate "
             "| assembly s | solve s | to solution s | errors s |\n"
          << "|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (unsigned int m = 0; m < records.size(); ++m)
        {
          const auto &lr = finest(m);
          out << "| " << records[m].label << " | " << lr.results.n_dofs << " | "
              << cell(m, 0) << " | " << cell(m, 1) << " | " << cell(m, 2)
              << " | " << std::fixed << std::setprecision(2)
              << records[m].rate_l2 << " | " << records[m].rate_h1 << " | "
              << std::setprecision(3) << phase_seconds(lr, "assembly") << " | "
              << phase_seconds(lr, "solve") << " | " << cell(m, 3) << " | "
              << phase_seconds(lr, "errors") << " |\n"
              << std::defaultfloat;
        }
    }



    std::string
    convergence_csv(const StudyResults &study)
    {
      std::ostringstream csv;
      csv << "method,base,degree,level,cells,dofs,fe_dofs,particles,h,l2,h1,"
             "energy,boundary_max,solver,iterations,residual,peak_memory_mb,"
             "bytes_per_dof,probe_stress_error,solution_l2,solution_h1";
      for (const auto &phase : phase_columns)
        {
          std::string name = phase;
          std::replace(name.begin(), name.end(), ' ', '_');
          csv << ",seconds_" << name;
        }
      csv << '\n' << std::setprecision(study.scene.output.digits(8));
      for (const auto &record : study.records)
        for (const auto &lr : record.levels)
          {
            const auto &r = lr.results;
            csv << record.label << ',' << record.choice.name << ','
                << record.choice.degree << ',' << lr.level << ',' << r.n_cells
                << ',' << r.n_dofs << ',' << lr.fe_dofs << ','
                << lr.particle_dofs << ',' << r.h << ',' << r.l2 << ',' << r.h1
                << ',' << r.energy << ',' << r.boundary_max << ','
                << r.solver.solver << ',' << r.solver.iterations << ','
                << r.solver.residual << ',' << lr.peak_memory_mb << ','
                << lr.peak_memory_mb * 1048576. / std::max<double>(1, r.n_dofs)
                << ',' << lr.probe_stress_error << ',' << r.solution_l2 << ','
                << r.solution_h1;
            for (const auto &phase : phase_columns)
              csv << ',' << phase_seconds(lr, phase);
            csv << '\n';
          }
      return csv.str();
    }



    std::string
    summary_json(const StudyResults                              &study,
                 const std::vector<std::pair<std::string, bool>> &checks)
    {
      const auto errors = [&study](const double x) {
        return study.has_exact ? json_number(x) : std::string("null");
      };
      // Where the error lives: the L2 and H1 errors over the cells of
      // each zone (their squares add up to the totals).
      const auto zone_errors_json = [&](const Physics::SolveResults &r) {
        if (!study.has_exact)
          return std::string("null");
        std::ostringstream z;
        const char        *names[3] = {"fe", "transition", "meshfree"};
        z << '{';
        for (unsigned int k = 0; k < 3; ++k)
          z << (k ? ", " : "") << json_string(names[k])
            << ": {\"L2\": " << json_number(r.l2_by_zone[k])
            << ", \"H1\": " << json_number(r.h1_by_zone[k]) << '}';
        z << '}';
        return z.str();
      };
      std::vector<std::string> methods;
      for (unsigned int m = 0; m < study.records.size(); ++m)
        {
          const auto        &record = study.records[m];
          std::ostringstream j;
          j << "{\"method\": " << json_string(record.label)
            << ", \"base\": " << json_string(record.choice.name)
            << ", \"degree\": " << record.choice.degree
            << ", \"dim\": " << study.dim << ",\n     \"rates\": {\"L2\": "
            << (record.levels.size() > 1 ? errors(record.rate_l2) : "null")
            << ", \"H1\": "
            << (record.levels.size() > 1 ? errors(record.rate_h1) : "null")
            << ", \"energy\": "
            << (record.levels.size() > 1 ? errors(record.rate_energy) : "null")
            << "},\n     \"levels\": [";
          for (unsigned int l = 0; l < record.levels.size(); ++l)
            {
              const auto &lr = record.levels[l];
              const auto &r  = lr.results;
              j << (l ? "," : "") << "\n      {\"level\": " << lr.level
                << ", \"cells\": " << r.n_cells
                << ", \"max_cell_diameter\": " << json_number(r.h)
                << ", \"mean_cell_size\": "
                << json_number(
                     Postprocess::mean_cell_size(r.n_cells, study.dim))
                << ",\n       \"dofs\": {\"fe\": " << lr.fe_dofs
                << ", \"particles\": " << lr.particle_dofs
                << ", \"multipliers\": " << r.n_multipliers
                << ", \"total\": " << r.n_dofs << "},\n       \"zones\": "
                << "{\"fe\": " << lr.zones[0]
                << ", \"transition\": " << lr.zones[1]
                << ", \"meshfree\": " << lr.zones[2]
                << "},\n       \"errors\": {\"L2\": " << errors(r.l2)
                << ", \"H1\": " << errors(r.h1)
                << ", \"energy\": " << errors(r.energy)
                << ", \"dirichlet_boundary_max\": "
                << (!study.has_essential ? std::string("null")
                                         : json_number(r.boundary_max))
                << ", \"overshoot\": " << errors(r.overshoot)
                << "},\n       \"errors_by_zone\": " << zone_errors_json(r)
                << ",\n       \"solver\": {\"name\": "
                << json_string(r.solver.solver)
                << ", \"iterations\": " << r.solver.iterations
                << ", \"residual\": " << json_number(r.solver.residual)
                << ", \"condition_estimate\": "
                << json_number(r.solver.condition_estimate)
                << ", \"checkerboard_quotient\": "
                << json_number(r.solver.checkerboard_quotient)
                << ", \"stored_entries\": " << r.solver.stored_entries
                << ", \"solves\": " << r.solver.solves
                << ", \"outer_change\": " << json_number(r.solver.outer_change)
                << "},\n       \"max_condition_number\": "
                << json_number(r.max_condition_number)
                << ",\n       \"min_covering_particles\": " << r.min_covering
                << ",\n       \"ranks\": " << ranks_json(r)
                << ",\n       \"peak_memory_mb\": "
                << json_number(lr.peak_memory_mb)
                << ",\n       \"probe_stress_error\": "
                << json_number(lr.probe_stress_error)
                << ",\n       \"seconds\": {";
              bool first = true;
              for (const auto &[phase, seconds] : lr.seconds)
                {
                  j << (first ? "" : ", ") << json_string(phase) << ": "
                    << json_number(seconds);
                  first = false;
                }
              j << "}}";
            }
          j << "]}";
          methods.push_back(j.str());
        }
      return App::summary_json(study.scene,
                               study.dim,
                               study.mesh_path.empty()
                                 ? study.scene.mesh.generator
                                 : study.mesh_path,
                               "",
                               methods,
                               checks);
    }



    void
    write_locking_table(const StudyResults &study, std::ostream &out)
    {
      // Per method (in Compare order), the finest-level errors at each nu,
      // and their growth over the first nu of the sweep.
      std::ostringstream csv;
      csv << "method,nu,dofs,l2,h1,energy,l2_growth,h1_growth,"
             "max_condition_number,solver,iterations,residual\n"
          << std::setprecision(8);
      out << "\nlocking: finest-level errors against nu (growth over nu = "
          << study.scene.elasticity.poisson_sweep.front() << ")\n"
          << "| method | nu | L2 | H1 | L2 growth | H1 growth | residual |\n"
          << "|---|---|---|---|---|---|---|\n";
      const unsigned int n_methods = study.scene.method.methods.size();
      for (unsigned int m = 0; m < n_methods; ++m)
        for (unsigned int k = m; k < study.records.size(); k += n_methods)
          {
            const auto  &first = study.records[m].levels.back().results;
            const auto  &r     = study.records[k].levels.back().results;
            const double g2 = r.l2 / first.l2, g1 = r.h1 / first.h1;
            csv << study.records[m].label.substr(
                     0, study.records[m].label.rfind("-nu"))
                << ',' << study.records[k].nu << ',' << r.n_dofs << ',' << r.l2
                << ',' << r.h1 << ',' << r.energy << ',' << g2 << ',' << g1
                << ',' << r.max_condition_number << ',' << r.solver.solver
                << ',' << r.solver.iterations << ',' << r.solver.residual
                << '\n';
            std::string base = study.records[m].label;
            base             = base.substr(0, base.rfind("-nu"));
            out << "| " << base << " | " << short_number(study.records[k].nu)
                << " | " << std::setprecision(3) << std::scientific << r.l2
                << " | " << r.h1 << " | " << std::fixed << std::setprecision(2)
                << g2 << " | " << g1 << " | " << std::scientific
                << std::setprecision(1) << r.solver.residual << " |\n"
                << std::defaultfloat;
          }
      IO::write_file_atomically(study.output_directory + "/locking.csv",
                                csv.str());
    }



    void
    write_error_vs_runtime_plot(const StudyResults &study, std::ostream &out)
    {
      IO::write_file_atomically(study.output_directory +
                                  "/error_vs_runtime.csv",
                                convergence_csv(study));
      const std::string gnuplot = MESHBLEND_GNUPLOT;
      if (gnuplot.empty() || !study.has_exact)
        {
          out << "note: no error_vs_runtime.png (gnuplot not found at "
                 "configure time or no exact solution).\n";
          return;
        }
      // One data block per method, for gnuplot's 'index'.
      std::ostringstream blocks;
      for (const auto &record : study.records)
        {
          blocks << "# " << record.label << '\n';
          for (const auto &lr : record.levels)
            blocks << lr.seconds.at("to solution") << ' ' << lr.results.l2
                   << ' ' << lr.results.h1 << ' ' << lr.results.n_dofs << '\n';
          blocks << "\n\n";
        }
      IO::write_file_atomically(study.output_directory +
                                  "/error_vs_runtime.dat",
                                blocks.str());
      std::ostringstream script;
      script << "set terminal png size 1200,500\n"
             << "set output 'error_vs_runtime.png.tmp'\n"
             << "set multiplot layout 1,2 title '" << study.scene.title << "'\n"
             << "set logscale xy\nset grid\nset key top right\n"
             << "set xlabel 'wall time to the solution [s]'\n"
             << "set format y '%.0e'\n";
      for (const char *norm : {"L2", "H1"})
        {
          script << "set ylabel '" << norm << " error'\nplot ";
          for (unsigned int m = 0; m < study.records.size(); ++m)
            script << (m ? ", " : "") << "'error_vs_runtime.dat' index " << m
                   << " using 1:" << (norm[0] == 'L' ? 2 : 3)
                   << " with linespoints lw 2 title '" << study.records[m].label
                   << "'";
          script << '\n';
        }
      script << "unset multiplot\n";
      IO::run_gnuplot(gnuplot,
                      study.output_directory,
                      "error_vs_runtime",
                      script.str());
    }



    void
    write_time_to_accuracy(const StudyResults &study, std::ostream &out)
    {
      if (!study.has_exact)
        return;
      const double target = study.scene.output.accuracy_target;
      // Per method: the first level at or below the target, its seconds to
      // the solution and, with a level before it, the time at which the
      // log-log line through both reaches the target.
      struct Reached
      {
        const LevelRecord *level   = nullptr;
        double             seconds = 0, interpolated = 0;
      };
      std::vector<Reached> reached(study.records.size());
      int                  fastest = -1;
      for (unsigned int m = 0; m < study.records.size(); ++m)
        {
          const auto &levels = study.records[m].levels;
          for (unsigned int l = 0; l < levels.size(); ++l)
            if (levels[l].results.l2 <= target)
              {
                auto &r        = reached[m];
                r.level        = &levels[l];
                r.seconds      = phase_seconds(levels[l], "to solution");
                r.interpolated = r.seconds;
                if (l > 0 && levels[l - 1].results.l2 > target)
                  {
                    const double t0 =
                      phase_seconds(levels[l - 1], "to solution");
                    const double e0 = levels[l - 1].results.l2;
                    const double e1 = levels[l].results.l2;
                    if (t0 > 0 && r.seconds > 0)
                      r.interpolated =
                        std::exp(std::log(t0) + std::log(target / e0) /
                                                  std::log(e1 / e0) *
                                                  std::log(r.seconds / t0));
                  }
                if (fastest < 0 ||
                    r.interpolated < reached[fastest].interpolated)
                  fastest = m;
                break;
              }
        }
      std::ostringstream csv;
      csv << "method,base,degree,target,level,dofs,l2,seconds_to_solution,"
             "seconds_interpolated,fastest\n"
          << std::setprecision(8);
      out << "\ntime to L2 <= " << target
          << " (seconds to the solution, without error evaluation and "
             "output)\n"
          << "| method | level | DoFs | L2 | to solution s | interpolated s "
             "|\n|---|---|---|---|---|---|\n";
      for (unsigned int m = 0; m < study.records.size(); ++m)
        {
          const auto &record = study.records[m];
          const auto &r      = reached[m];
          const bool  best   = static_cast<int>(m) == fastest;
          if (!r.level)
            {
              out << "| " << record.label << " | not reached (finest L2 "
                  << std::scientific << std::setprecision(3)
                  << record.levels.back().results.l2 << ") | | | | |\n"
                  << std::defaultfloat;
              csv << record.label << ',' << record.choice.name << ','
                  << record.choice.degree << ',' << target << ",,,,,,0\n";
              continue;
            }
          out << "| " << (best ? "**" + record.label + "**" : record.label)
              << " | " << r.level->level << " | " << r.level->results.n_dofs
              << " | " << std::scientific << std::setprecision(3)
              << r.level->results.l2 << " | " << std::fixed
              << std::setprecision(3) << r.seconds << " | " << r.interpolated
              << " |\n"
              << std::defaultfloat;
          csv << record.label << ',' << record.choice.name << ','
              << record.choice.degree << ',' << target << ',' << r.level->level
              << ',' << r.level->results.n_dofs << ',' << r.level->results.l2
              << ',' << r.seconds << ',' << r.interpolated << ','
              << (best ? 1 : 0) << '\n';
        }
      if (fastest >= 0)
        out << "(fastest in bold)\n";
      IO::write_file_atomically(study.output_directory +
                                  "/time_to_accuracy.csv",
                                csv.str());
    }
  } // namespace App
} // namespace meshblend
