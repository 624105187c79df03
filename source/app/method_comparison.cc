#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/method_comparison.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    MethodChoice
    find_compared_method(const Scene       &scene,
                         const std::string &text,
                         const std::string &entry)
    {
      const auto        colon = text.find(':');
      const std::string name  = dealii::Utilities::trim(text.substr(0, colon));
      const int         degree =
        colon == std::string::npos
                  ? -1
                  : dealii::Utilities::string_to_int(text.substr(colon + 1));
      std::string               compared;
      std::vector<MethodChoice> found;
      for (const auto &m : scene.method.methods)
        {
          if (m.name == name && (degree < 0 || int(m.degree) == degree))
            found.push_back(m);
          compared += (compared.empty() ? "" : ", ") + m.name + ":" +
                      std::to_string(m.degree);
        }
      if (found.size() == 1)
        return found.front();
      AssertThrow(
        false,
        dealii::ExcMessage(
          "Expectations/" + entry + " = '" + text +
          "' is not a method of Method/Compare (" + compared +
          "): name one of them, as name:degree, or set Expectations/Max L2 "
          "ratio, Max H1 ratio and Max boundary ratio to -1 to "
          "compare nothing."));
      return {};
    }



    void
    check_comparison_names(const Scene &scene)
    {
      const auto &e = scene.expectations;
      if (e.max_l2_ratio < 0 && e.max_h1_ratio < 0 && e.max_boundary_ratio < 0)
        return;
      const auto a =
        find_compared_method(scene, e.compared_method, "Compared method");
      const auto b =
        find_compared_method(scene, e.reference_method, "Reference method");
      AssertThrow(a.name != b.name || a.degree != b.degree,
                  dealii::ExcMessage(
                    "Expectations/Compared method and Reference method name "
                    "the same method; a ratio compares two."));
    }



    double
    error_at_dofs(const MethodRecord &record,
                  const double        n_dofs,
                  double Physics::SolveResults::*error,
                  std::string                   &how)
    {
      const auto &levels = record.levels;
      Assert(!levels.empty(), dealii::ExcInternalError());
      for (const auto &level : levels)
        if (level.results.n_dofs == n_dofs)
          {
            how = "measured";
            return level.results.*error;
          }
      if (levels.size() == 1)
        {
          how = "on its only level";
          return levels.front().results.*error;
        }
      // The bracketing pair of levels, or the two finest (coarsest) beyond.
      unsigned int k = 1;
      while (k + 1 < levels.size() && levels[k].results.n_dofs < n_dofs)
        ++k;
      const double n0 = levels[k - 1].results.n_dofs,
                   n1 = levels[k].results.n_dofs;
      const double e0 = levels[k - 1].results.*error,
                   e1 = levels[k].results.*error;
      how             = n_dofs > n1 ? "extrapolated from its two finest levels"
                        : n_dofs < n0 ? "extrapolated from its two coarsest levels"
                                      : "interpolated between its levels";
      if (!(e0 > 0 && e1 > 0 && n1 > n0))
        return e1;
      const double t = std::log(n_dofs / n0) / std::log(n1 / n0);
      return std::exp(std::log(e0) + t * (std::log(e1) - std::log(e0)));
    }



    void
    check_method_comparison(const StudyResults                        &study,
                            std::vector<std::pair<std::string, bool>> &checks)
    {
      const auto &e = study.scene.expectations;
      if (e.max_l2_ratio < 0 && e.max_h1_ratio < 0 && e.max_boundary_ratio < 0)
        return;
      const auto a =
        find_compared_method(study.scene, e.compared_method, "Compared method");
      const auto          b        = find_compared_method(study.scene,
                                          e.reference_method,
                                          "Reference method");
      const MethodRecord *compared = nullptr, *reference = nullptr;
      for (const auto &record : study.records)
        {
          if (record.choice.name == a.name && record.choice.degree == a.degree)
            compared = &record;
          if (record.choice.name == b.name && record.choice.degree == b.degree)
            reference = &record;
        }
      Assert(compared && reference, dealii::ExcInternalError());
      // Both at the smaller of the two methods' finest DoF counts, which
      // both reached: the method with more DoFs on its finest level is
      // interpolated between its levels, so neither curve is extrapolated.
      const double n_dofs =
        std::min<double>(compared->levels.back().results.n_dofs,
                         reference->levels.back().results.n_dofs);
      const auto check = [&](const std::string &what,
                             const double       factor,
                             double Physics::SolveResults::*error) {
        if (factor < 0)
          return;
        std::string  how_compared, how_reference;
        const double c = error_at_dofs(*compared, n_dofs, error, how_compared);
        const double r =
          error_at_dofs(*reference, n_dofs, error, how_reference);
        const double       ratio = c / r;
        std::ostringstream s;
        s << std::setprecision(4) << compared->label << ": " << what
          << " error at " << static_cast<unsigned long long>(n_dofs)
          << " DoFs (" << c << ", " << how_compared << ") <= " << factor
          << " x " << reference->label << "'s (" << r << ", " << how_reference
          << ") (measured ratio " << ratio << ")";
        checks.emplace_back(s.str(), ratio <= factor);
      };
      check("L2", e.max_l2_ratio, &Physics::SolveResults::l2);
      check("H1", e.max_h1_ratio, &Physics::SolveResults::h1);
      check("Dirichlet boundary",
            e.max_boundary_ratio,
            &Physics::SolveResults::boundary_max);
    }
  } // namespace App
} // namespace meshblend
