#include <deal.II/base/exceptions.h>

#include <deal.II/numerics/rtree.h>

#include <meshblend/meshfree/neighbour_search.h>

#include <algorithm>
#include <cmath>

namespace meshblend
{
  namespace Meshfree
  {
    namespace bgi = boost::geometry::index;

    template <int dim>
    struct NeighbourSearch<dim>::Tree
    {
      using BoxEntry = std::pair<dealii::BoundingBox<dim>, unsigned int>;
      std::vector<BoxEntry>                                      boxes;
      dealii::RTree<BoxEntry>                                    box_tree;
      dealii::RTree<std::pair<dealii::Point<dim>, unsigned int>> centre_tree;
    };



    template <int dim>
    NeighbourSearch<dim>::NeighbourSearch(const ParticleCloud<dim> &cloud,
                                          const SupportShape        shape)
        : cloud(cloud)
        , shape(shape)
        , tree(std::make_unique<Tree>())
    {
      std::vector<std::pair<dealii::Point<dim>, unsigned int>> centres;
      tree->boxes.reserve(cloud.size());
      centres.reserve(cloud.size());
      for (unsigned int j = 0; j < cloud.size(); ++j)
        {
          tree->boxes.emplace_back(cloud.support_box(j), j);
          centres.emplace_back(cloud.position(j), j);
        }
      tree->box_tree    = dealii::pack_rtree(tree->boxes);
      tree->centre_tree = dealii::pack_rtree(centres);
    }



    template <int dim>
    NeighbourSearch<dim>::~NeighbourSearch() = default;



    template <int dim>
    std::vector<unsigned int>
    NeighbourSearch<dim>::particles_covering(const dealii::Point<dim> &x) const
    {
      std::vector<typename Tree::BoxEntry> hits;
      tree->box_tree.query(bgi::intersects(x), std::back_inserter(hits));
      std::vector<unsigned int> result;
      const Kernel<dim>         geometry(KernelType::cubic_spline, shape);
      for (const auto &hit : hits)
        if (geometry.covers(x - cloud.position(hit.second),
                            cloud.radii(hit.second)))
          result.push_back(hit.second);
      std::sort(result.begin(), result.end());
      return result;
    }



    template <int dim>
    std::vector<unsigned int>
    NeighbourSearch<dim>::particles_meeting(
      const dealii::BoundingBox<dim> &box) const
    {
      std::vector<typename Tree::BoxEntry> hits;
      tree->box_tree.query(bgi::intersects(box), std::back_inserter(hits));
      std::vector<unsigned int> result;
      result.reserve(hits.size());
      for (const auto &hit : hits)
        {
          const unsigned int j = hit.second;
          if (shape == SupportShape::ball)
            {
              // The point of the box nearest to the centre, in the support's
              // scaled coordinates: meets if it lies strictly inside.
              const auto &x  = cloud.position(j);
              const auto &r  = cloud.radii(j);
              double      d2 = 0;
              for (unsigned int k = 0; k < dim; ++k)
                {
                  const double nearest =
                    std::clamp(x[k],
                               box.get_boundary_points().first[k],
                               box.get_boundary_points().second[k]);
                  d2 += ((nearest - x[k]) / r[k]) * ((nearest - x[k]) / r[k]);
                }
              if (d2 >= 1)
                continue;
            }
          else
            {
              // Open support box against the closed query box.
              bool meets = true;
              for (unsigned int k = 0; k < dim; ++k)
                meets = meets &&
                        hit.first.get_boundary_points().first[k] <
                          box.get_boundary_points().second[k] &&
                        hit.first.get_boundary_points().second[k] >
                          box.get_boundary_points().first[k];
              if (!meets)
                continue;
            }
          result.push_back(j);
        }
      std::sort(result.begin(), result.end());
      return result;
    }



    template <int dim>
    void
    NeighbourSearch<dim>::mark_covered_points(
      const std::vector<unsigned int>       &ids,
      const std::vector<dealii::Point<dim>> &points,
      const unsigned int                     first_row,
      std::vector<std::uint64_t>            &bits) const
    {
      const std::size_t words = (points.size() + 63) / 64;
      Assert(bits.size() >= (first_row + ids.size()) * words,
             dealii::ExcInternalError());
      constexpr double margin = 1 + 1e-9;
      for (unsigned int k = 0; k < ids.size(); ++k)
        {
          const auto    &x    = cloud.position(ids[k]);
          const auto    &r    = cloud.radii(ids[k]);
          std::uint64_t *word = bits.data() + (first_row + k) * words;
          for (unsigned int q = 0; q < points.size(); ++q)
            {
              bool covered = true;
              if (shape == SupportShape::ball)
                {
                  double r2 = 0;
                  for (unsigned int d = 0; d < dim; ++d)
                    r2 += ((points[q][d] - x[d]) / r[d]) *
                          ((points[q][d] - x[d]) / r[d]);
                  covered = r2 < margin * margin;
                }
              else
                for (unsigned int d = 0; d < dim && covered; ++d)
                  covered = std::abs(points[q][d] - x[d]) < margin * r[d];
              if (covered)
                word[q / 64] |= std::uint64_t(1) << (q % 64);
            }
        }
    }



    template <int dim>
    std::vector<unsigned int>
    NeighbourSearch<dim>::nearest_particles(const dealii::Point<dim> &x,
                                            const unsigned int        k) const
    {
      std::vector<std::pair<dealii::Point<dim>, unsigned int>> hits;
      tree->centre_tree.query(bgi::nearest(x, k), std::back_inserter(hits));
      std::sort(hits.begin(), hits.end(), [&x](const auto &a, const auto &b) {
        const double da = a.first.distance_square(x);
        const double db = b.first.distance_square(x);
        return da < db || (da == db && a.second < b.second);
      });
      std::vector<unsigned int> result;
      for (const auto &hit : hits)
        result.push_back(hit.second);
      return result;
    }



    template class NeighbourSearch<1>;
    template class NeighbourSearch<2>;
    template class NeighbourSearch<3>;
  } // namespace Meshfree
} // namespace meshblend
