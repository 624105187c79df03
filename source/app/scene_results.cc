#include <meshblend/app/postprocessors.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/app/steady_expectations.h>
#include <meshblend/app/steady_output.h>
#include <meshblend/io/atomic_file.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "steady_driver.h"

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      template <int dim>
      int
      SceneRunner<dim>::finish()
      {
        const StudyResults study{scene,
                                 dim,
                                 mesh.path(),
                                 output_directory,
                                 exact_solution() != nullptr,
                                 !equation->essential_ids().empty(),
                                 has_probe_stress(),
                                 records,
                                 probe_points.empty() ? "" : probe_header()};
        // The checks first (they print nothing), then the outputs the
        // scene names, summary.json last.
        const auto checks  = check_expectations(study);
        const auto outputs = make_steady_postprocessors(study);
        for (const auto &output : outputs)
          output.execute(study, out);
        IO::write_file_atomically(output_directory + "/summary.json",
                                  summary_json(study, checks));
        if (report)
          {
            report->checks = checks;
            for (const auto &record : records)
              {
                const auto   &r = record.levels.back().results;
                MethodOutcome o;
                o.method               = record.label;
                o.dofs                 = r.n_dofs;
                o.l2                   = r.l2;
                o.h1                   = r.h1;
                o.rate_l2              = record.rate_l2;
                o.rate_h1              = record.rate_h1;
                o.iterations           = r.solver.iterations;
                o.residual             = r.solver.residual;
                o.max_condition_number = r.max_condition_number;
                o.min_covering         = r.min_covering;
                for (const auto &lr : record.levels)
                  o.overshoot = std::max(o.overshoot, lr.results.overshoot);
                report->methods.push_back(o);
              }
          }

        const bool passed = print_expectations(checks, out);
        out << "\nwrote " << output_directory << "/summary.json"
            << files_written(outputs)
            << (scene.output.vtu ? ", VTU/PVD per method" : "") << '\n';
        return passed ? 0 : 1;
      }


      template int
      SceneRunner<1>::finish();
      template int
      SceneRunner<2>::finish();
      template int
      SceneRunner<3>::finish();
    } // namespace internal
  }   // namespace App
} // namespace meshblend
