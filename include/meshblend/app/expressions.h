#ifndef meshblend_app_expressions_h
#define meshblend_app_expressions_h

#include <deal.II/base/function_parser.h>

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>

#include <memory>
#include <string>

namespace meshblend
{
  namespace App
  {
    /**
     * Parses the scene entry @p entry = @p text as a muparser expression in
     * x (y, z) (and t when @p time_dependent) with @p n_components parts
     * separated by ';', the scene's constants and pi, and, with
     * @p elastic_constants, E, nu (= @p poisson_ratio), lambda and mu.
     * Gradients are fourth-order differences with a step relative to the
     * extent of @p coarse. Throws naming the entry on a syntax error.
     */
    template <int dim>
    std::unique_ptr<dealii::FunctionParser<dim>>
    parse_expression(const Scene                      &scene,
                     const dealii::Triangulation<dim> &coarse,
                     bool                              elastic_constants,
                     double                            poisson_ratio,
                     const std::string                &entry,
                     const std::string                &text,
                     unsigned int                      n_components,
                     bool                              time_dependent);
  } // namespace App
} // namespace meshblend

#endif
