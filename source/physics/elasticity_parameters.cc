#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/parameters.h>
#include <meshblend/physics/elasticity_parameters.h>

#include <climits>

namespace meshblend
{
  namespace Physics
  {
    namespace
    {
      /// Elasticity/Locking remedy as parse_parameters() reads it.
      std::string
      locking_remedy_name(const ElasticityParameters &p)
      {
        if (p.incompatible_modes)
          return "B-bar + incompatible modes";
        return p.projected_dilatation ? "B-bar" : "none";
      }
    } // namespace



    void
    ElasticityParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const ElasticityParameters defaults;
      prm.enter_subsection("Elasticity");
      declare(prm,
              "Young's modulus",
              IO::parameter_text(defaults.youngs_modulus),
              Double(),
              "E of the material (all cells without a Per material entry).");
      declare(prm,
              "Poisson ratio",
              IO::parameter_text(defaults.poisson_ratio),
              Double(),
              "nu, below 0.5 (0.5 is incompressible).");
      declare(prm,
              "Poisson ratio sweep",
              IO::parameter_text(defaults.poisson_sweep),
              List(Double()),
              "Runs every method once per value of nu (the locking study) "
              "and writes locking.csv. Empty: only Poisson ratio.");
      declare(prm,
              "Model",
              defaults.plane_stress ? "plane stress" : "plane strain",
              Selection("plane strain|plane stress"),
              "The 2D model.");
      declare(prm,
              "Locking remedy",
              locking_remedy_name(defaults),
              Selection("none|B-bar|B-bar + incompatible modes"),
              "B-bar: lambda multiplies the volumetric strain div u "
              "projected on each background cell onto the polynomials of "
              "degree p - 1 (p the method's degree): mean dilatation for "
              "Q1, Q2-P1disc for Q2, and the same projection for the "
              "meshfree and hybrid spaces (at degree 2 over each family of "
              "sibling cells where particles live), so that nu -> 1/2 does "
              "not lock. B-bar + incompatible modes: B-bar, except on Q1 "
              "cells (FEM Q1, the hybrid's Q1 band), which get the bubbles "
              "1 - xi_k^2 of each component, condensed per cell, with the "
              "full lambda, so that Q1 can bend (Taylor-Beresford-Wilson; "
              "Q1/E4 on parallelograms). none: the plain displacement "
              "formulation.");
      AugmentedLagrangian::Settings::declare_parameters(prm);
      declare(prm,
              "Per material",
              "",
              Anything(),
              "E and nu per material id (gmsh physical region), e.g. "
              "'1: 3e7, 0.3; 2: 1e5, 0.49'.");
      declare(prm,
              "Exact displacement",
              defaults.exact_displacement,
              Anything(),
              "u as dim expressions separated by ';' (errors are computed "
              "against it). Empty: none.");
      declare(prm,
              "Body force",
              defaults.body_force,
              Anything(),
              "b as dim expressions separated by ';'. Empty: zero.");
      declare(prm,
              "Displacement data",
              defaults.displacement_data,
              Anything(),
              "g on the displacement parts, dim expressions. Empty: the exact "
              "displacement.");
      declare(prm,
              "Traction data",
              defaults.traction_data,
              Anything(),
              "t on the traction parts, dim expressions. Empty: zero (or the "
              "exact traction, see below).");
      declare(prm,
              "Traction from exact",
              IO::parameter_text(defaults.traction_from_exact),
              Bool(),
              "Use sigma(u_exact) n as the traction on the traction parts.");
      declare(prm,
              "Displacement boundary ids",
              "",
              Anything(),
              "Boundary ids with prescribed displacement, each optionally "
              "with the fixed components, e.g. '1, 2:x, 3:y' (1 clamped, 2 "
              "fixes u_x, 3 fixes u_y: symmetry lines).");
      declare(prm,
              "Traction boundary ids",
              IO::parameter_text(defaults.traction_ids),
              List(Integer(0, 255)),
              "Boundary ids with sigma n = t (others: traction free).");
      prm.leave_subsection();
    }



    void
    ElasticityParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Elasticity");
      youngs_modulus = prm.get_double("Young's modulus");
      poisson_ratio  = prm.get_double("Poisson ratio");
      poisson_sweep.clear();
      for (const auto &v :
           dealii::Utilities::split_string_list(prm.get("Poisson ratio sweep")))
        poisson_sweep.push_back(dealii::Utilities::string_to_double(v));
      plane_stress         = prm.get("Model") == "plane stress";
      const auto remedy    = prm.get("Locking remedy");
      projected_dilatation = remedy != "none";
      incompatible_modes   = remedy == "B-bar + incompatible modes";
      augmented_lagrangian.parse_parameters(prm);
      elastic_per_material.clear();
      for (const auto &item :
           dealii::Utilities::split_string_list(prm.get("Per material"), ';'))
        {
          const auto               colon = item.find(':');
          std::vector<std::string> values;
          if (colon != std::string::npos)
            values =
              dealii::Utilities::split_string_list(item.substr(colon + 1));
          AssertThrow(colon != std::string::npos && values.size() == 2,
                      dealii::ExcMessage(
                        "Elasticity/Per material: '" + item +
                        "' should read 'id: E, nu' (entries separated by "
                        "';')."));
          try
            {
              elastic_per_material[dealii::Utilities::string_to_int(item.substr(
                0, colon))] = {dealii::Utilities::string_to_double(values[0]),
                               dealii::Utilities::string_to_double(values[1])};
            }
          catch (...)
            {
              AssertThrow(false,
                          dealii::ExcMessage("Elasticity/Per material: '" +
                                             item + "' is not 'id: E, nu'."));
            }
        }
      exact_displacement  = prm.get("Exact displacement");
      body_force          = prm.get("Body force");
      displacement_data   = prm.get("Displacement data");
      traction_data       = prm.get("Traction data");
      traction_from_exact = prm.get_bool("Traction from exact");
      displacement_parts.clear();
      for (const auto &item : dealii::Utilities::split_string_list(
             prm.get("Displacement boundary ids")))
        {
          const auto        colon = item.find(':');
          const std::string id    = item.substr(0, colon);
          std::vector<bool> mask(3, colon == std::string::npos);
          if (colon != std::string::npos)
            for (const char c : dealii::Utilities::trim(item.substr(colon + 1)))
              {
                AssertThrow(c == 'x' || c == 'y' || c == 'z',
                            dealii::ExcMessage(
                              "Elasticity/Displacement boundary ids: '" + item +
                              "': components are x, y, z (e.g. '2:x')."));
                mask[c - 'x'] = true;
              }
          AssertThrow(!id.empty() &&
                        id.find_first_not_of("0123456789") == std::string::npos,
                      dealii::ExcMessage(
                        "Elasticity/Displacement boundary ids: '" + item +
                        "' is not a boundary id (0..255) with optional "
                        "components."));
          displacement_parts[dealii::Utilities::string_to_int(id)] = mask;
        }
      traction_ids = id_set(prm.get("Traction boundary ids"));
      prm.leave_subsection();
    }


    void
    ElasticityParameters::check(const unsigned int      dim,
                                const IntegrationScheme integration) const
    {
      AssertThrow(!projected_dilatation ||
                    integration == IntegrationScheme::gauss,
                  dealii::ExcMessage(
                    "Elasticity/Locking remedy = B-bar projects div u over "
                    "each cell's Gauss points, but Method/Integration = " +
                    to_string(integration) +
                    ": use Method/Integration = gauss with it."));
      AssertThrow(!augmented_lagrangian.enabled || projected_dilatation,
                  dealii::ExcMessage(
                    "Elasticity/Incompressibility solve = augmented "
                    "Lagrangian iterates on B-bar's pressure: set "
                    "Elasticity/Locking remedy = B-bar (or B-bar + "
                    "incompatible modes), or Incompressibility solve = "
                    "B-bar matrix."));
      AssertThrow(dim >= 2,
                  dealii::ExcMessage(
                    "Elasticity needs Problem/Dimension = 2 or 3."));
      const auto check_material =
        [](const double E, const double nu, const std::string &where) {
          AssertThrow(E > 0,
                      dealii::ExcMessage(where + ": Young's modulus " +
                                         std::to_string(E) +
                                         " must be positive."));
          AssertThrow(nu < 0.5 && nu > -1,
                      dealii::ExcMessage(
                        where + ": Poisson ratio " + std::to_string(nu) +
                        " must lie in (-1, 0.5); 0.5 is incompressible (an "
                        "infinite lambda, which no displacement formulation "
                        "takes). Use at most 0.4999, with Elasticity/Locking "
                        "remedy = B-bar to avoid locking."));
        };
      check_material(youngs_modulus, poisson_ratio, "Elasticity");
      for (const double nu : poisson_sweep)
        check_material(youngs_modulus, nu, "Elasticity/Poisson ratio sweep");
      for (const auto &[id, m] : elastic_per_material)
        check_material(m.first,
                       m.second,
                       "Elasticity/Per material " + std::to_string(id));
      AssertThrow(!plane_stress || dim == 2,
                  dealii::ExcMessage("Elasticity/Model = plane stress is "
                                     "a 2D model."));
      AssertThrow(displacement_parts.empty() || !exact_displacement.empty() ||
                    !displacement_data.empty(),
                  dealii::ExcMessage(
                    "Elasticity/Displacement boundary ids are given but "
                    "neither Displacement data nor Exact displacement."));
      AssertThrow(!traction_from_exact || !exact_displacement.empty(),
                  dealii::ExcMessage("Elasticity/Traction from exact needs "
                                     "an Exact displacement."));
    }
  } // namespace Physics
} // namespace meshblend
