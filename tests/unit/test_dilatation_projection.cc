#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/physics/dilatation_patches.h>
#include <meshblend/physics/dilatation_projection.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// The interleaved coefficients (dim per DoF) of u at the DoF positions:
  /// the interpolant for FE, the reproducing coefficients for MLS.
  template <typename F>
  dealii::TrilinosWrappers::MPI::Vector
  coefficients_of(const Spaces::ApproximationSpace<2> &space, const F &u)
  {
    const auto                            positions = space.dof_positions();
    dealii::TrilinosWrappers::MPI::Vector c(
      dealii::complete_index_set(2 * positions.size()), MPI_COMM_SELF);
    for (unsigned int i = 0; i < positions.size(); ++i)
      {
        const auto v = u(positions[i]);
        c[2 * i]     = v[0];
        c[2 * i + 1] = v[1];
      }
    c.compress(dealii::VectorOperation::insert);
    return c;
  }



  /// The largest |Pi div u_h - expected(x)| over every cell's Gauss points.
  template <typename F>
  double
  largest_defect(const dealii::Triangulation<2>              &tria,
                 const Spaces::ApproximationSpace<2>         &space,
                 const dealii::TrilinosWrappers::MPI::Vector &coefficients,
                 const F                                     &expected)
  {
    double                          worst = 0;
    Physics::ProjectedDivergence<2> divergence(space, coefficients);
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &x :
           {cell->center(), cell->vertex(0) * 0.7 + cell->center() * 0.3})
        worst =
          std::max(worst, std::abs(divergence.value(cell, x) - expected(x)));
    return worst;
  }
} // namespace



// B-bar's projection reproduces div u where div u lies in P_k, on distorted
// cells: Q2 (k = 1) with a quadratic u, whose div is linear, and MLS of
// degree 1 (k = 0) with a linear u. These are what keep the patch tests
// exact under the remedy.
TEST(DilatationProjection, ReproducesDivergencesInItsSpace)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 6);
  dealii::GridTools::distort_random(0.25, tria, false, 3);
  const Spaces::FESpace<2> q2(tria, 2);
  const auto               quadratic = [](const dealii::Point<2> &p) {
    return std::array<double, 2>{
      {p[0] * p[0] + p[0] * p[1], p[0] * p[1] + p[1] * p[1]}};
  };
  EXPECT_LT(largest_defect(tria,
                           q2,
                           coefficients_of(q2, quadratic),
                           [](const dealii::Point<2> &p) {
                             return 3 * p[0] + 3 * p[1];
                           }),
            1e-12);
  const Spaces::EFGSpace<2> efg(tria, Spaces::EFGSettings());
  const auto                linear = [](const dealii::Point<2> &p) {
    return std::array<double, 2>{{2 * p[0] + p[1], p[0] - 3 * p[1]}};
  };
  EXPECT_LT(largest_defect(tria,
                           efg,
                           coefficients_of(efg, linear),
                           [](const dealii::Point<2> &) { return -1.; }),
            1e-12);
  // The negative control: degree-1 MLS reproduces the quadratic u only
  // approximately, and its P0 projection is the cell mean, not the linear
  // div u at a point.
  EXPECT_GT(largest_defect(tria,
                           efg,
                           coefficients_of(efg, quadratic),
                           [](const dealii::Point<2> &p) {
                             return 3 * p[0] + 3 * p[1];
                           }),
            1e-2);
}



// Points that cannot determine P_k (one point for the three linear
// polynomials in 2D) are refused with a message naming the remedy.
TEST(DilatationProjection, RefusesTooFewPoints)
{
  Spaces::CellShapeData<2> cd;
  cd.resize(1, 1);
  cd.points[0] = dealii::Point<2>(0.5, 0.5);
  cd.JxW[0]    = 1;
  Physics::DilatationProjection<2> projection;
  EXPECT_NO_THROW(
    projection.reinit(0, dealii::Point<2>(0.5, 0.5), 1., cd, cd.gradients));
  try
    {
      projection.reinit(1, dealii::Point<2>(0.5, 0.5), 1., cd, cd.gradients);
      FAIL() << "a singular projection was accepted";
    }
  catch (const dealii::ExceptionBase &e)
    {
      EXPECT_NE(std::string(e.what()).find("Locking remedy"),
                std::string::npos);
    }
}



// Degree 2 where particles live: the P1 projection runs over each family of
// sibling cells (DilatationPatches), and it still reproduces the linear div
// of a quadratic u at every point of every cell, on refined distorted
// cells (every cell in a family) and on the unrefined mesh (no family: the
// cell alone). Degree 1 and FE spaces have no patches.
TEST(DilatationPatches, ProjectOverSiblingsAndKeepALinearDivergence)
{
  const auto quadratic = [](const dealii::Point<2> &p) {
    return std::array<double, 2>{
      {p[0] * p[0] + p[0] * p[1], p[0] * p[1] + p[1] * p[1]}};
  };
  const auto linear_divergence = [](const dealii::Point<2> &p) {
    return 3 * p[0] + 3 * p[1];
  };
  for (const unsigned int refinements : {0u, 1u})
    {
      dealii::Triangulation<2> tria;
      dealii::GridGenerator::subdivided_hyper_cube(tria, 4);
      dealii::GridTools::distort_random(0.2, tria, false, 5);
      tria.refine_global(refinements);
      Spaces::EFGSettings settings;
      settings.degree = 2;
      const Spaces::EFGSpace<2>           efg(tria, settings);
      const Physics::DilatationPatches<2> patches(efg);
      EXPECT_EQ(patches.degree(), 1u);
      unsigned int n_patched = 0, n_designated = 0;
      for (const auto &cell : tria.active_cell_iterators())
        {
          n_patched += patches.patched(cell);
          n_designated += patches.designated(cell);
        }
      EXPECT_EQ(n_patched, refinements == 0 ? 0 : tria.n_active_cells());
      EXPECT_EQ(n_designated,
                refinements == 0 ? tria.n_active_cells()
                                 : tria.n_active_cells() / 4);
      EXPECT_LT(largest_defect(tria,
                               efg,
                               coefficients_of(efg, quadratic),
                               linear_divergence),
                1e-10)
        << refinements << " refinements";
    }
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 4);
  tria.refine_global(1);
  const Spaces::EFGSpace<2> efg(tria, Spaces::EFGSettings());
  const Spaces::FESpace<2>  q2(tria, 2);
  for (const auto &cell : tria.active_cell_iterators())
    {
      EXPECT_FALSE(Physics::DilatationPatches<2>(efg).patched(cell));
      EXPECT_FALSE(Physics::DilatationPatches<2>(q2).patched(cell));
    }
}
