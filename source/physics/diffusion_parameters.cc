#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/parameters.h>
#include <meshblend/physics/diffusion_parameters.h>

#include <climits>

namespace meshblend
{
  namespace Physics
  {
    void
    DiffusionParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const DiffusionParameters defaults;
      prm.enter_subsection("Equation");
      declare(prm,
              "Constants",
              "",
              Map(Anything(), Double(), 0, UINT_MAX, ",", "="),
              "Named constants for the expressions below, e.g. 'a=2, k=3'; "
              "pi is always defined.");
      declare(prm,
              "Exact solution",
              defaults.exact_solution,
              Anything(),
              "u(x, y, z) as a muparser expression; when given, L2, H1, energy "
              "and Dirichlet-boundary errors are computed. Empty: none.");
      declare(prm,
              "Right-hand side",
              defaults.right_hand_side,
              Anything(),
              "f(x, y, z).");
      declare(prm,
              "Diffusion coefficient",
              defaults.coefficient,
              Anything(),
              "kappa(x, y, z); must be positive.");
      declare(prm,
              "Reaction coefficient",
              defaults.reaction,
              Anything(),
              "c(x, y, z); must not be negative.");
      declare(
        prm,
        "Dirichlet data",
        defaults.dirichlet_data,
        Anything(),
        "g(x, y, z) on the Dirichlet boundary. Empty: the exact solution.");
      declare(prm,
              "Neumann data",
              defaults.neumann_data,
              Anything(),
              "h(x, y, z) = kappa du/dn on the Neumann boundary.");
      declare(prm,
              "Dirichlet boundary ids",
              IO::parameter_text(defaults.dirichlet_ids),
              List(Integer(0, 255)),
              "Boundary ids (gmsh physical tags) with u = g. The hybrid puts "
              "its FE band along these; without any, it is pure meshfree.");
      declare(prm,
              "Neumann boundary ids",
              IO::parameter_text(defaults.neumann_ids),
              List(Integer(0, 255)),
              "Boundary ids with kappa du/dn = h (others: natural, h = 0).");
      declare(prm,
              "Diffusion per material",
              IO::parameter_text(defaults.diffusion_per_material),
              Map(Integer(0, 255), Double(0)),
              "Factors of kappa per material id (gmsh physical region), e.g. "
              "'1:1, 2:1e4'; unlisted materials keep factor 1.");
      declare(prm,
              "Reaction per material",
              IO::parameter_text(defaults.reaction_per_material),
              Map(Integer(0, 255), Double(0)),
              "Factors of c per material id.");
      prm.leave_subsection();
    }



    void
    DiffusionParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Equation");
      constants.clear();
      for (const auto &item :
           dealii::Utilities::split_string_list(prm.get("Constants")))
        {
          const auto kv    = dealii::Utilities::split_string_list(item, '=');
          constants[kv[0]] = dealii::Utilities::string_to_double(kv[1]);
        }
      exact_solution         = prm.get("Exact solution");
      right_hand_side        = prm.get("Right-hand side");
      coefficient            = prm.get("Diffusion coefficient");
      reaction               = prm.get("Reaction coefficient");
      dirichlet_data         = prm.get("Dirichlet data");
      neumann_data           = prm.get("Neumann data");
      dirichlet_ids          = id_set(prm.get("Dirichlet boundary ids"));
      neumann_ids            = id_set(prm.get("Neumann boundary ids"));
      diffusion_per_material = id_map(prm.get("Diffusion per material"));
      reaction_per_material  = id_map(prm.get("Reaction per material"));
      prm.leave_subsection();
    }


    void
    DiffusionParameters::check() const
    {
      for (const auto &[id, factor] : diffusion_per_material)
        AssertThrow(factor > 0,
                    dealii::ExcMessage(
                      "Equation/Diffusion per material: material " +
                      std::to_string(id) +
                      " has factor 0; diffusion factors must be positive."));
    }
  } // namespace Physics
} // namespace meshblend
