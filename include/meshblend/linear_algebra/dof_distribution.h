#ifndef meshblend_linear_algebra_dof_distribution_h
#define meshblend_linear_algebra_dof_distribution_h

#include <deal.II/base/config.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/table.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/linear_algebra/cell_partition.h>
#include <meshblend/spaces/approximation_space.h>

#include <vector>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * The DoFs of the cells that are @p partition's on this rank, times
     * @p components (DoF components * i + c is component c of the space's
     * DoF i): on a distributed mesh, every DoF that the rank's assembly,
     * errors and output touch.
     */
    template <int dim>
    dealii::IndexSet
    dofs_of_own_cells(const dealii::Triangulation<dim>      &triangulation,
                      const Spaces::ApproximationSpace<dim> &space,
                      const CellPartition                   &partition,
                      unsigned int                           components);

    /**
     * The rows of a global [FE | particle] system over the ranks of a
     * CellPartition.
     *
     * Every DoF (an FE node or a particle, times the components of a vector
     * field) belongs to the rank that owns the cell it sits in: its home
     * cell, the first cell in active order that contains its position
     * among the cells it lives on. The DoFs that live on a rank's own
     * cells without being its own form the ghost layer: the particles
     * whose supports reach into the rank's cells, so it is exactly as wide
     * as the largest support radius. A rank builds the sparsity pattern of
     * its own cells only, over its owned and ghost rows, and the rows of
     * its ghosts travel to their owners (SparsityTools::
     * distribute_sparsity_pattern), as in deal.II's step-40.
     *
     * On a distributed mesh the space numbers its DoFs across the ranks
     * itself (ApproximationSpace::locally_owned_dofs): its ownership is
     * taken as it is, and the relevant DoFs are those of the rank's cells.
     *
     * Usage: reinit(), then make_matrix(); assemble on the cells where
     * CellPartition::is_mine(); solve. On one rank every DoF is
     * owned and there are no ghosts.
     */
    class DofDistribution
    {
    public:
      /**
       * The space's DoFs times @p components (DoF components * i + c is
       * component c of the space's DoF i), followed by @p extra_homes.size()
       * further unknowns (Lagrange multipliers), each homed at the active
       * cell index given for it. On a distributed mesh @p extra_homes lists
       * this rank's own such unknowns (on its own cells), numbered after the
       * space's DoFs in rank order: each rank's after those of the ranks
       * before it (Boundary::FaceMultipliers numbers them so).
       */
      template <int dim>
      void
      reinit(const dealii::Triangulation<dim>      &triangulation,
             const Spaces::ApproximationSpace<dim> &space,
             const CellPartition                   &partition,
             unsigned int                           components  = 1,
             const std::vector<unsigned int>       &extra_homes = {});

      /// The rows this rank owns.
      const dealii::IndexSet &
      owned() const
      {
        return owned_dofs;
      }
      /// Owned DoFs and the ghost layer.
      const dealii::IndexSet &
      relevant() const
      {
        return relevant_dofs;
      }
      /// How many ghost DoFs this rank holds.
      dealii::types::global_dof_index
      n_ghosts() const
      {
        return relevant_dofs.n_elements() - owned_dofs.n_elements();
      }

      /**
       * Sets up @p matrix over the owned rows from the couplings of this
       * rank's cells: @p cell_dofs(cell, dofs, add) gives the system DoFs
       * of a cell's local systems through add(dofs) (every pair coupled)
       * or add(dofs, mask) (the pairs of a dealii::Table<2, bool>); it is
       * called for every owned cell, and must add any multipliers of that
       * cell's local systems itself.
       */
      template <int dim, typename CellDofs>
      void
      make_matrix(const dealii::Triangulation<dim>        &triangulation,
                  const dealii::AffineConstraints<double> &constraints,
                  const CellDofs                          &cell_dofs,
                  dealii::TrilinosWrappers::SparseMatrix  &matrix) const;

      /// The owned and the ghost DoFs of every rank, on every rank.
      void
      counts_per_rank(
        std::vector<dealii::types::global_dof_index> &owned_per_rank,
        std::vector<dealii::types::global_dof_index> &ghosts_per_rank) const;

    private:
      /// The rows of a space that numbers its own DoFs across the ranks.
      template <int dim>
      void
      reinit_from_space(const dealii::Triangulation<dim>      &triangulation,
                        const Spaces::ApproximationSpace<dim> &space,
                        const dealii::IndexSet                &space_owned,
                        unsigned int                           components,
                        const std::vector<unsigned int>       &extra_homes);

      MPI_Comm                        communicator = MPI_COMM_WORLD;
      bool                            distributed  = false;
      const CellPartition            *partition    = nullptr;
      dealii::types::global_dof_index n_dofs       = 0;
      dealii::IndexSet                owned_dofs, relevant_dofs;
    };



    template <int dim, typename CellDofs>
    void
    DofDistribution::make_matrix(
      const dealii::Triangulation<dim>        &triangulation,
      const dealii::AffineConstraints<double> &constraints,
      const CellDofs                          &cell_dofs,
      dealii::TrilinosWrappers::SparseMatrix  &matrix) const
    {
      dealii::DynamicSparsityPattern dsp(n_dofs, n_dofs, relevant_dofs);
      std::vector<dealii::types::global_dof_index> dofs;
      /// add(local) couples every pair of @p local; add(local, mask) the
      /// pairs (i, j) with mask(i, j) only.
      struct Add
      {
        void
        operator()(
          const std::vector<dealii::types::global_dof_index> &local) const
        {
          constraints.add_entries_local_to_global(local, dsp, false);
        }
        void
        operator()(const std::vector<dealii::types::global_dof_index> &local,
                   const dealii::Table<2, bool> &mask) const
        {
          constraints.add_entries_local_to_global(local, dsp, false, mask);
        }
        const dealii::AffineConstraints<double> &constraints;
        dealii::DynamicSparsityPattern          &dsp;
      };
      const Add add{constraints, dsp};
      for (const auto &cell : triangulation.active_cell_iterators())
        if (partition->is_mine(cell->active_cell_index()))
          cell_dofs(cell, dofs, add);
      if (partition->size() == 1)
        {
          matrix.reinit(dsp);
          return;
        }
      dealii::SparsityTools::distribute_sparsity_pattern(dsp,
                                                         owned_dofs,
                                                         communicator,
                                                         relevant_dofs);
      matrix.reinit(owned_dofs, owned_dofs, dsp, communicator);
    }
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
