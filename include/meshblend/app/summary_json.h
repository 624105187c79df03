#ifndef meshblend_app_summary_json_h
#define meshblend_app_summary_json_h

#include <meshblend/app/scene.h>

#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /**
     * The one schema of summary.json, for steady and wave runs alike, so
     * that a script reads every scene's results with the same keys:
     *
     *   {"scene": {"title", "equation", "dimension", "mesh", "levels",
     *              "timing_repeats", ...the equation's own scene facts},
     *    "methods": [{"method", "base", "degree", "dim", "rates": {...},
     *                 "levels": [{"level", "max_cell_diameter",
     *                             "dofs": {"total", ...},
     *                             "errors": {"L2", ...}, "seconds": {...},
     *                             ...}], ...}],
     *    "expectations": [{"check", "passed"}],
     *    "passed": true when every expectation passed}
     *
     * @p scene_fields are extra members of "scene" (as JSON text, after a
     * comma), @p methods the method objects, each a JSON object.
     */
    std::string
    summary_json(const Scene                                     &scene,
                 unsigned int                                     dim,
                 const std::string                               &mesh,
                 const std::string                               &scene_fields,
                 const std::vector<std::string>                  &methods,
                 const std::vector<std::pair<std::string, bool>> &checks);
  } // namespace App
} // namespace meshblend

#endif
