#ifndef meshblend_app_equations_h
#define meshblend_app_equations_h

#include <meshblend/app/scene.h>
#include <meshblend/app/steady_equation.h>

#include <memory>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// Makes the steady equation of a scene.
    template <int dim>
    using SteadyEquationFactory =
      std::unique_ptr<SteadyEquation<dim>> (*)(const Scene &);

    /**
     * One row of the equation table: everything that a value of
     * Problem/Equation means to the program. The table (equations.cc) is the
     * only place that maps an equation's name to its code; adding a steady
     * equation is its physics problem, its SteadyEquation in source/app and
     * a row here.
     */
    struct EquationDescription
    {
      /// The value of Problem/Equation.
      std::string name;
      /// Its sentence in the documentation of Problem/Equation.
      std::string description;
      /// The steady equation in 1, 2 and 3 dimensions; null for an equation
      /// with a driver of its own (the wave equation, wave_runner.h).
      SteadyEquationFactory<1> make_1d;
      SteadyEquationFactory<2> make_2d;
      SteadyEquationFactory<3> make_3d;

      /// Whether the steady driver runs it.
      bool
      is_steady() const
      {
        return make_1d != nullptr;
      }
    };

    /// Every equation, in the order the documentation lists them.
    const std::vector<EquationDescription> &
    equation_table();

    /// The row named @p name; throws naming the known equations otherwise.
    const EquationDescription &
    find_equation(const std::string &name);

    /// The values of Problem/Equation ("diffusion|elasticity|wave").
    std::string
    equation_names();

    /// The documentation of Problem/Equation, a sentence per equation.
    std::string
    equations_documentation();

    /// The steady equation of @p scene (whose Problem/Equation is steady).
    template <int dim>
    std::unique_ptr<SteadyEquation<dim>>
    make_steady_equation(const Scene &scene);
  } // namespace App
} // namespace meshblend

#endif
