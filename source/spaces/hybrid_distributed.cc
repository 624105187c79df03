#include <deal.II/base/mpi.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/dofs/dof_tools.h>

#include <meshblend/base/rank_range.h>
#include <meshblend/spaces/distributed_particles.h>
#include <meshblend/spaces/hybrid_space.h>

#include <algorithm>

// The hybrid on a parallel::distributed mesh: zones shared with the ghost
// cells, FE nodes numbered across the ranks, own and ghost particles.

namespace meshblend
{
  namespace Spaces
  {
    template <int dim>
    void
    HybridSpace<dim>::exchange_zones(
      const dealii::Triangulation<dim> &triangulation)
    {
      if (!distributed)
        return;
      dealii::GridTools::
        exchange_cell_data_to_ghosts<unsigned char, dealii::Triangulation<dim>>(
          triangulation,
          [this](const auto &cell) -> std::optional<unsigned char> {
            return static_cast<unsigned char>(zones[cell->active_cell_index()]);
          },
          [this](const auto &cell, const unsigned char zone) {
            zones[cell->active_cell_index()] = static_cast<Zone>(zone);
          });
    }



    template <int dim>
    void
    HybridSpace<dim>::number_fe_nodes_across_ranks()
    {
      // A DoF of a rank's own cell lies only on cells of its ghost layer,
      // so every rank that knows the DoF agrees on whether it is an FE
      // node. Its owner numbers it, in the order of the cells it knows.
      constexpr auto    invalid  = dealii::numbers::invalid_dof_index;
      const MPI_Comm    comm     = dof_handler.get_communicator();
      const auto       &owned_fe = dof_handler.locally_owned_dofs();
      std::vector<bool> node(relevant_fe.n_elements(), false);
      std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
      dealii::types::global_dof_index              n_own = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial() &&
            zones[cell->active_cell_index()] == Zone::fe)
          {
            cell->get_dof_indices(dofs);
            for (const auto dof : dofs)
              {
                const auto known = known_fe_index(dof);
                node[known]      = true;
                if (owned_fe.is_element(dof) && compact_index[known] == invalid)
                  compact_index[known] = n_own++;
              }
          }
      const auto [first, total] = Base::rank_range(n_own, comm);
      n_fe_nodes                = total;
      // The owners' numbers reach the ghost FE nodes through a ghosted
      // vector (number + 1; 0 marks a DoF that is no FE node).
      dealii::LinearAlgebra::distributed::Vector<double> numbers(owned_fe,
                                                                 relevant_fe,
                                                                 comm);
      for (const auto dof : owned_fe)
        {
          auto &c = compact_index[known_fe_index(dof)];
          if (c != invalid)
            {
              c += first;
              numbers(dof) = static_cast<double>(c + 1);
            }
        }
      numbers.update_ghost_values();
      for (const auto dof : relevant_fe)
        if (node[known_fe_index(dof)] && !owned_fe.is_element(dof))
          {
            const double number = numbers(dof);
            Assert(number > 0, dealii::ExcInternalError());
            compact_index[known_fe_index(dof)] =
              static_cast<dealii::types::global_dof_index>(number) - 1;
          }
      own_fe_nodes = {first, first + n_own};

      std::map<dealii::types::global_dof_index, dealii::Point<dim>> points;
      dealii::DoFTools::map_dofs_to_support_points(mapping_q,
                                                   dof_handler,
                                                   points);
      support_points.resize(relevant_fe.n_elements());
      for (const auto &[dof, point] : points)
        if (relevant_fe.is_element(dof))
          support_points[known_fe_index(dof)] = point;
    }



    template <int dim>
    void
    HybridSpace<dim>::place_distributed_particles(
      const dealii::Triangulation<dim> &triangulation,
      const std::vector<bool>          &in_band)
    {
      AssertThrow(settings.perturbation == 0 ||
                    settings.perturbation_draws == PerturbationDraws::position,
                  dealii::ExcMessage(
                    "The hybrid on a distributed mesh places its particles "
                    "at the vertices of the mesh or of its refined copy, "
                    "unperturbed or perturbed by position: a perturbation "
                    "drawn in sequence needs the shared mesh (Mesh/Parallel "
                    "mesh = shared), or set Particles/Perturbation draws = "
                    "position."));
      const bool bridging = settings.coupling == Coupling::bridging;
      if (settings.particle_refinement == 0)
        {
          take_particles(distributed_vertex_particles(
            triangulation,
            settings.dilation,
            settings.shape == Meshfree::SupportShape::box,
            triangulation.get_communicator(),
            bridging ? std::vector<bool>() : in_band,
            settings.perturbation,
            settings.seed));
          return;
        }
      // As place_particles(): the vertices of a refined copy, but those on
      // the closure of a cell whose ancestor here is an FE cell.
      const auto refined =
        refined_copy(triangulation, settings.particle_refinement);
      std::vector<bool> skip(refined->n_vertices(), false);
      if (!bridging)
        for (const auto &cell : refined->active_cell_iterators())
          if (!cell->is_artificial())
            {
              typename dealii::Triangulation<dim>::cell_iterator ancestor =
                cell;
              for (unsigned int r = 0; r < settings.particle_refinement; ++r)
                ancestor = ancestor->parent();
              const auto here =
                triangulation.create_cell_iterator(ancestor->id());
              if (zones[here->active_cell_index()] == Zone::fe)
                for (const unsigned int v : cell->vertex_indices())
                  skip[cell->vertex_index(v)] = true;
            }
      take_particles(
        distributed_vertex_particles(*refined,
                                     settings.dilation,
                                     settings.shape ==
                                       Meshfree::SupportShape::box,
                                     triangulation.get_communicator(),
                                     skip,
                                     settings.perturbation,
                                     settings.seed,
                                     &triangulation));
    }



    template <int dim>
    void
    HybridSpace<dim>::take_particles(DistributedParticles<dim> &&particles)
    {
      cloud           = std::move(particles.cloud);
      particle_index  = std::move(particles.global_index);
      n_own_particles = particles.n_owned;
      n_particles     = particles.n_global;
      number_in_rank_blocks();
    }



    template <int dim>
    void
    HybridSpace<dim>::number_in_rank_blocks()
    {
      // Until here the FE nodes are numbered alone (each rank's after those
      // of the ranks before it) and so are the particles; a DoF's new
      // number follows from its owner's ranges, which every rank gathers.
      constexpr auto invalid    = dealii::numbers::invalid_dof_index;
      const MPI_Comm comm       = dof_handler.get_communicator();
      const auto     n_fe_own   = own_fe_nodes.second - own_fe_nodes.first;
      const auto particle_first = Base::rank_range(n_own_particles, comm).first;
      Assert(n_own_particles == 0 || particle_index[0] == particle_first,
             dealii::ExcInternalError());
      const auto fe_first =
        dealii::Utilities::MPI::all_gather(comm, own_fe_nodes.first);
      block_fe = dealii::Utilities::MPI::all_gather(comm, n_fe_own);
      const auto particles_first =
        dealii::Utilities::MPI::all_gather(comm, particle_first);
      const auto n_own = dealii::Utilities::MPI::all_gather(
        comm,
        n_fe_own +
          static_cast<dealii::types::global_dof_index>(n_own_particles));
      block_first.assign(n_own.size(), 0);
      for (unsigned int r = 1; r < n_own.size(); ++r)
        block_first[r] = block_first[r - 1] + n_own[r - 1];
      // The last rank whose range starts at or before @p i holds it (ranks
      // with empty ranges start where the next one does).
      const auto owner = [](const auto &firsts, const auto i) {
        return static_cast<unsigned int>(
          std::upper_bound(firsts.begin(), firsts.end(), i) - firsts.begin() -
          1);
      };
      for (auto &c : compact_index)
        if (c != invalid)
          {
            const unsigned int r = owner(fe_first, c);
            c                    = block_first[r] + (c - fe_first[r]);
          }
      particle_dofs.resize(particle_index.size());
      for (unsigned int j = 0; j < particle_index.size(); ++j)
        {
          const unsigned int r = owner(particles_first, particle_index[j]);
          particle_dofs[j]     = block_first[r] + block_fe[r] +
                             (particle_index[j] - particles_first[r]);
        }
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
      owned.set_size(n_dofs());
      owned.add_range(block_first[rank], block_first[rank] + n_own[rank]);
      owned.compress();
    }



    template <int dim>
    bool
    HybridSpace<dim>::is_fe_dof(const dealii::types::global_dof_index i) const
    {
      if (!distributed)
        return i < n_fe_nodes;
      const auto r =
        std::upper_bound(block_first.begin(), block_first.end(), i) -
        block_first.begin() - 1;
      return i - block_first[r] < block_fe[r];
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    HybridSpace<dim>::positions_of(const dealii::IndexSet &dofs) const
    {
      if (!distributed)
        return ApproximationSpace<dim>::positions_of(dofs);
      DofPositions<dim> positions(dofs);
      // The FE nodes this rank knows, then its own and ghost particles.
      for (unsigned int k = 0; k < relevant_fe.n_elements(); ++k)
        if (compact_index[k] != dealii::numbers::invalid_dof_index)
          positions.put(compact_index[k], support_points[k]);
      for (unsigned int j = 0; j < cloud.size(); ++j)
        positions.put(particle_dofs[j], cloud.position(j));
      return positions.take();
    }



#define MESHBLEND_INSTANTIATE(dim)                                           \
  template void HybridSpace<dim>::exchange_zones(                            \
    const dealii::Triangulation<dim> &);                                     \
  template void HybridSpace<dim>::number_fe_nodes_across_ranks();            \
  template void HybridSpace<dim>::place_distributed_particles(               \
    const dealii::Triangulation<dim> &, const std::vector<bool> &);          \
  template void HybridSpace<dim>::number_in_rank_blocks();                   \
  template bool HybridSpace<dim>::is_fe_dof(dealii::types::global_dof_index) \
    const;                                                                   \
  template std::vector<dealii::Point<dim>> HybridSpace<dim>::positions_of(   \
    const dealii::IndexSet &) const;
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Spaces
} // namespace meshblend
