#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/boundary/weak_dirichlet_settings.h>
#include <meshblend/io/parameters.h>

#include <climits>

namespace meshblend
{
  namespace Boundary
  {
    void
    WeakDirichletSettings::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const WeakDirichletSettings defaults;
      prm.enter_subsection("Method");
      declare(prm,
              "Dirichlet penalty",
              IO::parameter_text(defaults.penalty),
              Double(0),
              "beta of efg-penalty: the term beta kappa / h (u - g) v.");
      declare(prm,
              "Nitsche parameter",
              IO::parameter_text(defaults.nitsche),
              Double(0),
              "beta of efg-nitsche; must exceed the inverse-estimate constant "
              "of the space (100 is safe for dilations up to 3.5).");
      prm.leave_subsection();
    }



    void
    WeakDirichletSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Method");
      penalty = prm.get_double("Dirichlet penalty");
      nitsche = prm.get_double("Nitsche parameter");
      prm.leave_subsection();
    }
  } // namespace Boundary
} // namespace meshblend
