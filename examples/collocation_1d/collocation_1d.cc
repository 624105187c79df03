/*
 * The seed's §7.1 strong-form cases by MLS point collocation (seed §4.1,
 * second derivatives by seed eq. 45):
 *   (A) u'' + x = 0 on [0, 1], u(0) = 0, u'(1) = 0;  exact x/2 - x^3/6
 *   (B) u'  = x     on [0, pi], u(0) = 0;            exact x^2/2
 * under refinement of the particle spacing (support radius = dilation *
 * spacing, cubic spline weight).
 *
 * Sample runs:
 *   collocation_1d                 # tables, CSV to output/collocation_1d
 *   collocation_1d --verify        # exit 1 if an expectation fails
 *
 * What it shows: with a quadratic basis both cases converge (rate 2 on this
 * uniform layout); a linear basis is not consistent for u'' and case A does
 * not converge with it (reported, not asserted). Case B's exact
 * solution is quadratic, so the quadratic basis reproduces it to round-off,
 * and the linear basis converges at rate 1 or better.
 */
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/physics/collocation_1d.h>
#include <meshblend/postprocess/convergence_rate.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace meshblend;

namespace
{
  struct Level
  {
    double h, max_error, max_derivative_error;
  };

  /// Max errors of u_h and u_h' over 1001 points, for one case and level.
  Level
  solve_case(const char         case_name,
             const unsigned int degree,
             const unsigned int n)
  {
    const double length   = case_name == 'A' ? 1.0 : M_PI;
    const double dilation = degree == 1 ? 2.5 : 3.5;
    const auto   cloud    = Meshfree::ParticleCloud<1>::lattice(
      dealii::Point<1>(0), dealii::Point<1>(length), {{n}}, dilation);
    const Meshfree::Kernel<1> kernel(Meshfree::KernelType::cubic_spline,
                                     Meshfree::SupportShape::ball);
    Physics::Collocation1D    collocation(cloud, kernel, degree);
    Physics::Collocation1D::Coefficients k;
    Physics::EndCondition                left, right;
    left.type = Physics::EndCondition::dirichlet;
    // u'' = -x and u' = x as a u'' + b u' = f.
    const double sign = case_name == 'A' ? -1 : 1;
    const dealii::ScalarFunctionFromFunctionObject<1> x_to_the_1(
      [sign](const dealii::Point<1> &p) { return sign * p[0]; });
    if (case_name == 'A')
      {
        k.a        = 1;
        right.type = Physics::EndCondition::neumann;
      }
    else
      k.b = 1;
    collocation.solve(k, x_to_the_1, left, right);
    Level level{length / n, 0, 0};
    for (unsigned int s = 0; s <= 1000; ++s)
      {
        const double x  = length * s / 1000;
        const double u  = case_name == 'A' ? x / 2 - x * x * x / 6 : x * x / 2;
        const double du = case_name == 'A' ? 0.5 - x * x / 2 : x;
        level.max_error =
          std::max(level.max_error, std::abs(collocation.value(x) - u));
        level.max_derivative_error =
          std::max(level.max_derivative_error,
                   std::abs(collocation.derivative(x) - du));
      }
    return level;
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      bool                                     verify = false;
      std::string                              output = "output/collocation_1d";
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--verify")
            verify = true;
          else if (arg == "--output" && i + 1 < argc)
            output = argv[++i];
          else
            {
              std::cerr << "usage: collocation_1d [--verify] [--output DIR]\n";
              return arg == "--help" ? 0 : 1;
            }
        }
      bool       ok     = true;
      const auto expect = [&ok](const bool c, const std::string &what) {
        std::cout << (c ? "PASS " : "FAIL ") << what << '\n';
        ok = ok && c;
      };
      std::ostringstream csv;
      csv << "case,degree,h,max_error,max_derivative_error\n";
      for (const char case_name : {'A', 'B'})
        for (const unsigned int degree : {1u, 2u})
          {
            std::vector<double> h, e;
            std::cout << "case " << case_name << ", MLS degree " << degree
                      << "\n  h          max|u-u_h|  max|u'-u_h'|\n";
            for (const unsigned int n : {10u, 20u, 40u, 80u, 160u})
              {
                const Level l = solve_case(case_name, degree, n);
                std::cout << std::scientific << std::setprecision(3) << "  "
                          << l.h << "  " << l.max_error << "   "
                          << l.max_derivative_error << '\n';
                csv << case_name << ',' << degree << ',' << l.h << ','
                    << l.max_error << ',' << l.max_derivative_error << '\n';
                h.push_back(l.h);
                e.push_back(l.max_error);
              }
            const std::string label = std::string("case ") + case_name +
                                      " degree " + std::to_string(degree);
            if (case_name == 'B' && degree == 2)
              {
                expect(e.back() < 1e-10,
                       label +
                         ": quadratic exact solution reproduced to 1e-10");
                continue;
              }
            const double rate = Postprocess::fitted_rate(h, e);
            std::cout << std::fixed << std::setprecision(2)
                      << "  fitted rate (finest three levels): " << rate
                      << '\n';
            if (case_name == 'A' && degree == 1)
              continue; // a linear basis is not consistent for u''
            expect(rate >= degree - 0.2,
                   label + ": converges at rate >= " + std::to_string(degree) +
                     " - 0.2");
          }
      IO::write_file_atomically(output + "/collocation_1d.csv", csv.str());
      return verify && !ok ? 1 : 0;
    }
  catch (const std::exception &e)
    {
      std::cerr << "\ncollocation_1d failed:\n" << e.what() << '\n';
      return 1;
    }
}
