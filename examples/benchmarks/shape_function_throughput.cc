/*
 * Throughput of the MLS shape-function evaluator: (point x neighbour)
 * evaluations of values and gradients per second, for degree 1 and 2 in 2D
 * and 3D, batched per background cell as assembly does it (all quadrature
 * points of a cell against the particles whose supports meet the cell).
 *
 * Sample runs:
 *   shape_function_throughput                     # full run, CSV to stdout dir
 *   shape_function_throughput --cells 20 --csv out.csv   # the smoke test
 *   shape_function_throughput --case 2:1 --repeats 20     # one case
 *
 * Each rate is the best of --repeats passes (5; 3D degree 2 runs once).
 *
 * Timings are wall-clock and machine dependent: this is a benchmark, not a
 * test; the smoke test only checks that it runs and writes its CSV.
 */
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

using namespace meshblend;
using namespace meshblend::Meshfree;

namespace
{
  template <int dim>
  std::string
  measure(const unsigned int degree,
          const unsigned int n_cells_per_direction,
          const unsigned int repeats)
  {
    const unsigned int            n = n_cells_per_direction;
    std::array<unsigned int, dim> intervals;
    intervals.fill(n);
    dealii::Point<dim> upper;
    for (unsigned int k = 0; k < dim; ++k)
      upper[k] = 1;
    const double      dilation = degree == 1 ? 2.5 : 3.5;
    const auto        cloud = ParticleCloud<dim>::lattice(dealii::Point<dim>(),
                                                   upper,
                                                   intervals,
                                                   dilation);
    const Kernel<dim> kernel(KernelType::cubic_spline, SupportShape::ball);
    const NeighbourSearch<dim>  search(cloud, SupportShape::ball);
    ShapeFunctionEvaluator<dim> eval(cloud, kernel, {Correction::mls, degree});
    const dealii::QGauss<dim>   gauss(degree + 2);
    const double                spacing = 1.0 / n;

    unsigned int n_cells = 1;
    for (unsigned int k = 0; k < dim; ++k)
      n_cells *= n;
    std::vector<dealii::Point<dim>> points(gauss.size());
    // The best of a few passes: a single pass of 2D degree 1 lasts about
    // 0.15 s, where scheduler noise alone moves the rate by 10 %.
    double pairs = 0, seconds = std::numeric_limits<double>::max();
    for (unsigned int pass = 0; pass < repeats; ++pass)
      {
        pairs            = 0;
        const auto start = std::chrono::steady_clock::now();
        for (unsigned int c = 0; c < n_cells; ++c)
          {
            dealii::Point<dim> lo;
            unsigned int       rest = c;
            for (unsigned int k = 0; k < dim; ++k)
              {
                lo[k] = (rest % n) * spacing;
                rest /= n;
              }
            dealii::Point<dim> hi = lo, centre = lo;
            for (unsigned int k = 0; k < dim; ++k)
              {
                hi[k] += spacing;
                centre[k] += 0.5 * spacing;
              }
            for (unsigned int q = 0; q < gauss.size(); ++q)
              for (unsigned int k = 0; k < dim; ++k)
                points[q][k] = lo[k] + spacing * gauss.point(q)[k];
            const auto ids = search.particles_meeting(
              dealii::BoundingBox<dim>(std::make_pair(lo, hi)));
            eval.reinit(points, ids, centre, -1, values | gradients);
            pairs += double(points.size()) * ids.size();
          }
        seconds = std::min(seconds,
                           std::chrono::duration<double>(
                             std::chrono::steady_clock::now() - start)
                             .count());
      }
    std::ostringstream row;
    row << dim << ',' << degree << ',' << n_cells << ',' << gauss.size() << ','
        << std::setprecision(6) << pairs << ',' << seconds << ','
        << pairs / seconds << '\n';
    std::cout << "  " << dim << "D degree " << degree << ": " << n_cells
              << " cells, " << pairs << " point x neighbour pairs in "
              << seconds << " s = " << std::scientific << std::setprecision(3)
              << pairs / seconds << " per second" << std::defaultfloat << '\n';
    return row.str();
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      unsigned int cells    = 0; // 0: the full sizes below
      unsigned int repeats  = 5;
      std::string  csv      = "output/benchmarks/shape_function_throughput.csv";
      unsigned int only_dim = 0, only_degree = 0; // 0: every case
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--cells" && i + 1 < argc)
            cells = std::stoi(argv[++i]);
          else if (arg == "--csv" && i + 1 < argc)
            csv = argv[++i];
          else if (arg == "--repeats" && i + 1 < argc)
            repeats = std::max(1, std::stoi(argv[++i]));
          else if (arg == "--case" && i + 1 < argc &&
                   std::sscanf(argv[++i], "%u:%u", &only_dim, &only_degree) ==
                     2 &&
                   (only_dim == 2 || only_dim == 3) &&
                   (only_degree == 1 || only_degree == 2))
            continue;
          else
            {
              std::cerr << "usage: shape_function_throughput [--cells N] "
                           "[--repeats R] [--case DIM:DEGREE] [--csv FILE]\n"
                           "  (--case: 2:1, 2:2, 3:1 or 3:2 alone)\n";
              return arg == "--help" ? 0 : 1;
            }
        }
      std::cout << "Shape-function throughput (values + gradients, one core)\n";
      std::string table =
        "dim,degree,cells,points_per_cell,pairs,seconds,pairs_per_second\n";
      const auto wanted = [&](const unsigned int dim,
                              const unsigned int degree) {
        return only_dim == 0 || (only_dim == dim && only_degree == degree);
      };
      for (const unsigned int degree : {1u, 2u})
        {
          if (wanted(2, degree))
            table += measure<2>(degree, cells ? cells : 100, repeats);
          // 3D degree 2 takes 2 s a pass: once is enough for it.
          if (wanted(3, degree))
            table += measure<3>(degree,
                                cells ? std::max(2u, cells / 4) : 16,
                                degree == 2 ? 1 : repeats);
        }
      IO::write_file_atomically(csv, table);
      std::cout << "Wrote " << csv << '\n';
      return 0;
    }
  catch (const std::exception &e)
    {
      std::cerr << "\nshape_function_throughput failed:\n" << e.what() << '\n';
      return 1;
    }
}
