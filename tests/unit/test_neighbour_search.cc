#include <meshblend/meshfree/neighbour_search.h>

#include "test_helpers.h"

using namespace meshblend;
using namespace meshblend::Meshfree;

template <typename T>
class NeighbourSearchTest : public ::testing::Test
{};
TYPED_TEST_SUITE(NeighbourSearchTest, test_support::Dimensions);

TYPED_TEST(NeighbourSearchTest, AgreesWithBruteForce)
{
  constexpr int                          dim = TypeParam::value;
  std::mt19937                           g(21);
  std::uniform_real_distribution<double> radius(0.05, 0.3);
  ParticleCloud<dim>                     cloud;
  for (unsigned int j = 0; j < 300; ++j)
    {
      dealii::Tensor<1, dim> r;
      for (unsigned int k = 0; k < dim; ++k)
        r[k] = radius(g);
      cloud.add(test_support::random_point<dim>(g, 0, 1), r);
    }
  for (const auto shape : {SupportShape::ball, SupportShape::box})
    {
      const NeighbourSearch<dim> search(cloud, shape);
      const Kernel<dim>          kernel(KernelType::wendland_c2, shape);
      for (unsigned int trial = 0; trial < 40; ++trial)
        {
          const auto x = test_support::random_point<dim>(g, -0.1, 1.1);
          std::vector<unsigned int> brute;
          for (unsigned int j = 0; j < cloud.size(); ++j)
            if (kernel.value(x - cloud.position(j), cloud.radii(j)) > 0)
              brute.push_back(j);
          EXPECT_EQ(search.particles_covering(x), brute);

          // Box query: brute force by dense sampling would be inexact, so
          // compare with the exact geometric test written independently.
          const auto lo = test_support::random_point<dim>(g, 0, 0.8);
          auto       hi = lo;
          for (unsigned int k = 0; k < dim; ++k)
            hi[k] += 0.15;
          const dealii::BoundingBox<dim> box(std::make_pair(lo, hi));
          std::vector<unsigned int>      meeting;
          for (unsigned int j = 0; j < cloud.size(); ++j)
            {
              // Nearest point of the box to x_j, mapped into the support.
              dealii::Tensor<1, dim> d;
              for (unsigned int k = 0; k < dim; ++k)
                d[k] = std::clamp(cloud.position(j)[k], lo[k], hi[k]) -
                       cloud.position(j)[k];
              if (kernel.covers(d, cloud.radii(j)))
                meeting.push_back(j);
            }
          EXPECT_EQ(search.particles_meeting(box), meeting);
        }
    }
  const NeighbourSearch<dim> search(cloud, SupportShape::ball);
  const auto                 x       = test_support::random_point<dim>(g, 0, 1);
  const auto                 nearest = search.nearest_particles(x, 5);
  ASSERT_EQ(nearest.size(), 5u);
  std::vector<std::pair<double, unsigned int>> by_distance;
  for (unsigned int j = 0; j < cloud.size(); ++j)
    by_distance.emplace_back(cloud.position(j).distance(x), j);
  std::sort(by_distance.begin(), by_distance.end());
  for (unsigned int i = 0; i < 5; ++i)
    EXPECT_EQ(nearest[i], by_distance[i].second);
}



// The bits mark_covered_points sets (for the sparsity pattern) are the
// points where a particle's weight is nonzero, plus points within a
// relative 1e-9 of a support's edge: a superset, whatever the rounding
// of the points.
TYPED_TEST(NeighbourSearchTest, MarksThePointsEachSupportCovers)
{
  constexpr int                          dim = TypeParam::value;
  std::mt19937                           g(5);
  std::uniform_real_distribution<double> radius(0.1, 0.4);
  ParticleCloud<dim>                     cloud;
  for (unsigned int j = 0; j < 30; ++j)
    {
      dealii::Tensor<1, dim> r;
      for (unsigned int k = 0; k < dim; ++k)
        r[k] = radius(g);
      cloud.add(test_support::random_point<dim>(g, 0, 1), r);
    }
  std::vector<dealii::Point<dim>> points;
  for (unsigned int q = 0; q < 70; ++q) // two words per particle
    points.push_back(test_support::random_point<dim>(g, 0, 1));
  // On the edge of particle 0's support (first direction), and just
  // outside it.
  points[3] = cloud.position(0);
  points[3][0] += cloud.radii(0)[0];
  points[4] = cloud.position(0);
  points[4][0] += 1.001 * cloud.radii(0)[0];
  std::vector<unsigned int> ids(cloud.size());
  for (unsigned int j = 0; j < ids.size(); ++j)
    ids[j] = j;
  for (const auto shape : {SupportShape::ball, SupportShape::box})
    {
      const NeighbourSearch<dim> search(cloud, shape);
      const Kernel<dim>          kernel(KernelType::wendland_c2, shape);
      std::vector<std::uint64_t> bits((ids.size() + 1) * 2, 0);
      search.mark_covered_points(ids, points, 1, bits);
      for (unsigned int q = 0; q < 2 * 64; ++q)
        EXPECT_EQ(bits[q / 64] >> (q % 64) & 1, 0u) << "row 0 is not asked for";
      for (unsigned int j = 0; j < ids.size(); ++j)
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            const bool marked = (bits[(j + 1) * 2 + q / 64] >> (q % 64)) & 1;
            const bool expected =
              (j == 0 && q == 3) ||
              kernel.value(points[q] - cloud.position(j), cloud.radii(j)) > 0;
            EXPECT_EQ(marked, expected) << "particle " << j << ", point " << q;
          }
    }
}
