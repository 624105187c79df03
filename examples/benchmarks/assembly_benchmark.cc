/*
 * Assembly cost, side by side on one mesh: FEM Q1 and Q2, the hybrid
 * Q1 + 1 and Q2 + 2, and EFG of both degrees with Gauss points, then the
 * degree-1 hybrid and EFG with SCNI and EFG with direct nodal,
 * stress-point and nodal + least-squares integration (Method/Integration;
 * the last evaluates second derivatives at the particles), each assembled
 * serially and through WorkStream on every thread of the pool, for the
 * diffusion problem on the unit square with Dirichlet data on the whole
 * boundary.
 *
 * Per method it reports the assembly seconds (serial and threaded), the
 * seconds per integration point, its ratio to FEM Q2's, the seconds per
 * DoF over FEM Q1's, and the threaded speed-up, into CSV. "Assembly" includes
 * the shape functions and the neighbour search, which the meshfree spaces
 * compute during assembly.
 *
 * Sample runs:
 *   assembly_benchmark                              # 128 x 128 cells
 *   assembly_benchmark --cells 16 --csv out.csv     # the smoke test
 *   assembly_benchmark --only efg-nitsche:1:scni    # one method (and FEM)
 *   assembly_benchmark --dilation 1.6               # smaller supports
 *
 * Each time is the best of --repeats runs (3). Timings are wall-clock and
 * machine dependent: a benchmark, not a test; the smoke test only checks
 * that it runs and writes its CSV.
 */
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <meshblend/app/methods.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

using namespace meshblend;

namespace
{
  struct Method
  {
    std::string                name;
    unsigned int               degree;
    Physics::IntegrationScheme integration = Physics::IntegrationScheme::gauss;
  };

  /// The kernel of the benchmark's figures (the default until the Wendland
  /// C2 kernel replaced it); the cost per point hardly depends on it.
  constexpr Meshfree::KernelType kernel = Meshfree::KernelType::cubic_spline;

  /// --dilation: the meshfree supports (0: the degree's default).
  double dilation = 0;

  /// The space of @p m as the method table describes it.
  std::unique_ptr<Spaces::ApproximationSpace<2>>
  make_space(const Method &m, const dealii::Triangulation<2> &tria)
  {
    const auto &row = App::find_method(m.name);
    if (row.space == App::SpaceKind::fe)
      return std::make_unique<Spaces::FESpace<2>>(tria, m.degree);
    if (row.space == App::SpaceKind::hybrid)
      {
        Spaces::HybridSettings s;
        s.degree     = m.degree;
        s.correction = row.correction;
        s.kernel     = kernel;
        s.dilation   = dilation;
        return std::make_unique<Spaces::HybridSpace<2>>(
          tria, std::set<dealii::types::boundary_id>{0}, s);
      }
    Spaces::EFGSettings s;
    s.degree     = m.degree;
    s.correction = row.correction;
    s.kernel     = kernel;
    s.dilation   = dilation;
    return std::make_unique<Spaces::EFGSpace<2>>(tria, s);
  }

  /// The best assembly seconds of @p repeats runs with @p threads.
  double
  assembly_seconds(const Method                   &m,
                   const dealii::Triangulation<2> &tria,
                   const unsigned int              threads,
                   const unsigned int              repeats,
                   unsigned long                  &n_points,
                   unsigned long                  &n_dofs,
                   double                         &shape_seconds)
  {
    const dealii::Functions::ConstantFunction<2> one(1.);
    const dealii::Functions::ZeroFunction<2>     zero;
    Physics::DiffusionData<2>                    data;
    data.source        = &one;
    data.dirichlet     = &zero;
    data.dirichlet_ids = {0};
    Physics::DiffusionSettings settings;
    settings.method             = App::find_method(m.name).dirichlet;
    settings.threads            = threads;
    settings.integration.scheme = m.integration;
    double best                 = std::numeric_limits<double>::max();
    for (unsigned int r = 0; r < repeats; ++r)
      {
        const auto                   space = make_space(m, tria);
        Physics::DiffusionProblem<2> problem(tria, *space, data, settings);
        const auto                   results = problem.assemble_only();
        if (results.seconds.at("assembly") < best)
          {
            best          = results.seconds.at("assembly");
            shape_seconds = results.seconds.count("shape functions")
                              ? results.seconds.at("shape functions")
                              : 0.;
          }
        // Points per cell: Gauss points, or those of the scheme (SCNI:
        // the 2^dim smoothing domains; nodal: one per particle).
        const unsigned long nq = space->default_quadrature_points();
        n_points = m.integration == Physics::IntegrationScheme::gauss
                     ? tria.n_active_cells() * nq * nq
                   : m.integration == Physics::IntegrationScheme::scni
                     ? 4 * tria.n_active_cells()
                     : space->n_dofs() - space->n_fe_dofs();
        n_dofs   = results.n_dofs;
      }
    return best;
  }
} // namespace



int
main(int argc, char **argv)
{
  try
    {
      // Every core (divided among the ranks of a node): the threaded runs
      // use the whole pool, the serial ones the assembly's serial path.
      dealii::Utilities::MPI::MPI_InitFinalize mpi(
        argc, argv, dealii::numbers::invalid_unsigned_int);
      unsigned int cells   = 128;
      unsigned int repeats = 3;
      std::string  csv     = "output/benchmarks/assembly_benchmark.csv";
      std::string  only;
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--cells" && i + 1 < argc)
            cells = std::stoi(argv[++i]);
          else if (arg == "--repeats" && i + 1 < argc)
            repeats = std::max(1, std::stoi(argv[++i]));
          else if (arg == "--csv" && i + 1 < argc)
            csv = argv[++i];
          else if (arg == "--only" && i + 1 < argc)
            only = argv[++i];
          else if (arg == "--dilation" && i + 1 < argc)
            dilation = std::stod(argv[++i]);
          else
            {
              std::cerr << "usage: assembly_benchmark [--cells N] "
                           "[--repeats R] [--csv FILE] [--only "
                           "METHOD:DEGREE:INTEGRATION]\n";
              return 2;
            }
        }
      dealii::Triangulation<2> tria;
      dealii::GridGenerator::subdivided_hyper_cube(tria, cells);
      const unsigned int threads = dealii::MultithreadInfo::n_threads();

      using Physics::IntegrationScheme;
      const std::vector<Method> methods = {
        {"fem", 1},
        {"fem", 2},
        {"hybrid", 1},
        {"hybrid", 2},
        {"efg-nitsche", 1},
        {"efg-nitsche", 2},
        {"hybrid", 1, IntegrationScheme::scni},
        {"efg-nitsche", 1, IntegrationScheme::scni},
        {"efg-nitsche", 1, IntegrationScheme::nodal},
        {"efg-nitsche", 1, IntegrationScheme::stress_points},
        {"efg-nitsche", 1, IntegrationScheme::nodal_least_squares}};
      std::ostringstream table;
      table << "method,degree,integration,cells,dofs,quadrature_points,"
               "serial_seconds,shape_function_seconds,threaded_seconds,"
               "threads,speedup,seconds_per_point,per_point_over_fem_q2,"
               "per_dof_over_fem_q1\n";
      double fem_q2_per_point = 0, fem_q1_per_dof = 0;
      std::cout << "assembly on " << cells << " x " << cells << " cells, "
                << threads << " threads, best of " << repeats << '\n';
      for (const auto &m : methods)
        {
          // FEM Q1 and Q2 always run: the ratios are taken against them.
          const std::string id = m.name + ':' + std::to_string(m.degree) + ':' +
                                 Physics::to_string(m.integration);
          if (!only.empty() && m.name != "fem" && id != only)
            continue;
          unsigned long n_points = 0, n_dofs = 0;
          double        shape = 0, shape_threaded = 0;
          const double  serial =
            assembly_seconds(m, tria, 1, repeats, n_points, n_dofs, shape);
          const double threaded = assembly_seconds(
            m, tria, 0, repeats, n_points, n_dofs, shape_threaded);
          const double per_point = serial / n_points;
          if (m.name == "fem" && m.degree == 2)
            fem_q2_per_point = per_point;
          const double per_dof = serial / n_dofs;
          if (m.name == "fem" && m.degree == 1)
            fem_q1_per_dof = per_dof;
          std::ostringstream row;
          row << m.name << ',' << m.degree << ','
              << Physics::to_string(m.integration) << ','
              << tria.n_active_cells() << ',' << n_dofs << ',' << n_points
              << ',' << serial << ',' << shape << ',' << threaded << ','
              << threads << ',' << serial / threaded << ',' << per_point << ','
              << (fem_q2_per_point > 0 ? per_point / fem_q2_per_point : 0.)
              << ',' << per_dof / fem_q1_per_dof << '\n';
          table << row.str();
          std::cout << std::setw(7) << m.name << ' ' << m.degree << ' '
                    << Physics::to_string(m.integration) << ": serial "
                    << serial << " s (shape functions " << shape << " s), "
                    << threads << " threads " << threaded << " s (x"
                    << std::setprecision(3) << serial / threaded << "), "
                    << per_point * 1e9 << " ns per point"
                    << (fem_q2_per_point > 0
                          ? ", " +
                              std::to_string(per_point / fem_q2_per_point) +
                              " x FEM Q2"
                          : std::string())
                    << ", " << per_dof / fem_q1_per_dof << " x FEM Q1 per DoF"
                    << '\n';
        }
      IO::write_file_atomically(csv, table.str());
      std::cout << "Wrote " << csv << '\n';
    }
  catch (const std::exception &e)
    {
      std::cerr << "assembly_benchmark: " << e.what() << '\n';
      return 2;
    }
  return 0;
}
