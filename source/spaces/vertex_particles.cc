#include <deal.II/base/exceptions.h>

#include <meshblend/base/hashed_random.h>
#include <meshblend/spaces/vertex_particles.h>

#include <cmath>
#include <random>

namespace meshblend
{
  namespace Spaces
  {
    template <int dim>
    Meshfree::ParticleCloud<dim>
    vertex_particles(const dealii::Triangulation<dim> &mesh,
                     const double                      dilation,
                     const double                      perturbation,
                     const unsigned int                seed,
                     const std::vector<bool>          &skip,
                     const bool                        per_direction,
                     const PerturbationDraws           draws)
    {
      Meshfree::ParticleCloud<dim> cloud;
      // Nodal spacing per vertex: the largest cell size around it, so that
      // every cell the vertex touches lies well inside its support.
      const auto                         &vertices = mesh.get_vertices();
      std::vector<double>                 spacing(vertices.size(), 0.);
      std::vector<double>                 volume(vertices.size(), 0.);
      std::vector<bool>                   on_boundary(vertices.size(), false);
      std::vector<dealii::Tensor<1, dim>> extent(vertices.size());
      for (const auto &cell : mesh.active_cell_iterators())
        {
          const double h    = cell->diameter() / std::sqrt(double(dim));
          const auto   bbox = cell->bounding_box();
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int d = 0; d < dim; ++d)
              extent[cell->vertex_index(v)][d] =
                std::max(extent[cell->vertex_index(v)][d], bbox.side_length(d));
          for (const unsigned int v : cell->vertex_indices())
            {
              spacing[cell->vertex_index(v)] =
                std::max(spacing[cell->vertex_index(v)], h);
              volume[cell->vertex_index(v)] +=
                cell->measure() / cell->n_vertices();
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              for (const unsigned int v : cell->face(f)->vertex_indices())
                on_boundary[cell->face(f)->vertex_index(v)] = true;
        }
      std::mt19937                           generator(seed);
      std::uniform_real_distribution<double> shift(-1, 1);
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (spacing[v] > 0 && (skip.empty() || !skip[v]))
          {
            dealii::Point<dim> x = vertices[v];
            // Boundary particles stay put, so that the domain stays covered.
            if (perturbation > 0 && !on_boundary[v])
              {
                if (draws == PerturbationDraws::position)
                  x = perturbed_position(vertices[v],
                                         perturbation * spacing[v],
                                         seed);
                else
                  for (unsigned int k = 0; k < dim; ++k)
                    x[k] += perturbation * spacing[v] * shift(generator);
              }
            if (per_direction)
              cloud.add(x, dilation * extent[v], volume[v]);
            else
              cloud.add(x, dilation * spacing[v], volume[v]);
          }
      return cloud;
    }



    template <int dim>
    dealii::Point<dim>
    perturbed_position(const dealii::Point<dim> &vertex,
                       const double              amplitude,
                       const unsigned int        seed)
    {
      const std::uint64_t name = Base::name_of_point(vertex, seed);
      dealii::Point<dim>  x    = vertex;
      for (unsigned int k = 0; k < dim; ++k)
        x[k] += amplitude * Base::uniform_of_name(name + k);
      return x;
    }



    template dealii::Point<1>
    perturbed_position(const dealii::Point<1> &, double, unsigned int);
    template dealii::Point<2>
    perturbed_position(const dealii::Point<2> &, double, unsigned int);
    template dealii::Point<3>
    perturbed_position(const dealii::Point<3> &, double, unsigned int);
    template Meshfree::ParticleCloud<1>
    vertex_particles(const dealii::Triangulation<1> &,
                     double,
                     double,
                     unsigned int,
                     const std::vector<bool> &,
                     bool,
                     PerturbationDraws);
    template Meshfree::ParticleCloud<2>
    vertex_particles(const dealii::Triangulation<2> &,
                     double,
                     double,
                     unsigned int,
                     const std::vector<bool> &,
                     bool,
                     PerturbationDraws);
    template Meshfree::ParticleCloud<3>
    vertex_particles(const dealii::Triangulation<3> &,
                     double,
                     double,
                     unsigned int,
                     const std::vector<bool> &,
                     bool,
                     PerturbationDraws);
  } // namespace Spaces
} // namespace meshblend
