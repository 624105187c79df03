/*
 * The seed's function-approximation case (seed §7, eqs. 69-71): f = sin x on
 * [0, pi] from particle values with a Gaussian kernel of smoothing length
 * h = 0.225, by the uncorrected SPH kernel estimate and by the MLS-corrected
 * shape functions, for f and f'.
 *
 * Sample runs:
 *   sph_vs_mls                       # writes output/sph_vs_mls/{csv,png}
 *   sph_vs_mls --verify              # exits 1 if an expectation fails
 *   sph_vs_mls --degree 1 --output DIR
 *
 * What it shows: SPH loses consistency within a support radius of the ends
 * (eq. 8's boundary term); the MLS correction restores it, and under
 * refinement (h and the particle spacing halved together) the MLS error
 * converges at the basis' rate: h^(k+1) for f, h^k for f'.
 */
#include <deal.II/base/mpi.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/meshfree/sph_estimate.h>
#include <meshblend/postprocess/convergence_rate.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace meshblend;
using namespace meshblend::Meshfree;

namespace
{
  /// The seed's smoothing length; the Gaussian is cut at 3h.
  constexpr double seed_smoothing_length = 0.225;
  /// Intervals on [0, pi] at the seed level: spacing h / 2.
  constexpr unsigned int seed_intervals = 28;

  struct LevelResult
  {
    double h;
    // Within one support radius of either end, at the particles.
    double sph_boundary_f, sph_boundary_df, mls_boundary_f, mls_boundary_df;
    // Over 2000 sample points of the whole interval.
    double      mls_max_f, mls_max_df;
    std::string table; // particle values at this level
  };

  LevelResult
  run_level(const unsigned int level, const unsigned int degree)
  {
    const unsigned int   n     = seed_intervals << level;
    const double         h     = seed_smoothing_length / (1 << level);
    const double         R     = 3 * h;
    const auto           cloud = ParticleCloud<1>::lattice(dealii::Point<1>(0),
                                                 dealii::Point<1>(M_PI),
                                                 {{n}},
                                                 R / (M_PI / n));
    const Kernel<1>      kernel(KernelType::gaussian, SupportShape::ball);
    const SPHEstimate<1> sph(cloud, kernel);
    const NeighbourSearch<1>  search(cloud, SupportShape::ball);
    ShapeFunctionEvaluator<1> mls(cloud, kernel, {Correction::mls, degree});

    std::vector<double> f(cloud.size());
    for (unsigned int j = 0; j < cloud.size(); ++j)
      f[j] = std::sin(cloud.position(j)[0]);

    const auto mls_at = [&](const double x, double &value, double &slope) {
      const dealii::Point<1> p(x);
      const auto             ids = search.particles_covering(p);
      mls.reinit({p}, ids, p, R, values | gradients);
      value = slope = 0;
      for (unsigned int k = 0; k < ids.size(); ++k)
        {
          value += mls.value(0, k) * f[ids[k]];
          slope += mls.gradient(0, k)[0] * f[ids[k]];
        }
    };

    LevelResult        result{h, 0, 0, 0, 0, 0, 0, ""};
    std::ostringstream table;
    table << std::setprecision(10) << "x,f,df,sph_f,sph_df,mls_f,mls_df\n";
    for (unsigned int i = 0; i < cloud.size(); ++i)
      {
        const double x  = cloud.position(i)[0];
        const double sf = sph.value(f, cloud.position(i));
        const double sd = sph.gradient(f, i)[0];
        double       mf, md;
        mls_at(x, mf, md);
        table << x << ',' << std::sin(x) << ',' << std::cos(x) << ',' << sf
              << ',' << sd << ',' << mf << ',' << md << '\n';
        if (x < R || x > M_PI - R)
          {
            result.sph_boundary_f =
              std::max(result.sph_boundary_f, std::abs(sf - std::sin(x)));
            result.sph_boundary_df =
              std::max(result.sph_boundary_df, std::abs(sd - std::cos(x)));
            result.mls_boundary_f =
              std::max(result.mls_boundary_f, std::abs(mf - std::sin(x)));
            result.mls_boundary_df =
              std::max(result.mls_boundary_df, std::abs(md - std::cos(x)));
          }
      }
    for (unsigned int s = 0; s <= 2000; ++s)
      {
        const double x = M_PI * s / 2000;
        double       mf, md;
        mls_at(x, mf, md);
        result.mls_max_f =
          std::max(result.mls_max_f, std::abs(mf - std::sin(x)));
        result.mls_max_df =
          std::max(result.mls_max_df, std::abs(md - std::cos(x)));
      }
    result.table = table.str();
    return result;
  }

  void
  plot(const std::string &directory)
  {
    const std::string script = R"(set terminal png size 1200,500
set output 'sph_vs_mls.png'
set datafile separator ','
set multiplot layout 1,2 title 'f = sin x on [0, pi], Gaussian kernel, h = 0.225'
set key bottom center
set title 'f'
plot 'sph_vs_mls.csv' using 1:2 with lines lw 2 title 'exact', \
     '' using 1:4 with linespoints pt 6 title 'SPH (eq. 70)', \
     '' using 1:6 with linespoints pt 2 title 'MLS corrected'
set title "f'"
plot 'sph_vs_mls.csv' using 1:3 with lines lw 2 title 'exact', \
     '' using 1:5 with linespoints pt 6 title 'SPH (eq. 71)', \
     '' using 1:7 with linespoints pt 2 title 'MLS corrected'
unset multiplot
)";
    IO::write_file_atomically(directory + "/sph_vs_mls.gp", script);
    const std::string command =
      "cd '" + directory + "' && gnuplot sph_vs_mls.gp > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0)
      std::cerr << "note: gnuplot is not available; no PNG was written.\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      std::string                              output = "output/sph_vs_mls";
      bool                                     verify = false;
      unsigned int                             degree = 2;
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--verify")
            verify = true;
          else if (arg == "--output" && i + 1 < argc)
            output = argv[++i];
          else if (arg == "--degree" && i + 1 < argc)
            degree = std::atoi(argv[++i]);
          else
            {
              std::cerr << "usage: sph_vs_mls [--verify] [--degree 1|2] "
                           "[--output DIR]\n";
              return arg == "--help" ? 0 : 1;
            }
        }
      AssertThrow(degree == 1 || degree == 2,
                  dealii::ExcMessage("--degree must be 1 or 2."));

      std::vector<LevelResult> levels;
      for (unsigned int level = 0; level < 5; ++level)
        levels.push_back(run_level(level, degree));

      IO::write_file_atomically(output + "/sph_vs_mls.csv", levels[0].table);
      std::ostringstream convergence;
      convergence << std::setprecision(6)
                  << "h,mls_max_error_f,mls_max_error_df\n";
      for (const auto &l : levels)
        convergence << l.h << ',' << l.mls_max_f << ',' << l.mls_max_df << '\n';
      IO::write_file_atomically(output + "/sph_vs_mls_convergence.csv",
                                convergence.str());
      plot(output);

      const auto &seed = levels[0];
      std::cout << std::scientific << std::setprecision(3)
                << "f = sin x on [0, pi], Gaussian kernel, h = 0.225, "
                << seed_intervals + 1 << " particles, MLS degree " << degree
                << "\n\nmax error within 3h of the ends   SPH        MLS\n"
                << "  f                                " << seed.sph_boundary_f
                << "  " << seed.mls_boundary_f << "\n"
                << "  f'                               " << seed.sph_boundary_df
                << "  " << seed.mls_boundary_df << "\n\n"
                << "MLS under refinement (h and spacing halved together)\n"
                << "  h          max |f - f_h|  max |f' - f'_h|\n";
      std::vector<double> h, ef, edf;
      for (const auto &l : levels)
        {
          std::cout << "  " << l.h << "  " << l.mls_max_f << "      "
                    << l.mls_max_df << "\n";
          h.push_back(l.h);
          ef.push_back(l.mls_max_f);
          edf.push_back(l.mls_max_df);
        }
      const double rate_f  = Postprocess::fitted_rate(h, ef);
      const double rate_df = Postprocess::fitted_rate(h, edf);
      std::cout << std::fixed << std::setprecision(2)
                << "  fitted rates (finest three levels): f " << rate_f
                << " (basis rate " << degree + 1 << "), f' " << rate_df
                << " (basis rate " << degree << ")\n"
                << "Wrote " << output << "/sph_vs_mls.{csv,png} and "
                << "sph_vs_mls_convergence.csv\n";

      if (verify)
        {
          bool       ok     = true;
          const auto expect = [&ok](const bool         condition,
                                    const std::string &what) {
            std::cout << (condition ? "PASS " : "FAIL ") << what << '\n';
            ok = ok && condition;
          };
          // The boundary deficiency of SPH is first order; the quadratic
          // correction removes it by more than 10x in f and f'. A linear
          // basis cannot do as well for f at this wide smoothing length (its
          // own O(h^2) smoothing error is comparable to SPH's at the ends,
          // where sin vanishes), so there only f' is held to 10x.
          if (degree >= 2)
            expect(seed.mls_boundary_f * 10 <= seed.sph_boundary_f,
                   "MLS boundary error in f at least 10x below SPH");
          else
            expect(seed.mls_boundary_f < seed.sph_boundary_f,
                   "MLS boundary error in f below SPH");
          expect(seed.mls_boundary_df * 10 <= seed.sph_boundary_df,
                 "MLS boundary error in f' at least 10x below SPH");
          expect(std::abs(rate_f - (degree + 1)) <= 0.2,
                 "MLS rate for f within 0.2 of " + std::to_string(degree + 1));
          // Linear MLS on a uniform 1D layout superconverges in f' (rate 2),
          // so the derivative rate is held to at least the basis rate.
          expect(rate_df >= degree - 0.2,
                 "MLS rate for f' at least " + std::to_string(degree) +
                   " - 0.2");
          return ok ? 0 : 1;
        }
      return 0;
    }
  catch (const std::exception &e)
    {
      std::cerr << "\nsph_vs_mls failed:\n" << e.what() << '\n';
      return 1;
    }
}
