#ifndef meshblend_app_scene_runner_h
#define meshblend_app_scene_runner_h

#include <meshblend/app/scene.h>

#include <ostream>
#include <string>

namespace meshblend
{
  namespace App
  {
    /// What the command line adds to a scene.
    struct RunOptions
    {
      /// Overrides Output/Directory when not empty.
      std::string output_directory;
    };

    /// The finest level of one method, for reports over many scenes.
    struct MethodOutcome
    {
      std::string   method;
      unsigned long dofs = 0;
      double        l2 = 0, h1 = 0, rate_l2 = 0, rate_h1 = 0;
      unsigned int  iterations = 0;
      double        residual = 0, max_condition_number = 0;
      unsigned int  min_covering = 0;
      double        overshoot    = 0;
    };

    /// What a scene run found: per method, and its expectations.
    struct SceneReport
    {
      std::vector<MethodOutcome>                methods;
      std::vector<std::pair<std::string, bool>> checks;
    };

    /**
     * Runs a scene: reads or generates the mesh, checks every input before
     * any work (mesh, boundary ids, expressions, probe points, output
     * directory), runs each method of Method/Compare on every level, prints
     * the convergence and side-by-side tables to @p out, writes
     * summary.json, convergence.csv, probes.csv and VTU/PVD files, and
     * checks the scene's expectations.
     *
     * Returns 0 when every expectation holds and 1 otherwise; throws (with
     * a message saying what to change) on bad input and failed solves, in
     * which case summary.json and the CSV tables of an earlier run are left
     * as they were.
     */
    int
    run_scene(const Scene      &scene,
              const RunOptions &options,
              std::ostream     &out,
              SceneReport      *report = nullptr);
  } // namespace App
} // namespace meshblend

#endif
