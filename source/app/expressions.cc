#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_tools.h>

#include <meshblend/app/expressions.h>
#include <meshblend/io/error_message.h>

#include <cmath>
#include <map>
#include <vector>

namespace meshblend
{
  namespace App
  {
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
      try
        {
          // A time-dependent parser takes t as its last variable.
          f->initialize(time_dependent ? variables + ",t" : variables,
                        parts,
                        constants,
                        time_dependent);
          f->value(dealii::Point<dim>()); // muparser parses lazily
        }
      catch (const std::exception &e)
        {
          AssertThrow(false,
                      dealii::ExcMessage(entry + " = '" + text +
                                         "' is not a valid expression in " +
                                         variables +
                                         (time_dependent ? ",t" : "") +
                                         " and the scene's constants:\n" +
                                         IO::error_message(e)));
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
