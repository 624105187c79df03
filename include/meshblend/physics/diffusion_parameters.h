#ifndef meshblend_physics_diffusion_parameters_h
#define meshblend_physics_diffusion_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// Equation/*: the data of -div(kappa grad u) + c u = f, u = g on the
    /// Dirichlet parts, kappa du/dn = h on the Neumann parts, as expressions;
    /// the wave equation takes its fixed parts from here too.
    struct DiffusionParameters
    {
      /// No initialiser: Equation/Constants' default ("") is declared as text.
      std::map<std::string, double>  constants;
      std::string                    exact_solution;
      std::string                    right_hand_side = "0";
      std::string                    coefficient     = "1"; ///< kappa
      std::string                    reaction        = "0";
      std::string                    dirichlet_data; ///< empty: the exact one
      std::string                    neumann_data = "0";
      std::set<unsigned int>         dirichlet_ids, neumann_ids;
      std::map<unsigned int, double> diffusion_per_material,
        reaction_per_material;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /// Refuses material factors that are not positive.
      void
      check() const;
    };
  } // namespace Physics
} // namespace meshblend

#endif
