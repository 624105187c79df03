#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/rtree.h>

#include <deal.II/distributed/tria_base.h>

#include <meshblend/base/cells_holding.h>
#include <meshblend/base/distributed_mesh.h>
#include <meshblend/physics/nodal_volumes.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace meshblend
{
  namespace Physics
  {
    namespace
    {
      template <int dim>
      bool
      lexicographically_before(const dealii::Point<dim> &a,
                               const dealii::Point<dim> &b)
      {
        for (unsigned int d = 0; d < dim; ++d)
          if (a[d] != b[d])
            return a[d] < b[d];
        return false;
      }



      /// The particle nearest to @p x, ties to the lexicographically
      /// smallest position, with its squared distance.
      template <int dim, typename Tree>
      std::pair<unsigned int, double>
      nearest_particle(const Tree                            &tree,
                       const std::vector<dealii::Point<dim>> &particles,
                       const dealii::Point<dim>              &x)
      {
        std::vector<unsigned int> candidates;
        tree.query(boost::geometry::index::nearest(x, 1u << dim),
                   std::back_inserter(candidates));
        AssertThrow(!candidates.empty(),
                    dealii::ExcMessage("No particles to integrate at."));
        unsigned int best          = candidates[0];
        double       best_distance = x.distance_square(particles[best]);
        for (const auto c : candidates)
          {
            const double distance = x.distance_square(particles[c]);
            if (distance < best_distance ||
                (distance == best_distance &&
                 lexicographically_before(particles[c], particles[best])))
              {
                best          = c;
                best_distance = distance;
              }
          }
        return {best, best_distance};
      }



      /// The smallest support half-width of every particle on every rank.
      template <int dim>
      double
      smallest_support_half_width(const Meshfree::ParticleCloud<dim> &cloud,
                                  const MPI_Comm communicator)
      {
        double smallest = std::numeric_limits<double>::max();
        for (unsigned int j = 0; j < cloud.size(); ++j)
          {
            const auto box = cloud.support_box(j);
            for (unsigned int d = 0; d < dim; ++d)
              smallest =
                std::min(smallest,
                         0.5 * (box.upper_bound(d) - box.lower_bound(d)));
          }
        return dealii::Utilities::MPI::min(smallest, communicator);
      }



      /// The bounding box of the rank's own cells (lower then upper corner).
      template <int dim>
      std::pair<dealii::Point<dim>, dealii::Point<dim>>
      own_cells_box(const dealii::Triangulation<dim> &triangulation)
      {
        dealii::Point<dim> lower, upper;
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = std::numeric_limits<double>::max();
            upper[d] = -std::numeric_limits<double>::max();
          }
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const auto v : cell->vertex_indices())
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lower[d] = std::min(lower[d], cell->vertex(v)[d]);
                  upper[d] = std::max(upper[d], cell->vertex(v)[d]);
                }
        return {lower, upper};
      }



      /// How far @p x lies inside @p box, in the maximum norm (0 outside).
      /// A particle the rank does not hold has a support box of half-width
      /// r that misses the box, so it lies farther than r + depth from
      /// @p x in some direction.
      template <int dim>
      double
      depth_in(const std::pair<dealii::Point<dim>, dealii::Point<dim>> &box,
               const dealii::Point<dim>                                &x)
      {
        double depth = std::numeric_limits<double>::max();
        for (unsigned int d = 0; d < dim; ++d)
          depth = std::min({depth, x[d] - box.first[d], box.second[d] - x[d]});
        return std::max(depth, 0.);
      }



      /// Sums each particle's partial volumes over the ranks and hands the
      /// sums to every rank that holds the particle.
      template <int dim>
      void
      sum_over_ranks(const Spaces::ApproximationSpace<dim> &space,
                     const MPI_Comm                         communicator,
                     std::vector<double>                   &volumes)
      {
        const auto       n_fe        = space.n_fe_dofs();
        const auto       n_particles = space.n_dofs() - n_fe;
        const auto       n_own       = space.n_locally_owned_particles();
        dealii::IndexSet owned(n_particles), relevant(n_particles);
        for (unsigned int j = 0; j < volumes.size(); ++j)
          {
            const auto index = space.global_particle_index(j);
            relevant.add_index(index);
            if (j < n_own)
              owned.add_index(index);
          }
        owned.compress();
        relevant.compress();
        const auto partitioner =
          std::make_shared<dealii::Utilities::MPI::Partitioner>(owned,
                                                                relevant,
                                                                communicator);
        dealii::LinearAlgebra::distributed::Vector<double> sums(partitioner);
        for (unsigned int j = 0; j < volumes.size(); ++j)
          sums(space.global_particle_index(j)) += volumes[j];
        sums.compress(dealii::VectorOperation::add);
        sums.update_ghost_values();
        for (unsigned int j = 0; j < volumes.size(); ++j)
          volumes[j] = sums(space.global_particle_index(j));
      }



      /// 0 for a meshfree cell, 1 for a transition cell, 2 for an FE cell:
      /// the order in which a particle's point prefers the cells holding it.
      unsigned int
      preference(const Spaces::Zone zone)
      {
        return zone == Spaces::Zone::meshfree     ? 0
               : zone == Spaces::Zone::transition ? 1
                                                  : 2;
      }
    } // namespace



    template <int dim>
    std::vector<double>
    nodal_volumes(const dealii::Triangulation<dim>      &triangulation,
                  const Spaces::ApproximationSpace<dim> &space,
                  const dealii::Quadrature<dim>         &gauss)
    {
      const auto                     &cloud = *space.particle_cloud();
      std::vector<dealii::Point<dim>> particles(cloud.size());
      for (unsigned int j = 0; j < cloud.size(); ++j)
        particles[j] = cloud.position(j);
      const bool     distributed = Base::is_distributed(triangulation);
      const MPI_Comm communicator =
        distributed
          ? dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(
              triangulation)
              .get_communicator()
          : MPI_COMM_SELF;
      const double reach = distributed
                             ? smallest_support_half_width(cloud, communicator)
                             : std::numeric_limits<double>::max();

      const auto            tree = dealii::pack_rtree_of_indices(particles);
      dealii::FE_Q<dim>     fe(1);
      dealii::FEValues<dim> fe_values(space.mapping(),
                                      fe,
                                      gauss,
                                      dealii::update_quadrature_points |
                                        dealii::update_JxW_values);
      std::vector<double>   volumes(particles.size(), 0.);
      bool                  out_of_reach = false;
      const auto            own_box      = own_cells_box(triangulation);
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          if ((distributed && !cell->is_locally_owned()) ||
              space.zone(cell) != Spaces::Zone::meshfree)
            continue;
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < gauss.size(); ++q)
            {
              const auto [nearest, distance_square] =
                nearest_particle(tree,
                                 particles,
                                 fe_values.quadrature_point(q));
              out_of_reach =
                out_of_reach ||
                (std::sqrt(distance_square) >
                 reach + depth_in(own_box, fe_values.quadrature_point(q)));
              volumes[nearest] += fe_values.JxW(q);
            }
        }
      if (distributed)
        {
          AssertThrow(
            !dealii::Utilities::MPI::logical_or(out_of_reach, communicator),
            dealii::ExcMessage(
              "A Gauss point near the edge of its rank's cells lies farther "
              "from its nearest particle than the smallest support reaches, "
              "so on Mesh/Parallel mesh = distributed its rank may not hold "
              "the particle nearest to it and the nodal volume could go to "
              "the wrong one: raise Method/Dilation or use Mesh/Parallel "
              "mesh = shared."));
          sum_over_ranks(space, communicator, volumes);
        }
      return volumes;
    }



    template <int dim>
    std::vector<std::vector<std::pair<dealii::Point<dim>, double>>>
    place_nodal_points(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const std::vector<double>             &volumes)
    {
      const auto                     &cloud = *space.particle_cloud();
      std::vector<dealii::Point<dim>> particles;
      std::vector<unsigned int>       which;
      for (unsigned int j = 0; j < cloud.size(); ++j)
        if (volumes[j] > 0)
          {
            particles.push_back(cloud.position(j));
            which.push_back(j);
          }
      // On a distributed mesh a rank knows its own and ghost cells and
      // integrates its own; elsewhere (one process, the shared mesh) every
      // cell is known and listed, as the assembly's partition decides.
      const bool distributed = Base::is_distributed(triangulation);
      const auto known       = [&](const auto &cell) {
        return !distributed || cell->is_locally_owned() || cell->is_ghost();
      };
      // Among the cells holding a particle: a meshfree one before a
      // transition one, then the one whose centre comes first. (Ordered by
      // CellId instead, the 2-rank EFG plate with nodal integration and VCI
      // differed from one process by 1.8e-2.)
      const auto before = [&](const auto &a, const auto &b) {
        const auto pa = preference(space.zone(a)),
                   pb = preference(space.zone(b));
        if (pa != pb)
          return pa < pb;
        return lexicographically_before(a->center(), b->center());
      };
      dealii::GridTools::Cache<dim> cache(triangulation, space.mapping());
      const auto [cells, reference, maps, others] =
        dealii::GridTools::compute_point_locations_try_all(cache, particles);
      // A ghost particle may lie beyond the cells a rank knows; an own one
      // lies in one of its own cells.
      const auto n_own = space.n_locally_owned_particles();
      // On a distributed mesh counted over the ranks (each counts its own
      // particles), so that all of them refuse together.
      auto lost = static_cast<unsigned long long>(
        std::count_if(others.begin(), others.end(), [&](const unsigned int k) {
          return which[k] < n_own;
        }));
      if (distributed)
        lost =
          dealii::Utilities::MPI::sum(lost, triangulation.get_communicator());
      AssertThrow(lost == 0,
                  dealii::ExcMessage(
                    std::to_string(lost) +
                    " particles lie outside the mesh, so their nodal volumes "
                    "cannot be integrated at them: move them inside or use "
                    "Method/Integration = gauss."));
      std::vector<std::vector<std::pair<dealii::Point<dim>, double>>> points(
        triangulation.n_active_cells());
      for (unsigned int c = 0; c < cells.size(); ++c)
        for (unsigned int k = 0; k < maps[c].size(); ++k)
          {
            // Every cell holding the particle, to choose one however the
            // mesh is split (known() keeps the own and ghost ones; those
            // are all of them around a particle in an own cell).
            const auto around =
              Base::cells_holding(cache,
                                  particles[maps[c][k]],
                                  1e-10,
                                  std::make_pair(cells[c], reference[c][k]));
            auto best = around.end();
            for (auto it = around.begin(); it != around.end(); ++it)
              if (known(it->first) &&
                  (best == around.end() || before(it->first, best->first)))
                best = it;
            if (best != around.end() &&
                (!distributed || best->first->is_locally_owned()))
              points[best->first->active_cell_index()].emplace_back(
                best->second, volumes[which[maps[c][k]]]);
          }
#ifdef DEBUG
      // Every own particle's volume is placed once, over all ranks.
      double placed = 0, owned = 0;
      for (const auto &cell_points : points)
        for (const auto &point : cell_points)
          placed += point.second;
      for (unsigned int j = 0; j < space.n_locally_owned_particles(); ++j)
        owned += volumes[j];
      if (distributed)
        {
          const auto &communicator =
            dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(
              triangulation)
              .get_communicator();
          placed = dealii::Utilities::MPI::sum(placed, communicator);
          owned  = dealii::Utilities::MPI::sum(owned, communicator);
        }
      Assert(std::abs(placed - owned) <= 1e-10 * owned,
             dealii::ExcInternalError());
#endif
      return points;
    }



#define MESHBLEND_INSTANTIATE(dim)                                         \
  template std::vector<double> nodal_volumes(                              \
    const dealii::Triangulation<dim> &,                                    \
    const Spaces::ApproximationSpace<dim> &,                               \
    const dealii::Quadrature<dim> &);                                      \
  template std::vector<std::vector<std::pair<dealii::Point<dim>, double>>> \
  place_nodal_points(const dealii::Triangulation<dim> &,                   \
                     const Spaces::ApproximationSpace<dim> &,              \
                     const std::vector<double> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
