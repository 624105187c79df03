#include <deal.II/base/exceptions.h>

#include <meshblend/app/equations.h>

namespace meshblend
{
  namespace App
  {
    // The steady equations, each defined in its own file of source/app.
    template <int dim>
    std::unique_ptr<SteadyEquation<dim>>
    make_diffusion_equation(const Scene &scene);
    template <int dim>
    std::unique_ptr<SteadyEquation<dim>>
    make_elasticity_equation(const Scene &scene);

    namespace
    {
      std::vector<EquationDescription>
      make_table()
      {
        // One row per equation: name, its sentence in --help, and the
        // steady equation in 1, 2 and 3 dimensions (null: own driver).
        // clang-format off
        return {
          {"diffusion", "diffusion: the entries of section Equation;",
           make_diffusion_equation<1>, make_diffusion_equation<2>, make_diffusion_equation<3>},
          {"elasticity", "elasticity: those of section Elasticity;",
           make_elasticity_equation<1>, make_elasticity_equation<2>, make_elasticity_equation<3>},
          {"wave", "wave: those of section Wave (fixed parts are Equation/Dirichlet boundary ids).",
           nullptr, nullptr, nullptr}};
        // clang-format on
      }
    } // namespace



    const std::vector<EquationDescription> &
    equation_table()
    {
      static const std::vector<EquationDescription> table = make_table();
      return table;
    }



    const EquationDescription &
    find_equation(const std::string &name)
    {
      for (const auto &e : equation_table())
        if (e.name == name)
          return e;
      AssertThrow(false,
                  dealii::ExcMessage("Unknown equation '" + name +
                                     "'; Problem/Equation knows " +
                                     equation_names() + "."));
      return equation_table().front();
    }



    std::string
    equation_names()
    {
      std::string names;
      for (const auto &e : equation_table())
        names += (names.empty() ? "" : "|") + e.name;
      return names;
    }



    std::string
    equations_documentation()
    {
      std::string text;
      for (const auto &e : equation_table())
        text += (text.empty() ? "" : " ") + e.description;
      return text;
    }



    template <int dim>
    std::unique_ptr<SteadyEquation<dim>>
    make_steady_equation(const Scene &scene)
    {
      const EquationDescription &e = find_equation(scene.equation);
      Assert(e.is_steady(), dealii::ExcInternalError());
      if constexpr (dim == 1)
        return e.make_1d(scene);
      else if constexpr (dim == 2)
        return e.make_2d(scene);
      else
        return e.make_3d(scene);
    }

    template std::unique_ptr<SteadyEquation<1>>
    make_steady_equation<1>(const Scene &);
    template std::unique_ptr<SteadyEquation<2>>
    make_steady_equation<2>(const Scene &);
    template std::unique_ptr<SteadyEquation<3>>
    make_steady_equation<3>(const Scene &);
  } // namespace App
} // namespace meshblend
