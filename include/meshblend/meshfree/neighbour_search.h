#ifndef meshblend_meshfree_neighbour_search_h
#define meshblend_meshfree_neighbour_search_h

#include <deal.II/base/config.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>

#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/particle_cloud.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * Which particle supports cover a point or meet a box. The supports'
     * bounding boxes go into one deal.II R-tree (boost geometry, packed
     * once); a query returns the tree's candidates filtered by the exact
     * support shape, sorted by index so that results are reproducible.
     *
     * @code
     * Meshfree::NeighbourSearch<2> search(cloud, SupportShape::ball);
     * const auto ids = search.particles_covering(x);
     * @endcode
     */
    template <int dim>
    class NeighbourSearch
    {
    public:
      /// Packs the tree. @p cloud must outlive this object and not change.
      NeighbourSearch(const ParticleCloud<dim> &cloud, SupportShape shape);
      ~NeighbourSearch();

      /// Particles whose support contains @p x strictly (w_j(x) > 0).
      std::vector<unsigned int>
      particles_covering(const dealii::Point<dim> &x) const;

      /// Particles whose support meets the box @p box (sorted, no duplicates).
      std::vector<unsigned int>
      particles_meeting(const dealii::BoundingBox<dim> &box) const;

      /**
       * Which of @p points each particle of @p ids covers, as bits: bit
       * q % 64 of word (first_row + k) * words + q / 64 of @p bits for
       * particle ids[k] and point q, words = (points.size() + 63) / 64
       * (the words must exist; bits are only set). A point within a
       * relative 1e-9 of a support's edge counts as covered, so that the
       * answer contains every point where the particle's weight is
       * nonzero even when the points were computed with another rounding
       * than the assembly's (the same mapping and rule, another order of
       * operations).
       */
      void
      mark_covered_points(const std::vector<unsigned int>       &ids,
                          const std::vector<dealii::Point<dim>> &points,
                          unsigned int                           first_row,
                          std::vector<std::uint64_t>            &bits) const;

      /// The @p k particles nearest to @p x by centre distance, nearest first.
      std::vector<unsigned int>
      nearest_particles(const dealii::Point<dim> &x, unsigned int k) const;

    private:
      const ParticleCloud<dim> &cloud;
      SupportShape              shape;
      struct Tree;
      std::unique_ptr<Tree> tree;
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
