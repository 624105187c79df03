#ifndef meshblend_app_method_parameters_h
#define meshblend_app_method_parameters_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <meshblend/meshfree/kernel.h>
#include <meshblend/physics/cell_integration.h>
#include <meshblend/spaces/particle_settings.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// One entry of Method/Compare: a method and the degree it runs with.
    struct MethodChoice
    {
      /// A name of the method table (App::method_table()).
      std::string  name;
      unsigned int degree = 1;
    };

    /// Method/* (without the weak Dirichlet parameters, which
    /// Boundary::WeakDirichletSettings declares) and Solver/Assembly threads:
    /// the methods to compare and how their spaces and integrals are built.
    struct MethodParameters
    {
      /// Method/Compare, an entry without ":degree" at Method/Degree (whose
      /// default is MethodChoice's). No initialiser: Compare's default is the
      /// text of its declaration.
      std::vector<MethodChoice> methods;
      double                    dilation = 0; ///< 0: the space's default
      double interior_dilation = 0; ///< hybrid; 0: Dilation everywhere
      /// The library's default (Spaces::ParticleSettings), by name.
      std::string kernel =
        Meshfree::to_string(Spaces::ParticleSettings().kernel);
      std::string  support_shape         = "ball";
      unsigned int fe_layers             = 1;
      double       fe_band_width         = 0;     ///< 0: layers only
      bool         fe_band_at_interfaces = false; ///< FE band at interfaces
      unsigned int fe_band_degree        = 0;     ///< 0: the method's degree
      bool         vci                   = false;
      unsigned int quadrature_points     = 0; ///< 0: default
      /// Method/Integration and Method/Least squares factor.
      Physics::IntegrationSettings integration;
      /// Solver/Assembly threads: 1 assembles serially, 0 through WorkStream.
      unsigned int assembly_threads = 0;
      /// Solver/Kept shape data MiB: VCI's shape data kept for the assembly.
      unsigned int kept_shape_data_mib = 1024;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace App
} // namespace meshblend

#endif
