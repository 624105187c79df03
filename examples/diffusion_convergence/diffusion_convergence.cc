/*
 * Manufactured-solution convergence of the diffusion baselines (pure FEM and
 * pure EFG with penalty or Nitsche) on gmsh and deal.II meshes, with fitted
 * rates on the finest three levels, a deal.II ConvergenceTable, and checks
 * that make it a verification test.
 *
 * Sample runs:
 *   diffusion_convergence --case square --method fem --degree 2 --levels 4
 *   diffusion_convergence --case plate --method efg-nitsche --degree 1 \
 *       --mesh-dir build/meshes --expect-l2 2 --expect-h1 1
 *   diffusion_convergence --case seed-1d --method efg-nitsche   # u'' + x = 0
 *
 * Cases: square (gmsh unit square), plate (gmsh plate with a circular hole),
 * cube (gmsh unit cube), seed-1d (seed §7.1: u'' + x = 0 on [0, 1], u(0) = 0,
 * u'(1) = 0, exact x/2 - x^3/6), jump-1d (kappa = 1 | 4 across x = 0.5,
 * exact piecewise linear).
 */
#include <deal.II/base/convergence_table.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>

#include <meshblend/io/mesh_reader.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/postprocess/convergence_rate.h>
#include <meshblend/postprocess/solution_output.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

using namespace meshblend;

namespace
{
  struct Options
  {
    std::string  case_name  = "square";
    std::string  method     = "fem";
    std::string  mesh_dir   = "build/meshes";
    std::string  solver     = "auto";
    unsigned int degree     = 1;
    unsigned int levels     = 4;
    unsigned int quadrature = 0; // Gauss points per direction, 0: default
    double       expect_l2 = -1, expect_h1 = -1, tolerance = 0.2;
    double       max_boundary_error = -1, min_boundary_error = -1;
    double       max_l2      = -1;
    double       dilation    = 0; // 0: the space's default
    double       min_l2_rate = -1, min_h1_rate = -1;
    std::string  mesh_file;     // a user's .msh instead of the case's mesh
    std::string  output;        // directory for the finest level's VTU
    std::string  particle_file; // EFG particles from a file
    double       perturbation        = 0;
    unsigned int particle_refinement = 0;
    unsigned int max_iterations      = 5000;
    unsigned int fe_layers           = 1;
    bool         vci                 = false;
    unsigned int initial_refinement  = 0; // refinements before level 0
    double       nitsche             = 0; // 0: the documented default
    double       penalty             = 0;
  };

  /// The finest level of one method, for the side-by-side table.
  struct Summary
  {
    std::string                   method;
    unsigned long                 dofs = 0;
    double                        l2 = 0, h1 = 0, boundary = 0;
    double                        rate_l2 = 0, rate_h1 = 0;
    std::map<std::string, double> seconds;
  };
  std::vector<Summary> summaries;

  /// A parsed scalar expression with fourth-order numerical gradients.
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse(const std::string &expression)
  {
    auto f = std::make_unique<dealii::FunctionParser<dim>>(1, 0.0, 1e-4);
    const std::string vars = dim == 1 ? "x" : (dim == 2 ? "x,y" : "x,y,z");
    f->initialize(vars, expression, {{"pi", M_PI}});
    f->set_formula(dealii::AutoDerivativeFunction<dim>::FourthOrder);
    return f;
  }

  template <int dim>
  struct Case
  {
    std::string exact, source, kappa = "1", neumann = "0";
    std::set<dealii::types::boundary_id>         dirichlet, neumann_ids;
    std::map<dealii::types::material_id, double> kappa_per_material;
  };

  template <int dim>
  int
  run(const Options &o)
  {
    dealii::Triangulation<dim> coarse;
    Case<dim>                  c;
    std::string                mesh_path; // the case's gmsh mesh, if any
    const auto                 read_case_mesh = [&]() {
      if (mesh_path.empty())
        dealii::GridGenerator::subdivided_hyper_cube(coarse, 4, 0, 1, true);
      else
        IO::read_gmsh(mesh_path, coarse);
    };
    if (o.case_name == "two-materials")
      {
        // kappa = 1 | 4 by gmsh material id, u = 0 left, u = 1 right, zero
        // flux top and bottom: u = 1.6 x, then 0.8 + 0.4 (x - 0.5).
        mesh_path            = o.mesh_dir + "/two_materials.msh";
        c.exact              = "x < 0.5 ? 1.6*x : 0.8 + 0.4*(x - 0.5)";
        c.source             = "0";
        c.dirichlet          = {1, 2};
        c.neumann_ids        = {3};
        c.kappa_per_material = {{1, 1.0}, {2, 4.0}};
      }
    else if (o.case_name == "plate-linear")
      {
        // A linear solution on the unstructured plate: the patch test.
        mesh_path   = o.mesh_dir + "/plate_with_hole.msh";
        c.exact     = "1 + 2*x - 3*y";
        c.source    = "0";
        c.dirichlet = {1, 5};
      }
    else if (o.case_name == "square-linear")
      {
        // Dirichlet data in the FE space: FEM must match them to round-off.
        mesh_path   = o.mesh_dir + "/square.msh";
        c.exact     = "1 + 2*x - 3*y";
        c.source    = "0";
        c.dirichlet = {1, 2, 3, 4};
      }
    else if (o.case_name == "square" || o.case_name == "plate")
      {
        mesh_path =
          o.mesh_dir +
          (o.case_name == "square" ? "/square.msh" : "/plate_with_hole.msh");
        c.exact  = "sin(pi*x)*cos(pi*y) + x*y";
        c.source = "2*pi^2*sin(pi*x)*cos(pi*y)";
        if (o.case_name == "square")
          c.dirichlet = {1, 2, 3, 4};
        else
          c.dirichlet = {1, 5};
      }
    else if (o.case_name == "cube")
      {
        mesh_path   = o.mesh_dir + "/unit_cube.msh";
        c.exact     = "sin(pi*x)*sin(pi*y)*sin(pi*z)";
        c.source    = "3*pi^2*sin(pi*x)*sin(pi*y)*sin(pi*z)";
        c.dirichlet = {1};
      }
    else if (o.case_name == "seed-1d")
      {
        mesh_path.clear(); // a deal.II interval of 4 cells
        c.exact       = "x/2 - x^3/6";
        c.source      = "x";
        c.dirichlet   = {0};
        c.neumann_ids = {1};
      }
    else if (o.case_name == "jump-1d")
      {
        // kappa u' = 2 everywhere: u = 2x (x < 1/2), 1 + (x - 1/2)/2.
        mesh_path.clear(); // a deal.II interval of 4 cells
        c.exact     = "x < 0.5 ? 2*x : 1 + (x - 0.5)/2";
        c.source    = "0";
        c.kappa     = "x < 0.5 ? 1 : 4";
        c.dirichlet = {0, 1};
      }
    else
      AssertThrow(false, dealii::ExcMessage("Unknown --case " + o.case_name));
    if (!o.mesh_file.empty())
      {
        // The case's data on a mesh of the user's; the problem checks that
        // its boundary ids include the case's.
        coarse.clear();
        IO::read_gmsh(o.mesh_file, coarse);
      }
    else
      read_case_mesh();

    dealii::Triangulation<dim> triangulation;
    const auto                 exact  = parse<dim>(c.exact);
    const auto                 source = parse<dim>(c.source);
    const auto                 kappa  = parse<dim>(c.kappa);
    const auto                 h      = parse<dim>(c.neumann);

    Physics::DiffusionData<dim> data;
    data.kappa              = kappa.get();
    data.source             = source.get();
    data.dirichlet          = exact.get();
    data.exact              = exact.get();
    data.neumann            = h.get();
    data.dirichlet_ids      = c.dirichlet;
    data.neumann_ids        = c.neumann_ids;
    data.kappa_per_material = c.kappa_per_material;

    Physics::DiffusionSettings settings;
    settings.solver.type           = o.solver;
    settings.solver.max_iterations = o.max_iterations;
    settings.vci                   = o.vci;
    if (o.nitsche > 0)
      settings.weak_dirichlet.nitsche = o.nitsche;
    if (o.penalty > 0)
      settings.weak_dirichlet.penalty = o.penalty;
    settings.quadrature_points = o.quadrature;
    std::unique_ptr<Spaces::ApproximationSpace<dim>> space;
    if (o.method == "fem")
      settings.method = Physics::DirichletMethod::constraints;
    else if (o.method == "efg-nitsche")
      settings.method = Physics::DirichletMethod::nitsche;
    else if (o.method == "efg-penalty")
      settings.method = Physics::DirichletMethod::penalty;
    else if (o.method == "efg-lagrange")
      settings.method = Physics::DirichletMethod::lagrange;
    else if (o.method == "hybrid" || o.method == "hybrid-rkpm")
      settings.method = Physics::DirichletMethod::constraints;
    else
      AssertThrow(false,
                  dealii::ExcMessage("Unknown --method " + o.method +
                                     "; use fem, efg-nitsche, efg-penalty, "
                                     "efg-lagrange, hybrid or hybrid-rkpm"));

    dealii::ConvergenceTable      table;
    std::vector<double>           hs, l2s, h1s;
    double                        worst_boundary = 0, best_boundary = 1e300;
    std::map<std::string, double> last_seconds;
    std::vector<double>           boundaries;
    for (unsigned int level = 0; level < o.levels; ++level)
      {
        const auto mesh_start = std::chrono::steady_clock::now();
        triangulation.clear();
        triangulation.copy_triangulation(coarse);
        if constexpr (dim > 1)
          if (o.case_name == "plate" || o.case_name == "plate-linear")
            IO::attach_spherical_boundary(triangulation,
                                          5,
                                          dealii::Point<dim>());
        triangulation.refine_global(level + o.initial_refinement +
                                    (dim == 1 ? 1 : 0));
        const double mesh_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                        mesh_start)
            .count();
        if (o.method == "fem")
          space =
            std::make_unique<Spaces::FESpace<dim>>(triangulation, o.degree);
        else if (o.method.rfind("hybrid", 0) == 0)
          {
            Spaces::HybridSettings s;
            s.degree      = o.degree;
            s.dilation    = o.dilation;
            s.n_fe_layers = o.fe_layers;
            s.correction  = o.method == "hybrid-rkpm"
                              ? Meshfree::Correction::rkpm
                              : Meshfree::Correction::mls;
            auto hybrid =
              std::make_unique<Spaces::HybridSpace<dim>>(triangulation,
                                                         c.dirichlet,
                                                         s);
            const auto zones = hybrid->zone_counts();
            std::cerr << "  zones: " << zones[0] << " FE, " << zones[1]
                      << " transition, " << zones[2] << " meshfree cells; "
                      << hybrid->n_fe_dofs() << " FE DoFs, "
                      << hybrid->particles().size() << " particles\n";
            space = std::move(hybrid);
          }
        else
          {
            Spaces::EFGSettings s;
            s.degree              = o.degree;
            s.mapping_degree      = o.degree;
            s.dilation            = o.dilation;
            s.perturbation        = o.perturbation;
            s.particle_refinement = o.particle_refinement;
            s.particle_file       = o.particle_file;
            space = std::make_unique<Spaces::EFGSpace<dim>>(triangulation, s);
          }
        Physics::DiffusionProblem<dim> problem(triangulation,
                                               *space,
                                               data,
                                               settings);
        const auto                     r = problem.run();
        last_seconds                     = r.seconds;
        last_seconds["mesh"]             = mesh_seconds;
        if (!o.output.empty() && level + 1 == o.levels)
          {
            const auto start = std::chrono::steady_clock::now();
            Postprocess::write_vtu(triangulation,
                                   *space,
                                   problem.solution(),
                                   exact.get(),
                                   o.output + "/" + o.case_name + "_" +
                                     space->name() + ".vtu");
            last_seconds["output"] = std::chrono::duration<double>(
                                       std::chrono::steady_clock::now() - start)
                                       .count();
          }
        table.add_value("cells", r.n_cells);
        table.add_value("dofs", r.n_dofs);
        table.add_value("h", r.h);
        table.add_value("L2", r.l2);
        table.add_value("H1", r.h1);
        table.add_value("boundary max", r.boundary_max);
        table.add_value("iterations", r.solver.iterations);
        table.add_value("seconds", r.seconds.at("total"));
        hs.push_back(Postprocess::mean_cell_size(r.n_cells, dim));
        l2s.push_back(r.l2);
        h1s.push_back(r.h1);
        worst_boundary = std::max(worst_boundary, r.boundary_max);
        boundaries.push_back(r.boundary_max);
        best_boundary = std::min(best_boundary, r.boundary_max);
        std::cerr << "  level " << level << ": " << r.n_dofs << " DoFs, "
                  << r.solver.solver << " (" << r.solver.iterations
                  << " it., residual " << r.solver.residual << ")\n";
      }
    for (const char *column : {"L2", "H1", "boundary max"})
      {
        table.set_scientific(column, true);
        table.set_precision(column, 3);
      }
    table.set_scientific("h", true);
    table.set_precision("h", 3);
    table.set_precision("seconds", 3);
    table.evaluate_convergence_rates(
      "L2", "cells", dealii::ConvergenceTable::reduction_rate_log2, dim);
    table.evaluate_convergence_rates(
      "H1", "cells", dealii::ConvergenceTable::reduction_rate_log2, dim);
    std::cout << o.case_name << ", " << space->name() << ", " << dim << "D\n";
    table.write_text(std::cout, dealii::TableHandler::org_mode_table);
    std::cout << "seconds per phase on the finest level:";
    for (const auto &[phase, seconds] : last_seconds)
      std::cout << "  " << phase << " " << std::setprecision(3) << seconds;
    std::cout << '\n';

    bool       ok     = true;
    const auto expect = [&ok](const bool condition, const std::string &what) {
      std::cout << (condition ? "PASS " : "FAIL ") << what << '\n';
      ok = ok && condition;
    };
    Summary summary{space->name() + (o.method.rfind("efg-", 0) == 0
                                       ? o.method.substr(3)
                                       : ""),
                    space->n_dofs(),
                    l2s.back(),
                    h1s.back(),
                    boundaries.back(),
                    0,
                    0,
                    last_seconds};
    if (o.levels >= 2)
      {
        const double rl2 = Postprocess::fitted_rate(hs, l2s);
        const double rh1 = Postprocess::fitted_rate(hs, h1s);
        summary.rate_l2  = rl2;
        summary.rate_h1  = rh1;
        std::cout << std::fixed << std::setprecision(2)
                  << "fitted rates (finest three levels or fewer): L2 " << rl2
                  << ", H1 " << rh1 << std::scientific << '\n';
        if (o.expect_l2 > 0)
          expect(std::abs(rl2 - o.expect_l2) <= o.tolerance,
                 "L2 rate within " + std::to_string(o.tolerance) + " of " +
                   std::to_string(o.expect_l2));
        if (o.expect_h1 > 0)
          expect(std::abs(rh1 - o.expect_h1) <= o.tolerance,
                 "H1 rate within " + std::to_string(o.tolerance) + " of " +
                   std::to_string(o.expect_h1));
        if (o.min_l2_rate > 0)
          expect(rl2 >= o.min_l2_rate,
                 "L2 rate >= " + std::to_string(o.min_l2_rate));
        if (o.min_h1_rate > 0)
          expect(rh1 >= o.min_h1_rate,
                 "H1 rate >= " + std::to_string(o.min_h1_rate));
      }
    summaries.push_back(summary);
    if (o.max_boundary_error >= 0)
      expect(worst_boundary <= o.max_boundary_error,
             "Dirichlet boundary error <= " +
               std::to_string(o.max_boundary_error));
    if (o.min_boundary_error >= 0)
      expect(best_boundary >= o.min_boundary_error,
             "Dirichlet boundary error visibly non-zero (>= " +
               std::to_string(o.min_boundary_error) + ")");
    if (o.max_l2 >= 0)
      expect(l2s.back() <= o.max_l2,
             "finest L2 error <= " + std::to_string(o.max_l2));
    return ok ? 0 : 1;
  }
} // namespace

namespace
{
  /// The side-by-side table of --compare; where FEM and the hybrid of the
  /// same degree both ran, checks that their Dirichlet boundary errors are
  /// equal (both are the FE interpolation error of g).
  int
  print_comparison()
  {
    std::cout << "\ncomparison on the finest level\n"
              << "| method | DoFs | L2 | H1 | boundary max | L2 rate | H1 rate "
                 "| assembly s | solve s | total s |\n";
    for (const auto &r : summaries)
      {
        const auto at = [&r](const char *phase) {
          const auto it = r.seconds.find(phase);
          return it == r.seconds.end() ? 0.0 : it->second;
        };
        std::cout << std::scientific << std::setprecision(3) << "| " << r.method
                  << " | " << r.dofs << " | " << r.l2 << " | " << r.h1 << " | "
                  << r.boundary << " | " << std::fixed << std::setprecision(2)
                  << r.rate_l2 << " | " << r.rate_h1 << " | "
                  << std::setprecision(3) << at("assembly") << " | "
                  << at("solve") << " | " << at("total") << " |\n";
      }
    int status = 0;
    for (const auto &fem : summaries)
      for (const auto &hybrid : summaries)
        if (fem.method.rfind("fem-q", 0) == 0 &&
            hybrid.method.rfind("hybrid-q", 0) == 0 &&
            fem.method.substr(5, 1) == hybrid.method.substr(8, 1))
          {
            const bool equal = std::abs(fem.boundary - hybrid.boundary) <=
                               1e-10 * std::max(fem.boundary, 1e-300);
            std::cout << (equal ? "PASS " : "FAIL ") << hybrid.method
                      << " Dirichlet boundary error equals " << fem.method
                      << "'s (the FE interpolation error of g)\n";
            status |= equal ? 0 : 1;
          }
    return status;
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      Options                                  o;
      std::string                              compare;
      std::map<std::string, std::string *>     text{{"--case", &o.case_name},
                                                {"--method", &o.method},
                                                {"--mesh-dir", &o.mesh_dir},
                                                {"--solver", &o.solver},
                                                {"--mesh-file", &o.mesh_file},
                                                {"--output", &o.output},
                                                {"--compare", &compare},
                                                {"--particle-file",
                                                     &o.particle_file}};
      std::map<std::string, double *>          numbers{
        {"--expect-l2", &o.expect_l2},
        {"--expect-h1", &o.expect_h1},
        {"--tolerance", &o.tolerance},
        {"--max-boundary-error", &o.max_boundary_error},
        {"--min-boundary-error", &o.min_boundary_error},
        {"--max-l2", &o.max_l2},
        {"--dilation", &o.dilation},
        {"--perturbation", &o.perturbation},
        {"--nitsche", &o.nitsche},
        {"--penalty", &o.penalty},
        {"--min-l2-rate", &o.min_l2_rate},
        {"--min-h1-rate", &o.min_h1_rate}};
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          AssertThrow(i + 1 < argc,
                      dealii::ExcMessage("Option " + arg + " needs a value."));
          const std::string value = argv[++i];
          if (text.count(arg))
            *text[arg] = value;
          else if (numbers.count(arg))
            *numbers[arg] = std::stod(value);
          else if (arg == "--degree")
            o.degree = std::stoi(value);
          else if (arg == "--quadrature")
            o.quadrature = std::stoi(value);
          else if (arg == "--particle-refinement")
            o.particle_refinement = std::stoi(value);
          else if (arg == "--initial-refinement")
            o.initial_refinement = std::stoi(value);
          else if (arg == "--vci")
            o.vci = (value == "on" || value == "true" || value == "1");
          else if (arg == "--fe-layers")
            o.fe_layers = std::stoi(value);
          else if (arg == "--max-iterations")
            o.max_iterations = std::stoi(value);
          else if (arg == "--levels")
            o.levels = std::stoi(value);
          else
            AssertThrow(false, dealii::ExcMessage("Unknown option " + arg));
        }
      std::vector<std::string> methods{o.method};
      if (!compare.empty())
        {
          methods.clear();
          std::istringstream list(compare);
          for (std::string m; std::getline(list, m, ',');)
            methods.push_back(m);
        }
      int status = 0;
      for (const auto &m : methods)
        {
          o.method = m;
          if (o.case_name == "seed-1d" || o.case_name == "jump-1d")
            status |= run<1>(o);
          else if (o.case_name == "cube")
            status |= run<3>(o);
          else
            status |= run<2>(o);
        }
      if (methods.size() > 1)
        status |= print_comparison();
      return status;
    }
  catch (const std::exception &e)
    {
      std::cerr << "\ndiffusion_convergence failed:\n" << e.what() << '\n';
      return 1;
    }
}
