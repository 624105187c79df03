#ifndef meshblend_app_scene_h
#define meshblend_app_scene_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <ostream>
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
      /// fem, efg-nitsche, efg-penalty, efg-lagrange, hybrid, hybrid-rkpm.
      std::string  name;
      unsigned int degree = 1;
    };

    /**
     * A scene: everything one run of the meshblend program needs, read from
     * a deal.II parameter file. Every entry is declared with a pattern, so
     * that an unknown entry or a value out of range is an error naming the
     * line and what is allowed (ParameterHandler does that); the checks that
     * relate several entries are in check().
     */
    struct Scene
    {
      // Problem
      unsigned int dimension = 2;
      std::string  title;
      /// "diffusion" or "elasticity".
      std::string equation = "diffusion";

      // Mesh
      /// A gmsh .msh file, or empty for the deal.II generator below.
      std::string  mesh_file;
      std::string  generator              = "hyper_cube";
      unsigned int generator_subdivisions = 4;
      double       generator_left = 0, generator_right = 1;
      /// hyper_rectangle: corners and cells per direction.
      std::vector<double>       lower_corner, upper_corner;
      std::vector<unsigned int> rectangle_subdivisions;
      unsigned int              initial_refinement = 0;
      double                    grading            = 0;
      unsigned int              refinements        = 1; ///< number of levels
      std::set<unsigned int>    spherical_boundary_ids;
      std::vector<double>       spherical_center;

      // Equation: -div(kappa grad u) + c u = f, u = g, kappa du/dn = h.
      std::map<std::string, double>  constants;
      std::string                    exact_solution;
      std::string                    right_hand_side = "0";
      std::string                    diffusion       = "1";
      std::string                    reaction        = "0";
      std::string                    dirichlet_data; ///< empty: the exact one
      std::string                    neumann_data = "0";
      std::set<unsigned int>         dirichlet_ids, neumann_ids;
      std::map<unsigned int, double> diffusion_per_material,
        reaction_per_material;

      // Elasticity: -div sigma(u) = b, u_c = g_c on the displacement parts
      // (the listed components), sigma n = t on the traction parts.
      double              youngs_modulus = 1, poisson_ratio = 0.3;
      std::vector<double> poisson_sweep; ///< one run per value when given
      bool                plane_stress = false;
      /// material id -> (E, nu)
      std::map<unsigned int, std::pair<double, double>> elastic_per_material;
      /// dim expressions each, separated by ';' (empty: zero / the exact).
      std::string exact_displacement, body_force, displacement_data,
        traction_data;
      bool traction_from_exact = false;
      /// boundary id -> fixed components (x, y, z)
      std::map<unsigned int, std::vector<bool>> displacement_parts;
      std::set<unsigned int>                    traction_ids;

      // Wave: u_tt = c^2 lap u, u = 0 on the fixed parts (Equation/Dirichlet
      // boundary ids), free (du/dn = 0) on the rest of the boundary.
      double              wave_speed           = 1;
      std::string         initial_displacement = "0", initial_velocity = "0";
      std::string         wave_exact; ///< in x (y, z) and t; empty: none
      double              end_time = 1, time_step = 0, cfl = 0.5;
      unsigned int        time_refinements    = 0;
      unsigned int        n_steps             = 0; ///< 0: from end_time
      std::string         mass                = "consistent";
      bool                allow_unstable      = false;
      double              energy_growth_bound = 10;
      unsigned int        output_every = 0, energy_every = 1;
      double              smoothing = 0.1;
      std::vector<double> profile_times;
      unsigned int        power_iterations = 20000;

      // Method
      std::vector<MethodChoice> methods;
      double                    dilation      = 0; ///< 0: the space's default
      std::string               kernel        = "cubic spline";
      std::string               support_shape = "ball";
      unsigned int              fe_layers     = 1;
      double                    fe_band_width = 0; ///< 0: layers only
      double                    penalty       = 1e4;
      double                    nitsche       = 100;
      bool                      vci           = false;
      unsigned int              quadrature_points = 0; ///< 0: default

      // Particles (EFG)
      unsigned int particle_refinement = 0;
      double       perturbation        = 0;
      unsigned int seed                = 1;
      std::string  particle_file;

      // Solver
      std::string  solver                    = "auto";
      std::string  direct_solver             = "mumps";
      unsigned int amg_sweeps                = 2;
      double       amg_aggregation_threshold = 1e-4;
      bool         amg_details               = false;
      double       tolerance                 = 1e-12;
      unsigned int max_iterations            = 5000;
      unsigned int assembly_threads          = 0;

      // Output
      std::string                      output_directory = "output";
      bool                             vtu              = true;
      unsigned int                     subdivisions     = 2;
      std::vector<std::vector<double>> probe_points;
      std::string                      probe_file;
      unsigned int                     timing_repeats   = 1;
      bool                             error_vs_runtime = false;

      // Expectations (negative: not checked)
      double expected_l2_rate = -1, expected_h1_rate = -1, rate_tolerance = 0.2;
      double min_l2_rate = -1, min_h1_rate = -1;
      /// Every method's rates within the tolerance of p + 1 (L2) and p (H1).
      bool   optimal_rates = false;
      double max_l2_error = -1, max_h1_error = -1;
      double max_boundary_error = -1, min_boundary_error = -1;
      double max_overshoot              = -1;
      bool   hybrid_boundary_equals_fem = false;
      double max_probe_error            = -1;
      double max_probe_stress_error     = -1;
      double min_probe_stress_rate      = -1;
      double expected_time_rate = -1, min_time_rate = -1, max_energy_drift = -1;
      bool   smoothing_reduces_oscillation = false;

      /// The directory relative file names are looked up in first.
      std::string scene_directory = ".";

      /// Declares every entry, with its pattern and documentation.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this scene.
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /// Checks that relate several entries; throws saying what to change.
      void
      check() const;
    };

    /// The default scene (the README's main job) as parameter-file text.
    std::string
    default_scene_text();

    /// The names accepted in Method/Compare, '|'-separated.
    std::string
    method_names();

    /**
     * Parses a scene file (or the default scene when @p filename is empty),
     * then applies each "Section/Entry=value" of @p overrides. Errors name
     * the file, the line, the entry and the allowed values.
     */
    Scene
    read_scene(const std::string              &filename,
               const std::vector<std::string> &overrides);

    /**
     * Prints every entry of the scene (its values after @p overrides, with
     * documentation and allowed values) as a parameter file that reads back
     * as the same scene.
     */
    void
    print_scene_parameters(const std::string              &filename,
                           const std::vector<std::string> &overrides,
                           std::ostream                   &out);
  } // namespace App
} // namespace meshblend

#endif
