#include <deal.II/base/exceptions.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/spaces/checkerboard.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_map>

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      /// +1 or -1 for each vertex (0 for unused ones), breadth first along
      /// the edges of the active cells.
      template <int dim>
      std::vector<int>
      vertex_colours(const dealii::Triangulation<dim> &triangulation)
      {
        const unsigned int                     n = triangulation.n_vertices();
        std::vector<std::vector<unsigned int>> neighbours(n);
        const auto link = [&](unsigned int a, unsigned int b) {
          neighbours[a].push_back(b);
          neighbours[b].push_back(a);
        };
        for (const auto &cell : triangulation.active_cell_iterators())
          if constexpr (dim == 1)
            link(cell->vertex_index(0), cell->vertex_index(1));
          else
            for (const unsigned int l : cell->line_indices())
              link(cell->line(l)->vertex_index(0),
                   cell->line(l)->vertex_index(1));
        std::vector<int>         colour(n, 0);
        std::deque<unsigned int> next;
        for (unsigned int start = 0; start < n; ++start)
          {
            if (colour[start] != 0 || neighbours[start].empty())
              continue;
            colour[start] = 1;
            next.push_back(start);
            while (!next.empty())
              {
                const unsigned int v = next.front();
                next.pop_front();
                for (const unsigned int w : neighbours[v])
                  if (colour[w] == 0)
                    {
                      colour[w] = -colour[v];
                      next.push_back(w);
                    }
              }
          }
        return colour;
      }
    } // namespace



    template <int dim>
    std::vector<double>
    checkerboard_signs(const dealii::Triangulation<dim> &triangulation,
                       const ApproximationSpace<dim>    &space,
                       const dealii::IndexSet           &dofs)
    {
      if (Base::is_distributed(triangulation))
        return {};
      const std::vector<int> colour   = vertex_colours(triangulation);
      const auto            &vertices = triangulation.get_vertices();
      // The vertices in buckets of about one cell, for the nearest vertex.
      double h = std::numeric_limits<double>::max();
      for (const auto &cell : triangulation.active_cell_iterators())
        h = std::min(h, cell->minimum_vertex_distance());
      using Key      = std::array<long, dim>;
      const auto key = [h](const dealii::Point<dim> &x) {
        Key k;
        for (unsigned int d = 0; d < dim; ++d)
          k[d] = long(std::floor(x[d] / h));
        return k;
      };
      const auto hash = [](const Key &k) {
        std::size_t v = 0;
        for (unsigned int d = 0; d < dim; ++d)
          v = v * 1000003u ^ std::size_t(k[d]);
        return v;
      };
      std::unordered_map<Key, std::vector<unsigned int>, decltype(hash)>
        buckets(vertices.size(), hash);
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (colour[v] != 0)
          buckets[key(vertices[v])].push_back(v);
      const auto nearest = [&](const dealii::Point<dim> &x) {
        const Key    centre = key(x);
        unsigned int best   = dealii::numbers::invalid_unsigned_int;
        double       best_d = std::numeric_limits<double>::max();
        // Boxes of buckets around x, wider by one bucket each time, until
        // the nearest vertex found is closer than any outside the box.
        for (long ring = 1; ring <= 64; ++ring)
          {
            const long width = 2 * ring + 1;
            long       n     = 1;
            for (unsigned int d = 0; d < dim; ++d)
              n *= width;
            for (long t = 0; t < n; ++t)
              {
                Key  k    = centre;
                long rest = t;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    k[d] += rest % width - ring;
                    rest /= width;
                  }
                const auto it = buckets.find(k);
                if (it == buckets.end())
                  continue;
                for (const unsigned int v : it->second)
                  if (x.distance_square(vertices[v]) < best_d)
                    {
                      best_d = x.distance_square(vertices[v]);
                      best   = v;
                    }
              }
            if (best_d <= (ring * h) * (ring * h))
              break;
          }
        Assert(best != dealii::numbers::invalid_unsigned_int,
               dealii::ExcInternalError());
        return best;
      };
      const auto          positions = space.positions_of(dofs);
      std::vector<double> signs(positions.size());
      for (unsigned int i = 0; i < positions.size(); ++i)
        signs[i] = colour[nearest(positions[i])];
      return signs;
    }



#define MESHBLEND_INSTANTIATE(dim)                      \
  template std::vector<double> checkerboard_signs<dim>( \
    const dealii::Triangulation<dim> &,                 \
    const ApproximationSpace<dim> &,                    \
    const dealii::IndexSet &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Spaces
} // namespace meshblend
