#ifndef meshblend_physics_elasticity_parameters_h
#define meshblend_physics_elasticity_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <meshblend/physics/augmented_lagrangian.h>
#include <meshblend/physics/cell_integration.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// Elasticity/*: -div sigma(u) = b, u_c = g_c on the displacement parts
    /// (the listed components), sigma n = t on the traction parts.
    struct ElasticityParameters
    {
      // (the listed components), sigma n = t on the traction parts.
      double              youngs_modulus = 1, poisson_ratio = 0.3;
      std::vector<double> poisson_sweep; ///< one run per value when given
      bool                plane_stress = false;
      /// material id -> (E, nu). No initialiser: Elasticity/Per material's
      /// default ("") is declared as text.
      std::map<unsigned int, std::pair<double, double>> elastic_per_material;
      /// dim expressions each, separated by ';' (empty: zero / the exact).
      std::string exact_displacement, body_force, displacement_data,
        traction_data;
      bool traction_from_exact = false;
      /// Elasticity/Locking remedy = B-bar (or B-bar + incompatible modes)
      bool projected_dilatation = false;
      /// Elasticity/Locking remedy = B-bar + incompatible modes
      bool incompatible_modes = false;
      /// Elasticity/Incompressibility solve and Augmented Lagrangian *.
      AugmentedLagrangian::Settings augmented_lagrangian;
      /// boundary id -> fixed components (x, y, z). No initialiser:
      /// Elasticity/Displacement boundary ids' default ("") is declared as
      /// text.
      std::map<unsigned int, std::vector<bool>> displacement_parts;
      std::set<unsigned int>                    traction_ids;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /// Refuses values no elastic material or boundary can have, in a
      /// problem of dimension @p dim integrated by @p integration.
      void
      check(unsigned int dim, IntegrationScheme integration) const;
    };
  } // namespace Physics
} // namespace meshblend

#endif
