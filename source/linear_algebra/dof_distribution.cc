#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>

#include <deal.II/fe/mapping.h>

#include <meshblend/base/rank_range.h>
#include <meshblend/linear_algebra/dof_distribution.h>

#include <algorithm>
#include <limits>

namespace meshblend
{
  namespace LinearAlgebra
  {
    template <int dim>
    void
    DofDistribution::reinit(const dealii::Triangulation<dim> &triangulation,
                            const Spaces::ApproximationSpace<dim> &space,
                            const CellPartition                   &cells,
                            const unsigned int                     components,
                            const std::vector<unsigned int>       &extra_homes)
    {
      communicator       = cells.comm();
      partition          = &cells;
      const auto n_space = space.n_dofs();
      n_dofs             = components * n_space + extra_homes.size();
      const dealii::IndexSet space_owned = space.locally_owned_dofs();
      if (space_owned.size() > 0)
        n_dofs = components * n_space +
                 Base::rank_range(extra_homes.size(), communicator).total;
      if (cells.size() == 1)
        {
          owned_dofs    = dealii::complete_index_set(n_dofs);
          relevant_dofs = owned_dofs;
          return;
        }
      distributed = false;
      if (space_owned.size() > 0)
        {
          reinit_from_space(
            triangulation, space, space_owned, components, extra_homes);
          return;
        }
      constexpr unsigned int none    = std::numeric_limits<unsigned int>::max();
      const auto             where   = space.dof_positions();
      const auto            &mapping = space.mapping();

      // The home cell of every space DoF: the first cell it lives on that
      // contains its position (to a tolerance, for nodes on cell faces),
      // else the first cell it lives on.
      std::vector<unsigned int> home(n_space, none), first(n_space, none);
      std::vector<dealii::types::global_dof_index> dofs;
      dealii::IndexSet                             relevant(n_dofs);
      std::vector<dealii::types::global_dof_index> mine;
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          const unsigned int c = cell->active_cell_index();
          space.get_dof_indices(cell, dofs);
          auto box = cell->bounding_box();
          box.extend(1e-10 * cell->diameter());
          for (const auto i : dofs)
            {
              if (first[i] == none)
                first[i] = c;
              if (home[i] == none && box.point_inside(where[i]))
                try
                  {
                    const auto unit =
                      mapping.transform_real_to_unit_cell(cell, where[i]);
                    if (dealii::GeometryInfo<dim>::is_inside_unit_cell(unit,
                                                                       1e-8))
                      home[i] = c;
                  }
                catch (
                  const typename dealii::Mapping<dim>::ExcTransformationFailed
                    &)
                  {}
            }
          if (cells.is_mine(c))
            for (const auto i : dofs)
              for (unsigned int k = 0; k < components; ++k)
                mine.push_back(components * i + k);
        }
      std::sort(mine.begin(), mine.end());
      mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
      relevant.add_indices(mine.begin(), mine.end());

      owned_dofs.clear();
      owned_dofs.set_size(n_dofs);
      for (dealii::types::global_dof_index i = 0; i < n_space; ++i)
        {
          // A DoF on no cell at all (none is expected) goes to rank 0.
          const unsigned int h = home[i] != none ? home[i] : first[i];
          const bool         ours =
            h != none ? cells.is_mine(h) : cells.this_rank() == 0;
          if (ours)
            owned_dofs.add_range(components * i, components * (i + 1));
        }
      for (unsigned int e = 0; e < extra_homes.size(); ++e)
        if (cells.is_mine(extra_homes[e]))
          {
            owned_dofs.add_index(components * n_space + e);
            relevant.add_index(components * n_space + e);
          }
      owned_dofs.compress();
      relevant.add_indices(owned_dofs);
      relevant.compress();
      relevant_dofs = relevant;
    }



    template <int dim>
    void
    DofDistribution::reinit_from_space(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const dealii::IndexSet                &space_owned,
      const unsigned int                     components,
      const std::vector<unsigned int>       &extra_homes)
    {
      // A space numbered across the ranks (FE or EFG on a distributed
      // mesh) says which DoFs are this rank's; its relevant ones are those
      // on its own cells, which is all that assembly, errors and output
      // read.
      distributed = true;
      owned_dofs.clear();
      owned_dofs.set_size(n_dofs);
      for (const auto i : space_owned)
        owned_dofs.add_range(components * i, components * (i + 1));
      // The extra unknowns of the own cells, after those of the ranks
      // before this one.
      const dealii::types::global_dof_index n_extra = extra_homes.size();
      const auto first_extra = components * space.n_dofs() +
                               Base::rank_range(n_extra, communicator).first;
      owned_dofs.add_range(first_extra, first_extra + n_extra);
      owned_dofs.compress();
      relevant_dofs.clear();
      relevant_dofs.set_size(n_dofs);
      relevant_dofs.add_indices(
        dofs_of_own_cells(triangulation, space, *partition, components));
      relevant_dofs.add_indices(owned_dofs);
      relevant_dofs.compress();
    }



    template <int dim>
    dealii::IndexSet
    dofs_of_own_cells(const dealii::Triangulation<dim>      &triangulation,
                      const Spaces::ApproximationSpace<dim> &space,
                      const CellPartition                   &partition,
                      const unsigned int                     components)
    {
      std::vector<dealii::types::global_dof_index> dofs, mine;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (partition.is_mine(cell->active_cell_index()))
          {
            space.get_dof_indices(cell, dofs);
            for (const auto i : dofs)
              for (unsigned int k = 0; k < components; ++k)
                mine.push_back(components * i + k);
          }
      std::sort(mine.begin(), mine.end());
      mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
      dealii::IndexSet result(components * space.n_dofs());
      result.add_indices(mine.begin(), mine.end());
      result.compress();
      return result;
    }



    void
    DofDistribution::counts_per_rank(
      std::vector<dealii::types::global_dof_index> &owned_per_rank,
      std::vector<dealii::types::global_dof_index> &ghosts_per_rank) const
    {
      owned_per_rank =
        dealii::Utilities::MPI::all_gather(communicator,
                                           owned_dofs.n_elements());
      ghosts_per_rank =
        dealii::Utilities::MPI::all_gather(communicator, n_ghosts());
    }



    template void
    DofDistribution::reinit(const dealii::Triangulation<1> &,
                            const Spaces::ApproximationSpace<1> &,
                            const CellPartition &,
                            unsigned int,
                            const std::vector<unsigned int> &);
    template void
    DofDistribution::reinit(const dealii::Triangulation<2> &,
                            const Spaces::ApproximationSpace<2> &,
                            const CellPartition &,
                            unsigned int,
                            const std::vector<unsigned int> &);
    template void
    DofDistribution::reinit(const dealii::Triangulation<3> &,
                            const Spaces::ApproximationSpace<3> &,
                            const CellPartition &,
                            unsigned int,
                            const std::vector<unsigned int> &);
    template dealii::IndexSet
    dofs_of_own_cells(const dealii::Triangulation<1> &,
                      const Spaces::ApproximationSpace<1> &,
                      const CellPartition &,
                      unsigned int);
    template dealii::IndexSet
    dofs_of_own_cells(const dealii::Triangulation<2> &,
                      const Spaces::ApproximationSpace<2> &,
                      const CellPartition &,
                      unsigned int);
    template dealii::IndexSet
    dofs_of_own_cells(const dealii::Triangulation<3> &,
                      const Spaces::ApproximationSpace<3> &,
                      const CellPartition &,
                      unsigned int);
  } // namespace LinearAlgebra
} // namespace meshblend
