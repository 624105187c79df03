#include <deal.II/base/function.h>

#include <deal.II/grid/grid_generator.h>

#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/physics/projected_nitsche.h>
#include <meshblend/spaces/fe_space.h>

#include <Eigen/Dense>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// A body force with a divergence, so that the pressure is not zero.
  class Load : public dealii::Function<2>
  {
  public:
    Load()
        : dealii::Function<2>(2)
    {}

    double
    value(const dealii::Point<2> &p, const unsigned int c) const override
    {
      return c == 0 ? std::sin(3 * p[0]) * p[1] + 1 : std::cos(2 * p[1]) + p[0];
    }
  };

  /// Boundary displacements with a normal flux, for the weak terms.
  class Displacement : public dealii::Function<2>
  {
  public:
    Displacement()
        : dealii::Function<2>(2)
    {}

    double
    value(const dealii::Point<2> &p, const unsigned int c) const override
    {
      return c == 0 ? 0.01 * p[0] * p[1] + 0.02 : 0.03 * std::sin(p[0]);
    }
  };

  /// FEM Q2 under B-bar (Q2-P1disc), clamped (by @p method, with
  /// Displacement where weak), with nu = 0.45 (lambda = 9 mu), solved with
  /// the B-bar matrix or the augmented Lagrangian of @p factor; returns the
  /// solution and the number of solves.
  std::pair<dealii::TrilinosWrappers::MPI::Vector, unsigned int>
  solve(const bool                      iterated,
        const double                    factor,
        const Boundary::DirichletMethod method =
          Boundary::DirichletMethod::constraints,
        const double nitsche = 100)
  {
    dealii::Triangulation<2> tria;
    dealii::GridGenerator::hyper_cube(tria);
    tria.refine_global(3);
    Spaces::FESpace<2>                       space(tria, 2);
    Physics::ElasticityData<2>               data;
    const Load                               load;
    const dealii::Functions::ZeroFunction<2> zero(2);
    const Displacement                       displacement;
    const bool weak = method != Boundary::DirichletMethod::constraints;
    data.material.youngs_modulus = 1;
    data.material.poisson_ratio  = 0.45;
    data.body_force              = &load;
    data.dirichlet =
      weak ? static_cast<const dealii::Function<2> *>(&displacement) : &zero;
    data.dirichlet_parts[0]             = {true, true};
    data.projected_dilatation           = true;
    data.augmented_lagrangian.enabled   = iterated;
    data.augmented_lagrangian.factor    = factor;
    data.augmented_lagrangian.tolerance = 1e-13;
    Physics::ElasticitySettings settings;
    settings.quadrature_points      = 4;
    settings.solver.type            = "direct";
    settings.method                 = method;
    settings.weak_dirichlet.nitsche = nitsche;
    Physics::ElasticityProblem<2> problem(tria, space, data, settings);
    const auto                    results = problem.run();
    return {problem.solution(), results.solver.solves};
  }
} // namespace

// The augmented Lagrangian's fixed point is the B-bar solution: with r = mu
// (factor 1, below lambda = 9 mu) the pressure updates run, and the
// displacements they end with equal those of the B-bar matrix to the
// tolerance; with r >= lambda the matrix is B-bar's and one solve gives the
// same bits. A wrong update factor (1 - r / lambda) or a missing pressure
// term moves the fixed point and fails the first comparison.
TEST(AugmentedLagrangian, ConvergesToTheBBarSolution)
{
  const auto [reference, reference_solves] = solve(false, 1);
  EXPECT_EQ(reference_solves, 1u);
  const double size = reference.linfty_norm();
  EXPECT_GT(size, 1e-3);

  const auto [iterated, solves] = solve(true, 1);
  EXPECT_GT(solves, 3u);
  auto difference = iterated;
  difference -= reference;
  EXPECT_LT(difference.linfty_norm(), 1e-11 * size);

  const auto [one_shot, one_solve] = solve(true, 100);
  EXPECT_EQ(one_solve, 1u);
  difference = one_shot;
  difference -= reference;
  EXPECT_EQ(difference.linfty_norm(), 0.);
}

// Under Nitsche and the penalty lambda also meets the boundary faces. The
// augmented Lagrangian holds Nitsche's part in the pressure of the
// corrected divergence (physics/projected_nitsche.h) and the penalty's in
// multipliers of the moments of u . n on each face; a shift carries the
// boundary data. Its fixed point is again the B-bar solution. Without the
// face terms (left at r) or without the shift, the displacements differ by
// 1e-4 of their size or more (measured on the first version, with face
// multipliers for Nitsche too: 1e-2 and 1e-4 without them, 0.3 without the
// shift).
TEST(AugmentedLagrangian, ConvergesToTheBBarSolutionWithWeakDisplacements)
{
  for (const auto method :
       {Boundary::DirichletMethod::nitsche, Boundary::DirichletMethod::penalty})
    {
      const auto [reference, reference_solves] = solve(false, 1, method);
      EXPECT_EQ(reference_solves, 1u);
      const double size = reference.linfty_norm();
      EXPECT_GT(size, 1e-2);
      const auto [iterated, solves] = solve(true, 1, method);
      EXPECT_GT(solves, 3u);
      auto difference = iterated;
      difference -= reference;
      EXPECT_LT(difference.linfty_norm(), 1e-10 * size)
        << (method == Boundary::DirichletMethod::nitsche ? "Nitsche"
                                                         : "penalty");
    }
}
