#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/physics/cell_integration.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <numeric>

#include "test_helpers.h"

using namespace meshblend;
using Physics::IntegrationScheme;

namespace
{
  void
  make_distorted_square(dealii::Triangulation<2> &tria)
  {
    dealii::GridGenerator::subdivided_hyper_cube(tria, 10);
    dealii::GridTools::distort_random(0.25, tria, false, 7);
  }



  /**
   * The largest defect, over the DoFs, of the integration constraint
   *   sum_cells sum_points grad psi_I JxW - sum_boundary psi_I n JxW
   * under @p integration (its cell points and its boundary rule), relative
   * to the largest single term: zero for a conforming smoothing.
   */
  double
  integration_constraint_defect(const dealii::Triangulation<2>      &tria,
                                const Spaces::ApproximationSpace<2> &space,
                                const Physics::CellIntegration<2> &integration)
  {
    std::vector<dealii::Tensor<1, 2>> defect(space.n_dofs());
    double                            scale = 0;
    Spaces::CellShapeData<2>          cd;
    for (const auto &cell : tria.active_cell_iterators())
      {
        integration.reinit(cell, cd);
        for (unsigned int q = 0; q < cd.n_points(); ++q)
          for (unsigned int i = 0; i < cd.n_dofs(); ++i)
            {
              const auto t = cd.gradient(i, q) * cd.JxW[q];
              defect[cd.dofs[i]] += t;
              scale = std::max(scale, t.norm());
            }
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              space.reinit_face(cell, f, integration.face_quadrature(cell), cd);
              for (unsigned int q = 0; q < cd.n_points(); ++q)
                for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                  defect[cd.dofs[i]] -=
                    cd.normals[q] * (cd.value(i, q) * cd.JxW[q]);
            }
      }
    double worst = 0;
    for (const auto &d : defect)
      worst = std::max(worst, d.norm());
    return worst / scale;
  }
} // namespace

// The nodal volumes share out the meshfree zone: they sum to its area and
// every particle gets a positive share.
TEST(CellIntegration, NodalVolumesPartitionTheDomain)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  Spaces::EFGSettings s;
  s.perturbation = 0.3;
  const Spaces::EFGSpace<2>   efg(tria, s);
  Physics::CellIntegration<2> integration;
  integration.initialize(tria, efg, IntegrationScheme::nodal, 2);
  const auto &v = integration.nodal_volumes();
  ASSERT_EQ(v.size(), efg.n_dofs());
  // (The distortion moves boundary vertices too: the area is not 1.)
  const double area = dealii::GridTools::volume(tria);
  EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.), area, 1e-12);
  EXPECT_GT(*std::min_element(v.begin(), v.end()), 0.);
  // Every particle is a point of one cell, with its volume.
  double                   carried = 0;
  unsigned int             points  = 0;
  Spaces::CellShapeData<2> cd;
  for (const auto &cell : tria.active_cell_iterators())
    {
      integration.reinit(cell, cd);
      points += cd.n_points();
      for (const double w : cd.JxW)
        carried += w;
    }
  EXPECT_EQ(points, efg.n_dofs());
  EXPECT_NEAR(carried, area, 1e-12);
}

// In the hybrid, FE and transition cells keep Gauss points and the nodal
// volumes cover the meshfree cells only, each particle's point used in one
// cell: the points integrate 1 to the area, for nodal and stress points.
// (Volumes that also took the transition cells' Gauss points counted
// those cells twice; a particle's point put in an FE cell was lost.)
TEST(CellIntegration, HybridNodalPointsIntegrateEveryCellOnce)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  Spaces::HybridSettings settings;
  settings.perturbation = 0.3;
  const Spaces::HybridSpace<2> hybrid(tria, {0}, settings);
  const double                 area          = dealii::GridTools::volume(tria);
  double                       meshfree_area = 0;
  for (const auto &cell : tria.active_cell_iterators())
    if (hybrid.zone(cell) == Spaces::Zone::meshfree)
      meshfree_area += cell->measure();
  ASSERT_GT(meshfree_area, 0.1 * area);
  ASSERT_LT(meshfree_area, 0.9 * area);
  for (const auto scheme :
       {IntegrationScheme::nodal, IntegrationScheme::stress_points})
    {
      Physics::CellIntegration<2> integration;
      integration.initialize(tria, hybrid, scheme, 3);
      const auto &v = integration.nodal_volumes();
      EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.),
                  meshfree_area,
                  1e-12);
      double                   carried = 0;
      Spaces::CellShapeData<2> cd;
      for (const auto &cell : tria.active_cell_iterators())
        {
          integration.reinit(cell, cd);
          for (const double w : cd.JxW)
            carried += w;
        }
      EXPECT_NEAR(carried, area, 1e-12) << Physics::to_string(scheme);
    }
}

// SCNI's smoothed gradients meet the integration constraint to round-off
// on distorted cells with perturbed particles, for EFG and for the hybrid
// (whose FE cells keep Gauss points); direct nodal and stress-point
// integration do not (which is why they fail the patch test).
TEST(CellIntegration, SmoothedGradientsMeetTheIntegrationConstraint)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  Spaces::EFGSettings es;
  es.perturbation = 0.3;
  const Spaces::EFGSpace<2>    efg(tria, es);
  const Spaces::HybridSpace<2> hybrid(tria, {0}, Spaces::HybridSettings());
  for (const Spaces::ApproximationSpace<2> *space :
       {static_cast<const Spaces::ApproximationSpace<2> *>(&efg),
        static_cast<const Spaces::ApproximationSpace<2> *>(&hybrid)})
    {
      Physics::CellIntegration<2> scni;
      scni.initialize(tria, *space, IntegrationScheme::scni, 2);
      EXPECT_LT(integration_constraint_defect(tria, *space, scni), 1e-12)
        << space->name();
      for (const auto scheme :
           {IntegrationScheme::nodal, IntegrationScheme::stress_points})
        {
          Physics::CellIntegration<2> points;
          points.initialize(tria, *space, scheme, 2);
          EXPECT_GT(integration_constraint_defect(tria, *space, points), 1e-4)
            << space->name() << ' ' << Physics::to_string(scheme);
        }
    }
}

// The smoothed gradient of a reproduced linear field is its gradient, on
// every smoothing domain, and the domains' volumes fill each cell.
TEST(CellIntegration, SmoothedGradientOfALinearFieldIsExact)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  Spaces::EFGSettings es;
  es.perturbation = 0.3;
  const Spaces::EFGSpace<2>   efg(tria, es);
  Physics::CellIntegration<2> scni;
  scni.initialize(tria, efg, IntegrationScheme::scni, 2);
  const auto                 positions = efg.dof_positions();
  const dealii::Tensor<1, 2> slope({2., -3.});
  Spaces::CellShapeData<2>   cd;
  double                     worst = 0, volume = 0;
  for (const auto &cell : tria.active_cell_iterators())
    {
      scni.reinit(cell, cd);
      ASSERT_EQ(cd.n_points(), 4u);
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          dealii::Tensor<1, 2> g;
          for (unsigned int i = 0; i < cd.n_dofs(); ++i)
            g += (1. + slope * positions[cd.dofs[i]]) * cd.gradient(i, q);
          worst = std::max(worst, (g - slope).norm());
          volume += cd.JxW[q];
        }
    }
  EXPECT_LT(worst, 1e-11);
  EXPECT_NEAR(volume, dealii::GridTools::volume(tria), 1e-12);
}

// Nodal points need particles; unknown names are refused.
TEST(CellIntegration, RefusesNodalPointsWithoutParticlesAndUnknownNames)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 2);
  const Spaces::FESpace<2>    fe(tria, 1);
  Physics::CellIntegration<2> integration;
  EXPECT_THROW(integration.initialize(tria, fe, IntegrationScheme::nodal, 2),
               dealii::ExceptionBase);
  EXPECT_EQ(Physics::parse_integration_scheme("stress points"),
            IntegrationScheme::stress_points);
  EXPECT_THROW(Physics::parse_integration_scheme("trapezoid"),
               dealii::ExceptionBase);
}

// SCNI with beta < 1 keeps the integration constraint (each gradient mixes
// sub-cell gradients with their cell mean, both conforming); at beta = 0
// every sub-cell of a cell carries the same gradient.
TEST(CellIntegration, StabilisedScniKeepsTheConstraint)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  Spaces::EFGSettings es;
  es.perturbation = 0.3;
  const Spaces::EFGSpace<2> efg(tria, es);
  for (const double beta : {0., 0.25})
    {
      Physics::CellIntegration<2> scni;
      scni.initialize(tria, efg, {IntegrationScheme::scni, 0.1, beta}, 2);
      EXPECT_LT(integration_constraint_defect(tria, efg, scni), 1e-12)
        << "beta " << beta;
      Spaces::CellShapeData<2> cd;
      scni.reinit(tria.begin_active(), cd);
      double spread = 0;
      for (unsigned int i = 0; i < cd.n_dofs(); ++i)
        for (unsigned int q = 1; q < cd.n_points(); ++q)
          spread =
            std::max(spread, (cd.gradient(i, q) - cd.gradient(i, 0)).norm());
      if (beta == 0)
        EXPECT_LT(spread, 1e-12);
      else
        EXPECT_GT(spread, 1e-3);
    }
  Physics::CellIntegration<2> bad;
  EXPECT_THROW(bad.initialize(tria, efg, {IntegrationScheme::scni, 0.1, 2.}, 2),
               dealii::ExceptionBase);
}

// Nodal + least squares hands the weak forms second derivatives at the
// particles of meshfree cells, and they reproduce those of linear fields
// (zero) to round-off; the hybrid's transition cells get none (their
// particle points are not stabilised); FE spaces refuse.
TEST(CellIntegration, LeastSquaresPointsCarrySecondDerivatives)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  Spaces::EFGSettings es;
  es.perturbation = 0.3;
  const Spaces::EFGSpace<2>    efg(tria, es);
  const Spaces::HybridSpace<2> hybrid(tria, {0}, Spaces::HybridSettings());
  const dealii::Tensor<1, 2>   slope({2., -3.});
  for (const Spaces::ApproximationSpace<2> *space :
       {static_cast<const Spaces::ApproximationSpace<2> *>(&efg),
        static_cast<const Spaces::ApproximationSpace<2> *>(&hybrid)})
    {
      Physics::CellIntegration<2> ls;
      ls.initialize(tria, *space, IntegrationScheme::nodal_least_squares, 2);
      EXPECT_DOUBLE_EQ(ls.least_squares_factor(), 0.1);
      const auto               positions = space->dof_positions();
      Spaces::CellShapeData<2> cd;
      double                   worst = 0, scale = 0;
      unsigned int             stabilised = 0, transition_with = 0;
      for (const auto &cell : tria.active_cell_iterators())
        {
          ls.reinit(cell, cd);
          if (cd.hessians.empty())
            {
              // (A meshfree cell without particles has no points.)
              EXPECT_TRUE(cd.n_points() == 0 ||
                          space->zone(cell) != Spaces::Zone::meshfree);
              continue;
            }
          transition_with += space->zone(cell) != Spaces::Zone::meshfree;
          ASSERT_EQ(cd.hessians.size(), cd.n_dofs() * cd.n_points());
          for (unsigned int q = 0; q < cd.n_points(); ++q, ++stabilised)
            {
              dealii::Tensor<2, 2> h;
              for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                {
                  const auto &H = cd.hessians[q * cd.n_dofs() + i];
                  h += (1. + slope * positions[cd.dofs[i]]) * H;
                  scale = std::max(scale, H.norm());
                }
              worst = std::max(worst, h.norm());
            }
        }
      EXPECT_GT(stabilised, 0u) << space->name();
      EXPECT_EQ(transition_with, 0u) << space->name();
      EXPECT_LT(worst, 1e-10 * scale) << space->name();
    }
  Physics::CellIntegration<2> plain;
  plain.initialize(tria, efg, IntegrationScheme::nodal, 2);
  EXPECT_EQ(plain.least_squares_factor(), 0.);
  const Spaces::FESpace<2> fe(tria, 1);
  Spaces::CellShapeData<2> cd;
  EXPECT_THROW(fe.reinit_with_hessians(tria.begin_active(),
                                       dealii::QGauss<2>(2),
                                       cd),
               dealii::ExceptionBase);
}
