#include <deal.II/base/exceptions.h>

#include <meshblend/app/methods.h>
#include <meshblend/app/steady_expectations.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    std::vector<std::pair<std::string, bool>>
    check_expectations(const StudyResults &study)
    {
      std::vector<std::pair<std::string, bool>> checks;
      const auto add = [&checks](const std::string &label,
                                 const std::string &what,
                                 const double       value,
                                 const bool         ok) {
        std::ostringstream s;
        s << label << ": " << what << " (measured " << std::setprecision(4)
          << value << ")";
        checks.emplace_back(s.str(), ok);
      };
      const auto text = [](const double x) {
        std::ostringstream s;
        s << x;
        return s.str();
      };
      const bool has_rates = study.scene.mesh.refinements >= 2;
      for (const auto &record : study.records)
        {
          const auto &r   = record.levels.back().results;
          const auto &lab = record.label;
          if (has_rates && study.scene.expectations.expected_l2_rate >= 0)
            add(lab,
                "L2 rate within " +
                  text(study.scene.expectations.rate_tolerance) + " of " +
                  text(study.scene.expectations.expected_l2_rate),
                record.rate_l2,
                std::abs(record.rate_l2 -
                         study.scene.expectations.expected_l2_rate) <=
                  study.scene.expectations.rate_tolerance);
          if (has_rates && study.scene.expectations.expected_h1_rate >= 0)
            add(lab,
                "H1 rate within " +
                  text(study.scene.expectations.rate_tolerance) + " of " +
                  text(study.scene.expectations.expected_h1_rate),
                record.rate_h1,
                std::abs(record.rate_h1 -
                         study.scene.expectations.expected_h1_rate) <=
                  study.scene.expectations.rate_tolerance);
          if (has_rates && study.scene.expectations.optimal_rates)
            {
              const double p = record.choice.degree;
              add(lab,
                  "L2 rate within " +
                    text(study.scene.expectations.rate_tolerance) +
                    " of p + 1 = " + text(p + 1),
                  record.rate_l2,
                  std::abs(record.rate_l2 - (p + 1)) <=
                    study.scene.expectations.rate_tolerance);
              add(lab,
                  "H1 rate within " +
                    text(study.scene.expectations.rate_tolerance) +
                    " of p = " + text(p),
                  record.rate_h1,
                  std::abs(record.rate_h1 - p) <=
                    study.scene.expectations.rate_tolerance);
            }
          if (has_rates && study.scene.expectations.min_l2_rate >= 0)
            add(lab,
                "L2 rate >= " + text(study.scene.expectations.min_l2_rate),
                record.rate_l2,
                record.rate_l2 >= study.scene.expectations.min_l2_rate);
          if (has_rates && study.scene.expectations.min_h1_rate >= 0)
            add(lab,
                "H1 rate >= " + text(study.scene.expectations.min_h1_rate),
                record.rate_h1,
                record.rate_h1 >= study.scene.expectations.min_h1_rate);
          if (study.scene.expectations.max_l2_error >= 0)
            add(lab,
                "finest L2 error <= " +
                  text(study.scene.expectations.max_l2_error),
                r.l2,
                r.l2 <= study.scene.expectations.max_l2_error);
          if (study.scene.expectations.max_h1_error >= 0)
            add(lab,
                "finest H1 error <= " +
                  text(study.scene.expectations.max_h1_error),
                r.h1,
                r.h1 <= study.scene.expectations.max_h1_error);
          if (study.scene.expectations.max_probe_error >= 0)
            {
              double worst_probe = 0;
              for (const double e : record.probe_errors)
                worst_probe = std::max(worst_probe, e);
              add(lab,
                  "max |u_h - u| at the probe points <= " +
                    text(study.scene.expectations.max_probe_error),
                  worst_probe,
                  worst_probe <= study.scene.expectations.max_probe_error);
            }
          if (study.scene.expectations.max_probe_stress_error >= 0)
            add(lab,
                "finest max |sigma_h - sigma| at the probe points <= " +
                  text(study.scene.expectations.max_probe_stress_error),
                record.levels.back().probe_stress_error,
                record.levels.back().probe_stress_error <=
                  study.scene.expectations.max_probe_stress_error);
          if (has_rates && study.scene.expectations.min_probe_stress_rate >= 0)
            add(lab,
                "probe stress rate >= " +
                  text(study.scene.expectations.min_probe_stress_rate),
                record.rate_probe_stress,
                record.rate_probe_stress >=
                  study.scene.expectations.min_probe_stress_rate);
          double worst = 0, best = std::numeric_limits<double>::max();
          for (const auto &lr : record.levels)
            {
              worst = std::max(worst, lr.results.boundary_max);
              best  = std::min(best, lr.results.boundary_max);
            }
          double overshoot = 0;
          for (const auto &lr : record.levels)
            overshoot = std::max(overshoot, lr.results.overshoot);
          if (study.scene.expectations.max_overshoot >= 0)
            add(lab,
                "overshoot beyond the exact range <= " +
                  text(study.scene.expectations.max_overshoot) +
                  " on every level",
                overshoot,
                overshoot <= study.scene.expectations.max_overshoot);
          if (study.scene.expectations.max_boundary_error >= 0)
            add(lab,
                "Dirichlet boundary error <= " +
                  text(study.scene.expectations.max_boundary_error) +
                  " on every level",
                worst,
                worst <= study.scene.expectations.max_boundary_error);
          if (study.scene.expectations.min_boundary_error >= 0)
            add(lab,
                "Dirichlet boundary error >= " +
                  text(study.scene.expectations.min_boundary_error) +
                  " on every level",
                best,
                best >= study.scene.expectations.min_boundary_error);
        }
      if (study.scene.expectations.hybrid_boundary_equals_fem)
        {
          bool found = false;
          for (const auto &fem : study.records)
            for (const auto &hybrid : study.records)
              if (find_method(fem.choice.name).space == SpaceKind::fe &&
                  find_method(hybrid.choice.name).space == SpaceKind::hybrid &&
                  fem.choice.degree == hybrid.choice.degree)
                {
                  found = true;
                  for (unsigned int l = 0; l < fem.levels.size(); ++l)
                    {
                      const double a = fem.levels[l].results.boundary_max,
                                   b = hybrid.levels[l].results.boundary_max;
                      add(hybrid.label,
                          "Dirichlet boundary error on level " +
                            std::to_string(l) + " equals " + fem.label +
                            "'s (" + text(a) + ") to 1e-10 relative",
                          b,
                          std::abs(a - b) <= 1e-10 * std::max(a, 1e-300));
                    }
                }
          AssertThrow(found,
                      dealii::ExcMessage(
                        "Expectations/Hybrid boundary equals FEM needs fem "
                        "and a hybrid of the same degree in "
                        "Method/Compare."));
        }
      return checks;
    }
  } // namespace App
} // namespace meshblend
