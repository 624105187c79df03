#include <deal.II/base/exceptions.h>

#include <meshblend/app/method_comparison.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/steady_expectations.h>
#include <meshblend/io/short_number.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// The list of checks, each with its label and measured value.
      struct Checks
      {
        std::vector<std::pair<std::string, bool>> list;

        void
        add(const std::string &label,
            const std::string &what,
            const double       value,
            const bool         ok)
        {
          std::ostringstream s;
          s << label << ": " << what << " (measured " << std::setprecision(4)
            << value << ")";
          list.emplace_back(s.str(), ok);
        }

        static std::string
        text(const double x)
        {
          return IO::short_number(x);
        }
      };



      /// The fitted rates of @p record against the expected ones.
      void
      check_rates(const ExpectationParameters &e,
                  const MethodRecord          &record,
                  Checks                      &checks)
      {
        const auto &lab = record.label;
        if (e.expected_l2_rate >= 0)
          checks.add(lab,
                     "L2 rate within " + Checks::text(e.rate_tolerance) +
                       " of " + Checks::text(e.expected_l2_rate),
                     record.rate_l2,
                     std::abs(record.rate_l2 - e.expected_l2_rate) <=
                       e.rate_tolerance);
        if (e.expected_h1_rate >= 0)
          checks.add(lab,
                     "H1 rate within " + Checks::text(e.rate_tolerance) +
                       " of " + Checks::text(e.expected_h1_rate),
                     record.rate_h1,
                     std::abs(record.rate_h1 - e.expected_h1_rate) <=
                       e.rate_tolerance);
        if (e.optimal_rates)
          {
            const double p = record.choice.degree;
            checks.add(lab,
                       "L2 rate within " + Checks::text(e.rate_tolerance) +
                         " of p + 1 = " + Checks::text(p + 1),
                       record.rate_l2,
                       std::abs(record.rate_l2 - (p + 1)) <= e.rate_tolerance);
            checks.add(lab,
                       "H1 rate within " + Checks::text(e.rate_tolerance) +
                         " of p = " + Checks::text(p),
                       record.rate_h1,
                       std::abs(record.rate_h1 - p) <= e.rate_tolerance);
          }
        if (e.min_l2_rate >= 0)
          checks.add(lab,
                     "L2 rate >= " + Checks::text(e.min_l2_rate),
                     record.rate_l2,
                     record.rate_l2 >= e.min_l2_rate);
        if (e.min_h1_rate >= 0)
          checks.add(lab,
                     "H1 rate >= " + Checks::text(e.min_h1_rate),
                     record.rate_h1,
                     record.rate_h1 >= e.min_h1_rate);
      }



      /// The finest level's errors, in the domain and at the probes.
      void
      check_errors(const ExpectationParameters &e,
                   const MethodRecord          &record,
                   const bool                   has_rates,
                   Checks                      &checks)
      {
        const auto &r   = record.levels.back().results;
        const auto &lab = record.label;
        if (e.max_l2_error >= 0)
          checks.add(lab,
                     "finest L2 error <= " + Checks::text(e.max_l2_error),
                     r.l2,
                     r.l2 <= e.max_l2_error);
        if (e.max_h1_error >= 0)
          checks.add(lab,
                     "finest H1 error <= " + Checks::text(e.max_h1_error),
                     r.h1,
                     r.h1 <= e.max_h1_error);
        if (e.max_probe_error >= 0)
          {
            double worst_probe = 0;
            for (const double error : record.probe_errors)
              worst_probe = std::max(worst_probe, error);
            checks.add(lab,
                       "max |u_h - u| at the probe points <= " +
                         Checks::text(e.max_probe_error),
                       worst_probe,
                       worst_probe <= e.max_probe_error);
          }
        if (e.max_probe_stress_error >= 0)
          checks.add(lab,
                     "finest max |sigma_h - sigma| at the probe points <= " +
                       Checks::text(e.max_probe_stress_error),
                     record.levels.back().probe_stress_error,
                     record.levels.back().probe_stress_error <=
                       e.max_probe_stress_error);
        if (has_rates && e.min_probe_stress_rate >= 0)
          checks.add(lab,
                     "probe stress rate >= " +
                       Checks::text(e.min_probe_stress_rate),
                     record.rate_probe_stress,
                     record.rate_probe_stress >= e.min_probe_stress_rate);
      }



      /// The boundary error and overshoot on every level.
      void
      check_every_level(const ExpectationParameters &e,
                        const MethodRecord          &record,
                        Checks                      &checks)
      {
        const auto &lab   = record.label;
        double      worst = 0, best = std::numeric_limits<double>::max();
        for (const auto &lr : record.levels)
          {
            worst = std::max(worst, lr.results.boundary_max);
            best  = std::min(best, lr.results.boundary_max);
          }
        double overshoot = 0;
        for (const auto &lr : record.levels)
          overshoot = std::max(overshoot, lr.results.overshoot);
        if (e.max_overshoot >= 0)
          checks.add(lab,
                     "overshoot beyond the exact range <= " +
                       Checks::text(e.max_overshoot) + " on every level",
                     overshoot,
                     overshoot <= e.max_overshoot);
        if (e.max_boundary_error >= 0)
          checks.add(lab,
                     "Dirichlet boundary error <= " +
                       Checks::text(e.max_boundary_error) + " on every level",
                     worst,
                     worst <= e.max_boundary_error);
        if (e.min_boundary_error >= 0)
          checks.add(lab,
                     "Dirichlet boundary error >= " +
                       Checks::text(e.min_boundary_error) + " on every level",
                     best,
                     best >= e.min_boundary_error);
      }



      /// The hybrid's boundary error equals FEM's of the same degree on
      /// every level (the FE band holds the same boundary DoFs).
      void
      check_hybrid_boundary_equals_fem(const StudyResults &study,
                                       Checks             &checks)
      {
        // Scene::check_expected_pairs() made sure such a pair exists. The
        // band's FE degree decides which FEM holds the same boundary DoFs.
        const unsigned int band_degree = study.scene.method.fe_band_degree;
        for (const auto &fem : study.records)
          for (const auto &hybrid : study.records)
            if (holds_the_same_boundary_dofs(
                  {fem.choice.name, fem.choice.degree},
                  {hybrid.choice.name, hybrid.choice.degree},
                  band_degree))
              for (unsigned int l = 0; l < fem.levels.size(); ++l)
                {
                  const double a = fem.levels[l].results.boundary_max,
                               b = hybrid.levels[l].results.boundary_max;
                  checks.add(hybrid.label,
                             "Dirichlet boundary error on level " +
                               std::to_string(l) + " equals " + fem.label +
                               "'s (" + Checks::text(a) + ") to 1e-10 relative",
                             b,
                             std::abs(a - b) <= 1e-10 * std::max(a, 1e-300));
                }
      }



      /// Along a Poisson ratio sweep (records ordered method-fastest, as
      /// the driver runs them), every method against itself at the first nu.
      void
      check_locking_growth(const StudyResults &study,
                           const bool          has_rates,
                           Checks             &checks)
      {
        const double       bound = study.scene.expectations.max_locking_growth;
        const unsigned int n_methods = study.scene.method.methods.size();
        for (unsigned int k = n_methods; k < study.records.size(); ++k)
          {
            const auto       &first = study.records[k % n_methods];
            const auto       &now   = study.records[k];
            const auto       &a     = first.levels.back().results;
            const auto       &b     = now.levels.back().results;
            const std::string over  = " over " + first.label + "'s";
            checks.add(now.label,
                       "finest L2 error <= " + Checks::text(bound) + " x" +
                         over,
                       b.l2 / a.l2,
                       b.l2 <= bound * a.l2);
            checks.add(now.label,
                       "finest H1 error <= " + Checks::text(bound) + " x" +
                         over,
                       b.h1 / a.h1,
                       b.h1 <= bound * a.h1);
            checks.add(now.label,
                       "finest energy error <= " + Checks::text(bound) + " x" +
                         over,
                       b.energy / a.energy,
                       b.energy <= bound * a.energy);
            if (!has_rates)
              continue;
            checks.add(now.label,
                       "L2 rate at least " + first.label + "'s (" +
                         Checks::text(first.rate_l2) + ") - 0.1",
                       now.rate_l2,
                       now.rate_l2 >= first.rate_l2 - 0.1);
            checks.add(now.label,
                       "H1 rate at least " + first.label + "'s (" +
                         Checks::text(first.rate_h1) + ") - 0.1",
                       now.rate_h1,
                       now.rate_h1 >= first.rate_h1 - 0.1);
          }
      }
    } // namespace



    std::vector<std::pair<std::string, bool>>
    check_expectations(const StudyResults &study)
    {
      const auto &e = study.scene.expectations;
      Checks      checks;
      const bool  has_rates = study.scene.mesh.refinements >= 2;
      for (const auto &record : study.records)
        {
          if (has_rates)
            check_rates(e, record, checks);
          check_errors(e, record, has_rates, checks);
          check_every_level(e, record, checks);
        }
      if (e.hybrid_boundary_equals_fem)
        check_hybrid_boundary_equals_fem(study, checks);
      if (e.max_locking_growth >= 0)
        check_locking_growth(study, has_rates, checks);
      check_method_comparison(study, checks.list);
      return checks.list;
    }
  } // namespace App
} // namespace meshblend
