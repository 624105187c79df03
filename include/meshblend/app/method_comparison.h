#ifndef meshblend_app_method_comparison_h
#define meshblend_app_method_comparison_h

#include <meshblend/app/study_results.h>

#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /**
     * Expectations that compare two methods of one scene (Expectations/
     * Compared method against Reference method): the compared method's
     * finest-level L2, H1 or boundary error at most a factor times the
     * reference's at the same number of DoFs.
     *
     * "At the same number of DoFs" because two spaces on one mesh rarely
     * have equal DoFs (the bridging hybrid holds its band's FE nodes and a
     * particle at every vertex): both errors are taken at the smaller of
     * the two finest DoF counts, where one method has its finest level and
     * the other's error is interpolated log-log between its two levels
     * around it. So neither curve is extrapolated, and a method with more
     * DoFs on its finest level is judged at the DoFs the other reached.
     * The check's text says which value is measured and which
     * interpolated.
     */

    /// The method of Method/Compare that @p text ("name" or "name:degree";
    /// without degree Method/Degree) names, or throws naming the entry
    /// @p entry and the methods compared.
    MethodChoice
    find_compared_method(const Scene       &scene,
                         const std::string &text,
                         const std::string &entry);

    /// Throws unless both methods of a ratio expectation are in
    /// Method/Compare (called by Scene::check() before any work).
    void
    check_comparison_names(const Scene &scene);

    /// @p record's value of @p error (a SolveResults member) at @p n_dofs
    /// DoFs: a level's own value, or log-log interpolated between levels;
    /// @p how says "measured", "interpolated" or "extrapolated".
    double
    error_at_dofs(const MethodRecord &record,
                  double              n_dofs,
                  double Physics::SolveResults::*error,
                  std::string                   &how);

    /// The ratio checks, a line each, appended to @p checks.
    void
    check_method_comparison(const StudyResults                        &study,
                            std::vector<std::pair<std::string, bool>> &checks);
  } // namespace App
} // namespace meshblend

#endif
