#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_tools.h>

#include <meshblend/app/expressions.h>
#include <meshblend/io/error_message.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// Sends std::cerr to @p sink while it lives.
      struct CerrCapture
      {
        explicit CerrCapture(std::ostream &sink)
            : saved(std::cerr.rdbuf(sink.rdbuf()))
        {}
        ~CerrCapture()
        {
          std::cerr.rdbuf(saved);
        }
        std::streambuf *saved;
      };

      /// The field "Name: <value>" of muparser's report, or "".
      std::string
      report_field(const std::string &report, const std::string &name)
      {
        const auto start = report.find(name + ":");
        if (start == std::string::npos)
          return "";
        const auto open  = report.find('<', start);
        const auto close = report.find(">\n", open);
        if (open == std::string::npos || close == std::string::npos)
          return "";
        return report.substr(open + 1, close - open - 1);
      }

      /// "what at column c:" and the formula with a caret under column c,
      /// from muparser's @p report; @p e's message without one.
      std::string
      syntax_error(const std::string &report, const std::exception &e)
      {
        const std::string message  = report_field(report, "Message");
        const std::string formula  = report_field(report, "Formula");
        const std::string position = report_field(report, "Position");
        if (message.empty() || position.empty())
          return IO::error_message(e);
        const unsigned int column = std::stoul(position);
        return message + " at column " + std::to_string(column + 1) + ":\n  " +
               formula + "\n  " + std::string(column, ' ') + "^";
      }
    } // namespace



    template <int dim>
    std::unique_ptr<dealii::FunctionParser<dim>>
    parse_expression(const Scene                      &scene,
                     const dealii::Triangulation<dim> &coarse,
                     const bool                        elastic_constants,
                     const double                      poisson_ratio,
                     const std::string                &entry,
                     const std::string                &text,
                     const unsigned int                n_components,
                     const bool                        time_dependent)
    {
      // Fourth-order differences for gradients of the exact solution;
      // the step is relative to the mesh size so that scaled domains work.
      double extent = 1;
      if (coarse.n_active_cells() > 0)
        {
          const auto box = dealii::GridTools::compute_bounding_box(coarse);
          extent         = box.side_length(0);
          for (unsigned int d = 1; d < dim; ++d)
            extent = std::max(extent, box.side_length(d));
        }
      auto f = std::make_unique<dealii::FunctionParser<dim>>(n_components,
                                                             0.0,
                                                             1e-4 * extent);
      std::map<std::string, double> constants = scene.diffusion.constants;
      constants["pi"]                         = M_PI;
      if (elastic_constants)
        {
          // The elastic constants of the run, so that exact solutions
          // and loads follow a Poisson-ratio sweep.
          const double E = scene.elasticity.youngs_modulus, nu = poisson_ratio;
          const double mu     = E / (2 * (1 + nu));
          double       lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
          if (scene.elasticity.plane_stress)
            lambda = 2 * lambda * mu / (lambda + 2 * mu);
          constants["E"]      = E;
          constants["nu"]     = nu;
          constants["mu"]     = mu;
          constants["lambda"] = lambda;
        }
      std::vector<std::string> parts{text};
      if (n_components > 1)
        parts = dealii::Utilities::split_string_list(text, ';');
      AssertThrow(parts.size() == n_components,
                  dealii::ExcMessage(
                    entry + " = '" + text + "' needs " +
                    std::to_string(n_components) +
                    " expressions separated by ';' (one per component)."));
      const std::string variables =
        dim == 1 ? "x" : (dim == 2 ? "x,y" : "x,y,z");
      // deal.II prints muparser's report of a syntax error to std::cerr and
      // then throws with a message whose "column" is muparser's error code:
      // capture the report and give one message, with the entry and a
      // caret under the column muparser names.
      std::ostringstream report;
      try
        {
          const CerrCapture capture(report);
          // A time-dependent parser takes t as its last variable.
          f->initialize(time_dependent ? variables + ",t" : variables,
                        parts,
                        constants,
                        time_dependent);
          f->value(dealii::Point<dim>()); // muparser parses lazily
        }
      catch (const std::exception &e)
        {
          AssertThrow(
            false,
            dealii::ExcMessage(
              entry + " = '" + text + "' is not a valid expression in " +
              variables + (time_dependent ? ",t" : "") +
              " and the scene's constants: " + syntax_error(report.str(), e)));
        }
      f->set_formula(dealii::AutoDerivativeFunction<dim>::FourthOrder);
      return f;
    }



#define MESHBLEND_INSTANTIATE(dim)                                             \
  template std::unique_ptr<dealii::FunctionParser<dim>> parse_expression<dim>( \
    const Scene &,                                                             \
    const dealii::Triangulation<dim> &,                                        \
    bool,                                                                      \
    double,                                                                    \
    const std::string &,                                                       \
    const std::string &,                                                       \
    unsigned int,                                                              \
    bool);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace App
} // namespace meshblend
