#include <deal.II/base/exceptions.h>

#include <meshblend/boundary/dirichlet_method.h>

namespace meshblend
{
  namespace Boundary
  {
    DirichletMethod
    dirichlet_method_from_string(const std::string &name)
    {
      if (name == "constraints")
        return DirichletMethod::constraints;
      if (name == "penalty")
        return DirichletMethod::penalty;
      if (name == "nitsche")
        return DirichletMethod::nitsche;
      if (name == "lagrange")
        return DirichletMethod::lagrange;
      AssertThrow(false,
                  dealii::ExcMessage(
                    "Unknown Dirichlet method '" + name +
                    "'; use constraints, penalty, nitsche or lagrange."));
      return DirichletMethod::constraints;
    }



    std::string
    to_string(const DirichletMethod m)
    {
      switch (m)
        {
          case DirichletMethod::constraints:
            return "constraints";
          case DirichletMethod::penalty:
            return "penalty";
          case DirichletMethod::nitsche:
            return "nitsche";
          case DirichletMethod::lagrange:
            return "lagrange";
        }
      return "";
    }
  } // namespace Boundary
} // namespace meshblend
