#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/physics/variationally_consistent_integration.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /**
   * The largest defect, over all DoFs, directions i and linear q, of the
   * discrete divergence identity
   *   sum [g_i psi_I q + psi_I d_i q] JxW - sum_boundary psi_I q n_i JxW,
   * with g = the corrected gradients if @p vci is active, else the plain
   * ones; relative to the largest single term.
   */
  template <int dim>
  double
  divergence_identity_defect(
    const dealii::Triangulation<dim>                       &tria,
    const Spaces::ApproximationSpace<dim>                  &space,
    const Physics::VariationallyConsistentIntegration<dim> &vci,
    const unsigned int                                      n_points,
    const unsigned int                                      max_q_degree)
  {
    const unsigned int n_q = max_q_degree == 0 ? 1 : dim + 1;
    // q_0 = 1, q_{1+d} = x_d.
    std::vector<dealii::Tensor<1, dim>> defect(space.n_dofs() * n_q);
    double                              scale = 0;
    const dealii::QGauss<dim>           quadrature(n_points);
    const dealii::QGauss<dim - 1>       face_quadrature(n_points);
    Spaces::CellShapeData<dim>          cd;
    std::vector<dealii::Tensor<1, dim>> gradients;
    for (const auto &cell : tria.active_cell_iterators())
      {
        space.reinit(cell, quadrature, cd);
        vci.corrected_gradients(cd, gradients);
        for (unsigned int p = 0; p < cd.n_points(); ++p)
          for (unsigned int i = 0; i < cd.n_dofs(); ++i)
            for (unsigned int a = 0; a < n_q; ++a)
              {
                const double q = a == 0 ? 1. : cd.points[p][a - 1];
                auto         t = gradients[p * cd.n_dofs() + i] * q;
                if (a > 0)
                  t[a - 1] += cd.value(i, p);
                defect[cd.dofs[i] * n_q + a] += t * cd.JxW[p];
                scale = std::max(scale, t.norm() * cd.JxW[p]);
              }
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              space.reinit_face(cell, f, face_quadrature, cd);
              for (unsigned int p = 0; p < cd.n_points(); ++p)
                for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                  for (unsigned int a = 0; a < n_q; ++a)
                    {
                      const double q = a == 0 ? 1. : cd.points[p][a - 1];
                      defect[cd.dofs[i] * n_q + a] -=
                        cd.normals[p] * (cd.value(i, p) * q * cd.JxW[p]);
                    }
            }
      }
    double worst = 0;
    for (const auto &d : defect)
      worst = std::max(worst, d.norm());
    return worst / scale;
  }

  void
  make_distorted_square(dealii::Triangulation<2> &tria)
  {
    dealii::GridGenerator::subdivided_hyper_cube(tria, 12);
    dealii::GridTools::distort_random(0.25, tria, false, 5);
  }
} // namespace

// Quadratic VCI makes the divergence identity hold for every linear q (and
// linear VCI for q = 1) under the Gauss rule, for the hybrid and for EFG on
// perturbed particles, on distorted cells; the plain rule does not.
TEST(VariationallyConsistentIntegration, DivergenceIdentityHybridAndEFG)
{
  dealii::Triangulation<2> tria;
  make_distorted_square(tria);
  for (const unsigned int degree : {1u, 2u})
    {
      Spaces::HybridSettings hs;
      hs.degree = degree;
      const Spaces::HybridSpace<2> hybrid(tria, {0}, hs);
      Spaces::EFGSettings          es;
      es.degree       = degree;
      es.perturbation = 0.3;
      const Spaces::EFGSpace<2> efg(tria, es);
      for (const Spaces::ApproximationSpace<2> *space :
           {static_cast<const Spaces::ApproximationSpace<2> *>(&hybrid),
            static_cast<const Spaces::ApproximationSpace<2> *>(&efg)})
        {
          const unsigned int n_points = degree == 1 ? 2 : 3;
          const Physics::VariationallyConsistentIntegration<2> plain;
          Physics::VariationallyConsistentIntegration<2>       vci;
          vci.initialize(tria, *space, n_points, degree);
          EXPECT_EQ(vci.exactness_degree(), degree);
          const unsigned int q_degree = degree - 1;
          EXPECT_LT(
            divergence_identity_defect(tria, *space, vci, n_points, q_degree),
            1e-12)
            << space->name();
          EXPECT_GT(
            divergence_identity_defect(tria, *space, plain, n_points, q_degree),
            1e-6)
            << space->name();
          EXPECT_GT(vci.max_correction(), 0.) << space->name();
        }
    }
}

TEST(VariationallyConsistentIntegration, RefusesUnbuiltOrders)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 4);
  const Spaces::EFGSpace<2> efg(tria, Spaces::EFGSettings());
  Physics::VariationallyConsistentIntegration<2> vci;
  EXPECT_THROW(vci.initialize(tria, efg, 2, 3), dealii::ExceptionBase);
  EXPECT_THROW(vci.initialize(tria, efg, 2, 0), dealii::ExceptionBase);
}
