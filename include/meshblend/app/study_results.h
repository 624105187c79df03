#ifndef meshblend_app_study_results_h
#define meshblend_app_study_results_h

#include <meshblend/app/scene.h>
#include <meshblend/physics/solve_results.h>

#include <array>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// The phases every table reports, in this order.
    inline const std::vector<std::string> phase_columns{"mesh",
                                                        "space",
                                                        "setup",
                                                        "search",
                                                        "shape functions",
                                                        "vci",
                                                        "assembly",
                                                        "preconditioner",
                                                        "solver iterations",
                                                        "solve",
                                                        "to solution",
                                                        "errors",
                                                        "output",
                                                        "total"};

    /// One method on one level.
    struct LevelRecord
    {
      unsigned int                  level = 0;
      Physics::SolveResults         results;
      unsigned long                 fe_dofs = 0, particle_dofs = 0;
      std::array<unsigned int, 3>   zones{{0, 0, 0}};
      std::map<std::string, double> seconds; ///< medians over repeats
      /// Peak resident memory of the process after this level [MiB].
      double peak_memory_mb = 0;
      /// Elasticity with an exact solution and probe points: the largest
      /// |sigma_h - sigma(u)| over the probes and stress components.
      double probe_stress_error = std::numeric_limits<double>::quiet_NaN();
    };

    struct MethodRecord
    {
      MethodChoice             choice;
      std::string              label;
      std::vector<LevelRecord> levels;
      double                   rate_l2 = 0, rate_h1 = 0, rate_energy = 0;
      /// Fitted rate of LevelRecord::probe_stress_error (NaN without it).
      double rate_probe_stress = std::numeric_limits<double>::quiet_NaN();
      /// The Poisson ratio of this run (elasticity).
      double nu = 0;
      /// probes.csv rows of the finest level, and |u_h - u| there
      std::vector<std::vector<double>> probes;
      std::vector<double>              probe_errors;
    };

    /**
     * What a steady study (every method of a scene on every level) produced,
     * with the facts about the scene that the writers and the expectations
     * need: the input to every output and check, whatever the dimension.
     */
    struct StudyResults
    {
      const Scene &scene;
      unsigned int dim;
      /// The gmsh file read, or empty for a deal.II generator.
      std::string mesh_path;
      std::string output_directory;
      /// Whether the equation has an exact solution (errors are computed).
      bool has_exact;
      /// Whether the equation has an essential boundary.
      bool has_essential;
      /// Whether probe stresses are compared with an exact solution.
      bool                             has_probe_stress;
      const std::vector<MethodRecord> &records;
      /// The header of probes.csv (empty without probe points).
      std::string probe_header;
    };
  } // namespace App
} // namespace meshblend

#endif
