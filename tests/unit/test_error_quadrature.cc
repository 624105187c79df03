#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/error_integrator.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <cmath>
#include <memory>

#include "test_helpers.h"

using namespace meshblend;


// The error integral's rule (SteadyProblem::integrate_errors: the
// assembly's Gauss points per direction plus two) is a deliberate choice:
// on FEM, EFG and the hybrid, degree 1 and 2, with particles off the
// lattice, its L2 and H1 errors agree with those of a rule four points
// finer to 0.1 % of the error measured (measured: at most 1.1e-4), so the
// quadrature of the error integral does not show in any rate or ratio the
// tables report. Two points per direction miss that for every space
// (measured: 0.2 % to 80 %), so the check can tell the rules apart.
TEST(ErrorQuadrature, AssemblyRulePlusTwoMatchesAFinerRule)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 12);
  dealii::GridTools::distort_random(0.2, tria, false, 3);
  const test_support::SinCosPlusXY                            exact;
  const test_support::SinCosPlusXYSource                      source;
  std::vector<std::unique_ptr<Spaces::ApproximationSpace<2>>> spaces;
  for (const unsigned int degree : {1u, 2u})
    {
      spaces.push_back(std::make_unique<Spaces::FESpace<2>>(tria, degree));
      Spaces::EFGSettings es;
      es.degree       = degree;
      es.perturbation = 0.3;
      spaces.push_back(std::make_unique<Spaces::EFGSpace<2>>(tria, es));
      Spaces::HybridSettings hs;
      hs.degree = degree;
      spaces.push_back(std::make_unique<Spaces::HybridSpace<2>>(
        tria, std::set<dealii::types::boundary_id>{0}, hs));
    }
  const LinearAlgebra::CellPartition partition(tria, MPI_COMM_SELF);
  for (const auto &space : spaces)
    {
      Physics::DiffusionData<2> data;
      data.source        = &source;
      data.dirichlet     = &exact;
      data.exact         = &exact;
      data.dirichlet_ids = {0};
      Physics::DiffusionSettings settings;
      settings.method = space->has_boundary_dofs()
                          ? Physics::DirichletMethod::constraints
                          : Physics::DirichletMethod::nitsche;
      Physics::DiffusionProblem<2> problem(tria, *space, data, settings);
      problem.run();
      Physics::ErrorIntegrand<2> integrand;
      integrand.exact                = &exact;
      const unsigned int n_q         = space->default_quadrature_points();
      const auto         errors_with = [&](const unsigned int n) {
        return Physics::integrate_errors(tria,
                                         *space,
                                         partition,
                                         1,
                                         1,
                                         problem.solution(),
                                         dealii::QGauss<2>(n),
                                         dealii::QGauss<1>(8),
                                         integrand);
      };
      const auto used      = errors_with(n_q + 2);
      const auto finer     = errors_with(n_q + 6);
      const auto deviation = [&](const Physics::ErrorNorms &e) {
        return std::max(std::abs(e.l2 - finer.l2) / finer.l2,
                        std::abs(e.h1 - finer.h1) / finer.h1);
      };
      EXPECT_LT(deviation(used), 1e-3)
        << space->name() << ": L2 " << used.l2 << " against " << finer.l2
        << ", H1 " << used.h1 << " against " << finer.h1;
      EXPECT_GT(deviation(errors_with(2)), 1e-3) << space->name();
    }
}
