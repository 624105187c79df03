#include <deal.II/base/exceptions.h>

#include <deal.II/numerics/rtree.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/spaces/checkerboard.h>

#include <deque>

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
      // The coloured vertices in an R-tree, for the nearest one.
      std::vector<std::pair<dealii::Point<dim>, unsigned int>> coloured;
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (colour[v] != 0)
          coloured.emplace_back(vertices[v], v);
      const auto tree    = dealii::pack_rtree(coloured);
      const auto nearest = [&](const dealii::Point<dim> &x) {
        std::vector<std::pair<dealii::Point<dim>, unsigned int>> found;
        tree.query(boost::geometry::index::nearest(x, 1),
                   std::back_inserter(found));
        AssertThrow(!found.empty(), dealii::ExcInternalError());
        return found.front().second;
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
