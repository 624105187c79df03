#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/method_parameters.h>
#include <meshblend/app/methods.h>
#include <meshblend/io/parameters.h>
#include <meshblend/meshfree/kernel.h>
#include <meshblend/physics/cell_integration.h>

#include <climits>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// Method/VCI, Integration and the parameters of its schemes.
      void
      declare_integration_parameters(dealii::ParameterHandler &prm,
                                     const MethodParameters   &defaults)
      {
        using namespace dealii::Patterns;
        using IO::declare;
        declare(prm,
                "VCI",
                IO::parameter_text(defaults.vci),
                Bool(),
                "Variationally consistent integration to the degree of the "
                "method (linear or quadratic patch test exact on any cells; "
                "fem, hybrid, hybrid-rkpm, efg-nitsche, efg-penalty).");
        declare(
          prm,
          "Integration",
          Physics::to_string(defaults.integration.scheme),
          Selection(Physics::integration_scheme_names()),
          "How meshfree cells are integrated (FE cells keep Gauss "
          "points): gauss (Gauss points on the background cells), "
          "nodal (direct nodal integration: the particles with their "
          "nodal volumes; fast and unstable), stress points (the "
          "particles with half their volumes and the face centres of "
          "the cells with the other half), scni (stabilized conforming "
          "nodal integration: gradients smoothed over the sub-cells "
          "that make up the particles' dual cells; the linear patch "
          "test holds without VCI; with VCI nodal and stress points pass it "
          "too), nodal + least squares (nodal integration stabilised by the "
          "squared strong residual at the particles, Beissel & Belytschko; "
          "its weight is Method/Least squares factor). Degree 1.");
        declare(
          prm,
          "Least squares factor",
          IO::parameter_text(defaults.integration.least_squares_factor),
          Double(0, 1e3),
          "Integration = nodal + least squares: the dimensionless factor "
          "alpha of the term alpha h^2 / c (R(u), R(v)) at each particle, "
          "with R the strong residual, h the particle's spacing (nodal "
          "volume^(1/dim)) and c the leading coefficient (conductivity, "
          "lambda + 2 mu, speed^2). 0 gives direct nodal integration.");
        declare(
          prm,
          "SCNI stabilisation",
          IO::parameter_text(defaults.integration.scni_stabilisation),
          Double(0, 1),
          "Integration = scni: the weight beta of the sub-cell gradients' "
          "deviation from their cell's mean (Puso et al. 2008, the cell as "
          "representative domain). 1: gradients smoothed over each "
          "sub-cell; 0: one gradient per cell, which leaves hourglass "
          "modes; the patch test holds for every beta.");
      }
    } // namespace



    void
    MethodParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const MethodParameters defaults;
      prm.enter_subsection("Method");
      // Declared as text: methods holds it parsed, with Degree.
      declare(prm,
              "Compare",
              "hybrid",
              List(Selection(method_names()), 1),
              methods_documentation());
      declare(prm,
              "Degree",
              IO::parameter_text(MethodChoice().degree),
              Integer(1, 3),
              "FE_Q degree and degree of the particle basis (3: FEM only).");
      declare(prm,
              "Dilation",
              IO::parameter_text(defaults.dilation),
              Double(0),
              "Support radius over local particle spacing. 0: the default "
              "(2.5 for degree 1, 3.5 for degree 2).");
      declare(prm,
              "Interior dilation",
              IO::parameter_text(defaults.interior_dilation),
              Double(0),
              "Hybrid: the dilation of the particles whose supports reach no "
              "transition cell (between 1 and Dilation); they need not "
              "bridge the FE band, and a smaller support lets CG + AMG "
              "converge in fewer iterations. 0: Dilation everywhere.");
      declare(prm,
              "Kernel",
              defaults.kernel,
              Selection(Meshfree::kernel_type_names()),
              "Weight function of the particles.");
      declare(prm,
              "Support shape",
              defaults.support_shape,
              Selection("ball|box"),
              "Shape of the particle supports.");
      declare(prm,
              "FE layers",
              IO::parameter_text(defaults.fe_layers),
              Integer(1, 20),
              "Layers of FE cells along the Dirichlet boundary (hybrid).");
      declare(prm,
              "FE band width",
              IO::parameter_text(defaults.fe_band_width),
              Double(0),
              "Hybrid: the cells whose centre is closer than this to the "
              "Dirichlet boundary are FE cells too, on every level, so that "
              "the FE band keeps its size under refinement and the hybrid "
              "converges at the rates of its parts. 0: only the FE layers "
              "(a band that narrows with h).");
      declare(prm,
              "FE band at interfaces",
              IO::parameter_text(defaults.fe_band_at_interfaces),
              Bool(),
              "Hybrid: faces between cells of different material id (gmsh "
              "physical regions) seed the FE band as Dirichlet faces do, "
              "with the same FE layers and FE band width, so that FE "
              "functions carry the kink of u at a coefficient jump (smooth "
              "particle functions cannot).");
      declare(prm,
              "FE band degree",
              IO::parameter_text(defaults.fe_band_degree),
              Integer(0, 2),
              "Hybrid: FE_Q degree of the band, and degree of the mapping of "
              "every cell (curved boundaries), independent of the particles' "
              "degree; at least the method's degree, whose polynomials the "
              "hybrid reproduces. 0: the method's degree.");
      declare_integration_parameters(prm, defaults);
      declare(prm,
              "Quadrature points",
              IO::parameter_text(defaults.quadrature_points),
              Integer(0, 20),
              "Gauss points per direction on the cells; 0: the space's "
              "default.");
      prm.leave_subsection();
      prm.enter_subsection("Solver");
      declare(prm,
              "Assembly threads",
              IO::parameter_text(defaults.assembly_threads),
              Integer(0, 1),
              "0: assemble cell by cell through WorkStream on deal.II's "
              "thread pool (every core, or DEAL_II_NUM_THREADS); 1: "
              "assemble serially. The matrix is the same either way.");
      declare(prm,
              "Kept shape data MiB",
              IO::parameter_text(defaults.kept_shape_data_mib),
              Integer(0, 1 << 20),
              "With Method/VCI: at most this many MiB of the shape functions "
              "that VCI's pass over the cells evaluates are kept for the "
              "assembly, which asks for the same points (cells beyond the "
              "bound are evaluated again). Freed after the assembly, before "
              "the solve. 0 keeps nothing.");
      prm.leave_subsection();
    }



    void
    MethodParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      using IO::id_map;
      using IO::id_set;
      prm.enter_subsection("Method");
      const unsigned int degree = prm.get_integer("Degree");
      methods.clear();
      for (const auto &item :
           dealii::Utilities::split_string_list(prm.get("Compare")))
        {
          const auto   colon = item.find(':');
          MethodChoice m{item.substr(0, colon), degree};
          if (colon != std::string::npos)
            m.degree = dealii::Utilities::string_to_int(item.substr(colon + 1));
          methods.push_back(m);
        }
      dilation              = prm.get_double("Dilation");
      kernel                = prm.get("Kernel");
      support_shape         = prm.get("Support shape");
      fe_layers             = prm.get_integer("FE layers");
      fe_band_width         = prm.get_double("FE band width");
      fe_band_at_interfaces = prm.get_bool("FE band at interfaces");
      fe_band_degree        = prm.get_integer("FE band degree");
      interior_dilation     = prm.get_double("Interior dilation");
      vci                   = prm.get_bool("VCI");
      quadrature_points     = prm.get_integer("Quadrature points");
      integration.scheme =
        Physics::parse_integration_scheme(prm.get("Integration"));
      integration.least_squares_factor = prm.get_double("Least squares factor");
      integration.scni_stabilisation   = prm.get_double("SCNI stabilisation");
      prm.leave_subsection();
      prm.enter_subsection("Solver");
      assembly_threads    = prm.get_integer("Assembly threads");
      kept_shape_data_mib = prm.get_integer("Kept shape data MiB");
      prm.leave_subsection();
    }
  } // namespace App
} // namespace meshblend
