#include <deal.II/base/quadrature.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/fe/fe_q.h>

#include <meshblend/meshfree/polynomial_basis.h>
#include <meshblend/spaces/hybrid_space.h>

#include <cmath>
#include <set>

#include "test_helpers.h"

using namespace meshblend;
using namespace meshblend::Spaces;

namespace
{
  /// The unit square or cube in 8 (2D) or 6 (3D) cells per direction, every
  /// boundary essential: an FE ring, a transition ring, a meshfree core.
  template <int dim>
  void
  make_mesh(dealii::Triangulation<dim> &tria)
  {
    dealii::GridGenerator::subdivided_hyper_cube(tria, dim == 2 ? 8 : 6);
  }

  template <int dim>
  dealii::Quadrature<dim>
  random_rule(std::mt19937 &g, const unsigned int n)
  {
    std::vector<dealii::Point<dim>> points;
    for (unsigned int q = 0; q < n; ++q)
      points.push_back(test_support::random_point<dim>(g, 0.01, 0.99));
    return dealii::Quadrature<dim>(points, std::vector<double>(n, 1.0 / n));
  }

  /// The largest error, per zone, with which @p space reproduces the
  /// monomials of degree <= @p degree (values, and gradients times the cell
  /// diameter) at random points of every cell.
  template <int dim>
  std::array<double, 3>
  worst_reproduction_error(const dealii::Triangulation<dim> &tria,
                           const HybridSpace<dim>           &space,
                           const unsigned int                degree,
                           std::mt19937                     &g)
  {
    const Meshfree::PolynomialBasis<dim> basis(degree);
    std::array<double, 3>                worst{{0, 0, 0}};
    CellShapeData<dim>                   data;
    for (const auto &cell : tria.active_cell_iterators())
      {
        const auto rule = random_rule<dim>(g, 3);
        space.reinit(cell, rule, data);
        for (unsigned int q = 0; q < data.n_points(); ++q)
          for (unsigned int t = 0; t < basis.size(); ++t)
            {
              const auto            &a = basis.exponents(t);
              double                 v = 0;
              dealii::Tensor<1, dim> grad;
              for (unsigned int i = 0; i < data.n_dofs(); ++i)
                {
                  const double p = Meshfree::PolynomialBasis<dim>::monomial(
                    space.dof_position(data.dofs[i]), a);
                  v += data.value(i, q) * p;
                  grad += data.gradient(i, q) * p;
                }
              dealii::Tensor<1, dim>
                exact_grad[Meshfree::PolynomialBasis<dim>::max_size];
              basis.gradients(data.points[q], exact_grad);
              const double e =
                std::max(std::abs(v - Meshfree::PolynomialBasis<dim>::monomial(
                                        data.points[q], a)),
                         (grad - exact_grad[t]).norm() * cell->diameter());
              auto &w = worst[static_cast<unsigned int>(space.zone(cell))];
              w       = std::max(w, e);
            }
      }
    return worst;
  }

  /// Calls @p check(tria, space, degree, refinement) for the hybrid of
  /// degree 1 and 2 on make_mesh() (and degree-1 particles with a Q2
  /// band), blended and bridging, with particles at the vertices and at
  /// those of the once refined mesh.
  template <int dim, typename Check>
  void
  for_each_hybrid(const Check &check)
  {
    for (const auto coupling : {Coupling::blended, Coupling::bridging})
      for (const unsigned int refinement : {0u, 1u})
        for (const auto [degree, band] :
             {std::pair<unsigned, unsigned>{1, 1}, {2, 2}, {1, 2}})
          {
            dealii::Triangulation<dim> tria;
            make_mesh(tria);
            HybridSettings settings;
            settings.degree              = degree;
            settings.fe_degree           = band;
            settings.particle_refinement = refinement;
            settings.coupling            = coupling;
            const HybridSpace<dim> space(tria, {0}, settings);
            SCOPED_TRACE(to_string(coupling) + ", Q" + std::to_string(band) +
                         " band");
            check(tria, space, degree, refinement);
          }
  }
} // namespace

template <typename T>
class HybridSpaceTest : public ::testing::Test
{};
using HybridDimensions = ::testing::Types<std::integral_constant<int, 2>,
                                          std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(HybridSpaceTest, HybridDimensions);

// FE part plus particles reproduce every polynomial of degree <= p, with
// gradients, at random points of FE, transition and meshfree cells.
TYPED_TEST(HybridSpaceTest, ReproducesPolynomialsInEveryZone)
{
  constexpr int dim = TypeParam::value;
  std::mt19937  g(17);
  for_each_hybrid<dim>([&g](const dealii::Triangulation<dim> &tria,
                            const HybridSpace<dim>           &space,
                            const unsigned int                degree,
                            const unsigned int                refinement) {
    const auto counts = space.zone_counts();
    ASSERT_GT(counts[0], 0u);
    ASSERT_GT(counts[1], 0u);
    ASSERT_GT(counts[2], 0u);
    const auto worst = worst_reproduction_error(tria, space, degree, g);
    for (unsigned int z = 0; z < 3; ++z)
      EXPECT_LT(worst[z], 1e-12)
        << "degree " << degree << ", particle refinement " << refinement
        << ", zone " << to_string(Zone(z));
  });
}

// u_h with random coefficients is continuous across faces between zones.
TYPED_TEST(HybridSpaceTest, ContinuousAcrossZoneInterfaces)
{
  constexpr int dim = TypeParam::value;
  std::mt19937  g(23);
  for_each_hybrid<dim>([&g](const dealii::Triangulation<dim> &tria,
                            const HybridSpace<dim>           &space,
                            const unsigned int                degree,
                            const unsigned int                refinement) {
    std::uniform_real_distribution<double> coefficient(-1, 1);
    std::vector<double>                    u(space.n_dofs());
    for (auto &c : u)
      c = coefficient(g);
    const dealii::QGauss<dim - 1> face_rule(3);
    CellShapeData<dim>            a, b;
    double                        worst        = 0;
    unsigned int                  n_interfaces = 0;
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          if (cell->at_boundary(f))
            continue;
          const auto neighbour = cell->neighbor(f);
          if (space.zone(cell) == space.zone(neighbour) ||
              space.zone(cell) > space.zone(neighbour))
            continue;
          ++n_interfaces;
          space.reinit_face(cell, f, face_rule, a);
          std::vector<dealii::Point<dim>> unit;
          for (const auto &x : a.points)
            unit.push_back(
              space.mapping().transform_real_to_unit_cell(neighbour, x));
          space.reinit(neighbour, dealii::Quadrature<dim>(unit), b);
          for (unsigned int q = 0; q < a.n_points(); ++q)
            {
              double ua = 0, ub = 0;
              for (unsigned int i = 0; i < a.n_dofs(); ++i)
                ua += u[a.dofs[i]] * a.value(i, q);
              for (unsigned int i = 0; i < b.n_dofs(); ++i)
                ub += u[b.dofs[i]] * b.value(i, q);
              worst = std::max(worst, std::abs(ua - ub));
            }
        }
    EXPECT_GT(n_interfaces, 0u) << "degree " << degree;
    EXPECT_LT(worst, 1e-12)
      << "degree " << degree << ", particle refinement " << refinement;
  });
}

TEST(HybridSpace, RefusesMissingEssentialBoundary)
{
  dealii::Triangulation<2> tria;
  make_mesh(tria);
  EXPECT_THROW(HybridSpace<2>(tria, {}, HybridSettings()),
               dealii::ExceptionBase);
  EXPECT_THROW(HybridSpace<2>(tria, {7}, HybridSettings()),
               dealii::ExceptionBase);
}

// A band of fixed width keeps its area under refinement: on the unit square
// with every side essential and width 1/4, the FE cells cover 1 - (1/2)^2
// of the domain on every level (one layer alone covers 1 - (1 - 2h)^2).
TEST(HybridSpace, FixedWidthBandKeepsItsArea)
{
  for (const unsigned int refinements : {3u, 4u, 5u})
    {
      dealii::Triangulation<2> tria;
      dealii::GridGenerator::hyper_cube(tria);
      tria.refine_global(refinements);
      HybridSettings settings;
      settings.fe_band_width = 0.25;
      const HybridSpace<2> space(tria, {0}, settings);
      double               fe_area = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (space.zone(cell) == Zone::fe)
          fe_area += cell->measure();
      EXPECT_NEAR(fe_area, 0.75, 1e-12) << refinements << " refinements";
      EXPECT_GT(space.zone_counts()[2], 0u);
    }
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::hyper_cube(tria);
  tria.refine_global(3);
  HybridSettings settings;
  settings.fe_band_width = -1;
  EXPECT_THROW(HybridSpace<2>(tria, {0}, settings), dealii::ExceptionBase);
  settings.fe_band_width = 0;
  settings.degree        = 2;
  settings.fe_degree     = 1;
  EXPECT_THROW(HybridSpace<2>(tria, {0}, settings), dealii::ExceptionBase);
}

// Particles at the vertices of the once refined mesh that are not FE nodes:
// for degree 2 they are the Q2 nodes outside the band, so FE nodes and
// particles together are the Q2 DoFs of the whole mesh, one per node, and
// the blended basis still reproduces quadratics in every zone.
TEST(HybridSpace, RefinedParticlesSitAtTheQ2NodesOutsideTheBand)
{
  dealii::Triangulation<2> tria;
  make_mesh(tria);
  HybridSettings settings;
  settings.degree              = 2;
  settings.particle_refinement = 1;
  const HybridSpace<2> space(tria, {0}, settings);
  EXPECT_EQ(space.n_dofs(), 17u * 17u);
  EXPECT_EQ(space.particles().size(), space.n_dofs() - space.n_fe_dofs());
  std::set<std::pair<long, long>> nodes;
  for (dealii::types::global_dof_index i = 0; i < space.n_dofs(); ++i)
    {
      const auto x = space.dof_position(i);
      const long a = std::lround(16 * x[0]), b = std::lround(16 * x[1]);
      EXPECT_NEAR(x[0], a / 16., 1e-14);
      EXPECT_NEAR(x[1], b / 16., 1e-14);
      nodes.insert({a, b});
    }
  EXPECT_EQ(nodes.size(), space.n_dofs()) << "a node holds two DoFs";
  EXPECT_EQ(space.default_quadrature_points(), 24u);
  std::mt19937 g(29);
  const auto   worst = worst_reproduction_error(tria, space, 2, g);
  for (unsigned int z = 0; z < 3; ++z)
    EXPECT_LT(worst[z], 1e-12) << "zone " << to_string(Zone(z));
}

// Bridging scale: particles at every vertex, also inside the band, and
// every particle function vanishes at every node of an FE cell and on the
// essential faces (so the solution's trace there is the FE interpolant of
// the Dirichlet data), to round-off.
TEST(HybridSpace, BridgingEnrichmentVanishesAtEveryFENode)
{
  for (const unsigned int degree : {1u, 2u})
    {
      dealii::Triangulation<2> tria;
      make_mesh(tria);
      HybridSettings settings;
      settings.degree   = degree;
      settings.coupling = Coupling::bridging;
      const HybridSpace<2> space(tria, {0}, settings);
      EXPECT_EQ(space.particles().size(), tria.n_vertices());
      EXPECT_EQ(space.name(),
                "hybrid-bridging-q" + std::to_string(degree) + "-mls-" +
                  std::to_string(degree));
      const dealii::FE_Q<2>       fe(degree);
      const dealii::Quadrature<2> nodes(fe.get_unit_support_points());
      CellShapeData<2>            data;
      double                      worst = 0, largest = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (space.zone(cell) == Zone::fe)
          {
            space.reinit(cell, nodes, data);
            for (unsigned int i = 0; i < data.n_dofs(); ++i)
              if (data.dofs[i] >= space.n_fe_dofs())
                for (unsigned int q = 0; q < data.n_points(); ++q)
                  worst = std::max(worst, std::abs(data.value(i, q)));
            // So it does on the essential faces, between the nodes too.
            for (const unsigned int f : cell->face_indices())
              if (cell->at_boundary(f))
                {
                  space.reinit_face(cell, f, dealii::QGauss<1>(3), data);
                  for (unsigned int i = 0; i < data.n_dofs(); ++i)
                    if (data.dofs[i] >= space.n_fe_dofs())
                      for (unsigned int q = 0; q < data.n_points(); ++q)
                        worst = std::max(worst, std::abs(data.value(i, q)));
                }
            // Inside the cell the enrichment is alive.
            const dealii::QGauss<2> gauss(2);
            space.reinit(cell, gauss, data);
            for (unsigned int i = 0; i < data.n_dofs(); ++i)
              if (data.dofs[i] >= space.n_fe_dofs())
                for (unsigned int q = 0; q < data.n_points(); ++q)
                  largest = std::max(largest, std::abs(data.value(i, q)));
          }
      EXPECT_LT(worst, 1e-13) << "degree " << degree;
      EXPECT_GT(largest, 1e-3) << "degree " << degree;
    }
}

// Where the band covers every cell, the enrichment's combination
// sum_J p(x_J) (Phi_J - I_h Phi_J) vanishes: the bridging hybrid refuses.
TEST(HybridSpace, BridgingRefusesABandOverTheWholeMesh)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 4);
  HybridSettings settings;
  settings.coupling    = Coupling::bridging;
  settings.n_fe_layers = 2;
  EXPECT_THROW(HybridSpace<2>(tria, {0}, settings), dealii::ExceptionBase);
  settings.coupling = Coupling::blended;
  EXPECT_NO_THROW(HybridSpace<2>(tria, {0}, settings));
}



// Faces between materials seed the band as essential faces do: the cells on
// either side of the interface x = 1/2 become FE cells (and their
// neighbours transition cells), those away from it and from the essential
// boundary stay meshfree. A mesh of one material is refused by name.
TEST(HybridSpace, BandFollowsMaterialInterfaces)
{
  dealii::Triangulation<2> tria;
  // Colorized: boundary id 0 is the edge x = 0 only.
  dealii::GridGenerator::subdivided_hyper_cube(tria, 12, 0, 1, true);
  for (const auto &cell : tria.active_cell_iterators())
    cell->set_material_id(cell->center()[0] > 0.5 ? 2 : 1);
  HybridSettings settings;
  settings.fe_band_at_interfaces = true;
  const HybridSpace<2> space(tria, {0}, settings);
  unsigned int         at_interface = 0, away = 0;
  for (const auto &cell : tria.active_cell_iterators())
    {
      const double x = cell->center()[0], y = cell->center()[1];
      if (std::abs(x - 0.5) < 1. / 12)
        {
          EXPECT_EQ(space.zone(cell), Zone::fe) << cell->center();
          ++at_interface;
        }
      else if (std::abs(x - 0.5) > 3. / 12 && x > 3. / 12 && y > 3. / 12 &&
               y < 9. / 12)
        {
          EXPECT_EQ(space.zone(cell), Zone::meshfree) << cell->center();
          ++away;
        }
    }
  EXPECT_EQ(at_interface, 24u);
  EXPECT_GT(away, 0u);
  HybridSettings       plain;
  const HybridSpace<2> without(tria, {0}, plain);
  for (const auto &cell : tria.active_cell_iterators())
    if (std::abs(cell->center()[0] - 0.5) < 1. / 12 &&
        std::abs(cell->center()[1] - 0.5) < 0.2)
      EXPECT_EQ(without.zone(cell), Zone::meshfree);
  for (const auto &cell : tria.active_cell_iterators())
    cell->set_material_id(0);
  EXPECT_THROW(HybridSpace<2>(tria, {0}, settings), dealii::ExceptionBase);
}

// Method/Interior dilation: the supports that reach no transition cell
// shrink to the interior dilation, those that reach one keep the full one
// (their moment matrices bridge the band's missing particles), and the
// space still reproduces the quadratics in every zone, blended and
// bridging.
TEST(HybridSpace, InteriorDilationShrinksOnlySupportsAwayFromTheTransition)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 24);
  for (const auto &[coupling, shape] :
       {std::pair(Coupling::blended, Meshfree::SupportShape::ball),
        std::pair(Coupling::bridging, Meshfree::SupportShape::ball),
        std::pair(Coupling::blended, Meshfree::SupportShape::box)})
    {
      HybridSettings settings;
      settings.degree                   = 2;
      settings.coupling                 = coupling;
      settings.shape                    = shape;
      settings.interior_dilation        = 3.0;
      const bool                    box = shape == Meshfree::SupportShape::box;
      const HybridSpace<2>          space(tria, {0}, settings);
      const double                  h = 1. / 24;
      std::vector<dealii::Point<2>> transition;
      for (const auto &cell : tria.active_cell_iterators())
        if (space.zone(cell) == Zone::transition)
          for (const unsigned int v : cell->vertex_indices())
            transition.push_back(cell->vertex(v));
      unsigned int small = 0, large = 0;
      const auto  &cloud = space.particles();
      for (unsigned int j = 0; j < cloud.size(); ++j)
        {
          // The distance in the support's own norm (max norm for boxes).
          double nearest = 1e9;
          for (const auto &x : transition)
            {
              const auto d = x - cloud.position(j);
              nearest      = std::min(nearest,
                                 box ? std::max(std::abs(d[0]), std::abs(d[1]))
                                          : d.norm());
            }
          const double r = cloud.radii(j)[0];
          if (std::abs(r - 3.0 * h) < 1e-12)
            {
              ++small;
              EXPECT_GT(nearest, 3.5 * h) << cloud.position(j);
            }
          else
            {
              ++large;
              EXPECT_NEAR(r, 3.5 * h, 1e-12);
            }
        }
      EXPECT_GT(small, 50u);
      EXPECT_GT(large, 50u);
      std::mt19937 g(31);
      const auto   worst = worst_reproduction_error(tria, space, 2, g);
      for (unsigned int z = 0; z < 3; ++z)
        EXPECT_LT(worst[z], 1e-11) << "zone " << to_string(Zone(z));
    }
  HybridSettings too_large;
  too_large.degree            = 2;
  too_large.interior_dilation = 4;
  EXPECT_THROW(HybridSpace<2>(tria, {0}, too_large), dealii::ExceptionBase);
}
