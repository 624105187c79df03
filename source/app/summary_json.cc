#include <meshblend/app/summary_json.h>
#include <meshblend/io/json.h>

#include <sstream>

namespace meshblend
{
  namespace App
  {
    std::string
    summary_json(const Scene                                     &scene,
                 const unsigned int                               dim,
                 const std::string                               &mesh,
                 const std::string                               &scene_fields,
                 const std::vector<std::string>                  &methods,
                 const std::vector<std::pair<std::string, bool>> &checks)
    {
      using IO::json_string;
      std::ostringstream j;
      j << "{\n  \"scene\": {\"title\": " << json_string(scene.title)
        << ", \"equation\": " << json_string(scene.equation)
        << ", \"dimension\": " << dim << ", \"mesh\": " << json_string(mesh)
        << ", \"levels\": " << scene.mesh.refinements
        << ", \"timing_repeats\": " << scene.output.timing_repeats
        << scene_fields << "},\n"
        << "  \"methods\": [";
      for (unsigned int m = 0; m < methods.size(); ++m)
        j << (m ? "," : "") << "\n    " << methods[m];
      j << "\n  ],\n  \"expectations\": [";
      bool passed = true;
      for (unsigned int c = 0; c < checks.size(); ++c)
        {
          j << (c ? "," : "")
            << "\n    {\"check\": " << json_string(checks[c].first)
            << ", \"passed\": " << (checks[c].second ? "true" : "false") << "}";
          passed = passed && checks[c].second;
        }
      j << "\n  ],\n  \"passed\": " << (passed ? "true" : "false") << "\n}\n";
      return j.str();
    }
  } // namespace App
} // namespace meshblend
