#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/fe/mapping_q1.h>

#include <meshblend/base/cells_holding.h>

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

using namespace meshblend;

namespace
{
  /// The active cell indices of @p found.
  template <typename Found>
  std::set<unsigned int>
  indices(const Found &found)
  {
    std::set<unsigned int> result;
    for (const auto &[cell, unit] : found)
      result.insert(cell->active_cell_index());
    return result;
  }

  /// At every vertex of a distorted mesh and at random points (on faces,
  /// edges and inside cells), the cells holding the point are those that
  /// deal.II's find_all_active_cells_around_point finds.
  template <int dim>
  void
  compare_with_deal_ii(const unsigned int subdivisions)
  {
    dealii::Triangulation<dim> tria;
    dealii::GridGenerator::subdivided_hyper_cube(tria, subdivisions);
    dealii::GridTools::distort_random(0.2, tria, false, 5);
    const dealii::MappingQ1<dim>           mapping;
    dealii::GridTools::Cache<dim>          cache(tria, mapping);
    std::vector<dealii::Point<dim>>        points(tria.get_vertices());
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> unit(0., 1.);
    for (const auto &cell : tria.active_cell_iterators())
      {
        // A face midpoint and an interior point of each cell.
        points.push_back(cell->face(0)->center());
        dealii::Point<dim> reference;
        for (unsigned int d = 0; d < dim; ++d)
          reference[d] = unit(random);
        points.push_back(mapping.transform_unit_to_real_cell(cell, reference));
      }
    unsigned int on_several = 0;
    for (const auto &p : points)
      {
        const auto first =
          dealii::GridTools::find_active_cell_around_point(cache, p);
        ASSERT_EQ(first.first.state(), dealii::IteratorState::valid);
        const auto ours = Base::cells_holding(cache, p, 1e-10, first);
        const auto theirs =
          dealii::GridTools::find_all_active_cells_around_point(
            mapping, tria, p, 1e-10, first);
        EXPECT_EQ(indices(ours), indices(theirs)) << "at " << p;
        on_several += ours.size() > 1;
        // The reference points map back to p, to the tolerance of the
        // mapping's Newton inverse (about 1e-12 here).
        for (const auto &[cell, reference] : ours)
          EXPECT_LT(
            mapping.transform_unit_to_real_cell(cell, reference).distance(p),
            1e-10);
      }
    // The vertices and face midpoints lie in several cells each.
    EXPECT_GE(on_several, tria.n_vertices());
  }
} // namespace



TEST(CellsHolding, FindsTheCellsThatDealIIFinds)
{
  compare_with_deal_ii<1>(7);
  compare_with_deal_ii<2>(6);
  compare_with_deal_ii<3>(3);
}
