/*
 * The meshblend program: runs a scene (a deal.II parameter file) or the
 * built-in default scene. `meshblend --help` explains the usage.
 */
#include <deal.II/base/mpi.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/error_message.h>
#include <meshblend/io/progress.h>

#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

namespace
{
  const char *usage = R"(usage:
  meshblend [SCENE.prm] [--set "Section/Entry=value"]... [--output DIR] [--quiet]
  meshblend --print-parameters [SCENE.prm] [--set ...]
  meshblend --help

Runs a scene: a deal.II parameter file that states the mesh, the equation
(-div(kappa grad u) + c u = f, u = g on the Dirichlet ids, kappa du/dn = h
on the Neumann ids, all as muparser expressions in x, y, z), the methods to
compare (fem, efg-nitsche, efg-penalty, efg-lagrange, hybrid, hybrid-rkpm,
hybrid-bridging, ..., each optionally with :degree; --print-parameters lists
them all), the number of refinement levels, the outputs and the expectations
that make the scene a test. Without SCENE.prm the built-in default scene
runs: the bridging-scale hybrid against pure FEM and EFG-Nitsche on the gmsh
plate with a hole, four levels, into ./output.

  --set "Section/Entry=value"   changes one entry after the scene file is
                                read (repeatable), e.g. --set Mesh/Refinements=3
  --output DIR                  output directory (overrides Output/Directory)
  --quiet                       no progress on stderr (also silent when
                                stderr is not a terminal)
  --print-parameters            prints every entry of the scene with its value,
                                documentation and allowed values, as a scene
                                file that reads back; runs nothing
  --help                        this text

Outputs in the output directory (each written atomically, so a failed run
leaves an earlier result as it was): summary.json (every method and level:
DoFs, zones, errors, solver, condition numbers, seconds per phase),
convergence.csv (with more than one level), probes.csv (with Output/Probe
points), error_vs_runtime.{csv,png} (with Output/Error vs runtime plot), and
for ParaView one VTU per method and level (u_h, error, material id, zone),
a PVD per method and the particles of the finest level.

Exit status: 0 when the scene ran and every expectation holds, 1 when an
expectation fails, 2 on bad input or a failed solve (the message says what
to change).
)";
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(
    argc, argv, dealii::numbers::invalid_unsigned_int);
  // Under mpirun every rank runs the scene; rank 0 speaks and writes.
  // (A stream buffer that accepts and drops everything: the stream stays
  // good, so writers that check it do not fail.)
  struct Discard : std::streambuf
  {
    int
    overflow(int c) override
    {
      return c;
    }
  };
  static Discard silent;
  if (!meshblend::IO::is_output_rank())
    {
      std::cout.rdbuf(&silent);
      meshblend::IO::Progress::set_enabled(false);
    }
  try
    {
      std::string                scene_file;
      std::vector<std::string>   overrides;
      meshblend::App::RunOptions options;
      bool                       print_parameters = false;
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg  = argv[i];
          const auto        next = [&]() -> std::string {
            if (i + 1 >= argc)
              throw std::runtime_error(
                "Option " + arg + " needs a value (see meshblend --help).");
            return argv[++i];
          };
          if (arg == "--help" || arg == "-h")
            {
              std::cout << usage;
              return 0;
            }
          else if (arg == "--set")
            overrides.push_back(next());
          else if (arg == "--output")
            options.output_directory = next();
          else if (arg == "--quiet")
            meshblend::IO::Progress::set_enabled(false);
          else if (arg == "--print-parameters")
            print_parameters = true;
          else if (!arg.empty() && arg[0] == '-')
            throw std::runtime_error("Unknown option '" + arg +
                                     "' (see meshblend --help).");
          else if (scene_file.empty())
            scene_file = arg;
          else
            throw std::runtime_error("Two scene files given ('" + scene_file +
                                     "' and '" + arg +
                                     "'); meshblend runs one scene.");
        }
      if (print_parameters)
        {
          meshblend::App::print_scene_parameters(scene_file,
                                                 overrides,
                                                 std::cout);
          return 0;
        }
      const auto scene = meshblend::App::read_scene(scene_file, overrides);
      return meshblend::App::run_scene(scene, options, std::cout);
    }
  catch (const std::exception &e)
    {
      std::cerr << "meshblend: error: " << meshblend::IO::error_message(e)
                << '\n';
      // A failure found by one rank alone (a singular moment matrix in its
      // cells, say) would leave the others waiting in a collective call:
      // stop them all.
      if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
        {
          std::cerr << std::flush;
          MPI_Abort(MPI_COMM_WORLD, 2);
        }
      return 2;
    }
}
