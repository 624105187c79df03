#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/linear_algebra/partition_by_cost.h>

#include <algorithm>
#include <limits>

namespace meshblend
{
  namespace LinearAlgebra
  {
    template <int dim>
    unsigned int
    cell_cost(
      const Spaces::ApproximationSpace<dim>                           &space,
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
    {
      std::vector<dealii::types::global_dof_index> dofs;
      space.get_dof_indices(cell, dofs);
      const unsigned int n = dofs.size();
      return std::max(1u, n * n + 8 * n);
    }



    namespace
    {
      /// Every rank needs a cell of its own.
      template <int dim>
      void
      check_cells_for_ranks(const dealii::Triangulation<dim> &triangulation,
                            const unsigned int                n_ranks)
      {
        AssertThrow(triangulation.n_global_active_cells() >= n_ranks,
                    dealii::ExcMessage(
                      "The mesh has " +
                      std::to_string(triangulation.n_global_active_cells()) +
                      " cells for " + std::to_string(n_ranks) +
                      " MPI ranks: every rank needs a cell. Refine the mesh "
                      "(Mesh/Initial refinement) or run on fewer ranks."));
      }



      /// METIS over the whole mesh, which every rank holds.
      template <int dim>
      void
      partition_shared(dealii::parallel::shared::Triangulation<dim> &mesh,
                       const Spaces::ApproximationSpace<dim>        &space,
                       const bool                                    by_cost)
      {
        std::vector<unsigned int> weights(mesh.n_active_cells(), 1);
        if (by_cost)
          for (const auto &cell : mesh.active_cell_iterators())
            weights[cell->active_cell_index()] = cell_cost(space, cell);
        dealii::GridTools::partition_triangulation(
          dealii::Utilities::MPI::n_mpi_processes(mesh.get_communicator()),
          weights,
          mesh);
      }



      /// p4est's weighted repartition; the space is built again after it.
      template <int dim>
      void
      partition_distributed(
        dealii::parallel::distributed::Triangulation<dim> &mesh,
        std::unique_ptr<Spaces::ApproximationSpace<dim>>  &space,
        const std::function<std::unique_ptr<Spaces::ApproximationSpace<dim>>()>
          &make_space)
      {
        const MPI_Comm            comm = mesh.get_communicator();
        std::vector<unsigned int> weights(mesh.n_active_cells(), 0);
        unsigned int lowest  = std::numeric_limits<unsigned int>::max();
        unsigned int highest = 0;
        for (const auto &cell : mesh.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const unsigned int w               = cell_cost(*space, cell);
              weights[cell->active_cell_index()] = w;
              lowest                             = std::min(lowest, w);
              highest                            = std::max(highest, w);
            }
        if (dealii::Utilities::MPI::min(lowest, comm) ==
            dealii::Utilities::MPI::max(highest, comm))
          return;
        // The space holds the old partition's cells, ghosts and numbering.
        space.reset();
        // Scoped: a repartition() that throws leaves no slot behind that
        // refers to these weights.
        const boost::signals2::scoped_connection connection =
          mesh.signals.weight.connect(
            [&weights](
              const typename dealii::Triangulation<dim>::cell_iterator &cell,
              const typename dealii::Triangulation<dim>::CellStatus     status)
              -> unsigned int {
              Assert(status == dealii::Triangulation<dim>::CELL_PERSIST &&
                       cell->is_active(),
                     dealii::ExcInternalError());
              (void)status;
              return weights[cell->active_cell_index()];
            });
        mesh.repartition();
        space = make_space();
      }
    } // namespace



    template <int dim>
    void
    partition_by_cost(
      dealii::Triangulation<dim>                       &mesh,
      std::unique_ptr<Spaces::ApproximationSpace<dim>> &space,
      const std::function<std::unique_ptr<Spaces::ApproximationSpace<dim>>()>
                &make_space,
      const bool by_cost)
    {
      const auto *parallel =
        dynamic_cast<const dealii::parallel::TriangulationBase<dim> *>(&mesh);
      if (!parallel)
        return;
      const unsigned int n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(parallel->get_communicator());
      if (n_ranks == 1)
        return;
      check_cells_for_ranks(mesh, n_ranks);
      if (auto *shared =
            dynamic_cast<dealii::parallel::shared::Triangulation<dim> *>(&mesh))
        partition_shared(*shared, *space, by_cost);
      if constexpr (dim > 1)
        if (by_cost)
          if (auto *distributed = dynamic_cast<
                dealii::parallel::distributed::Triangulation<dim> *>(&mesh))
            partition_distributed(*distributed, space, make_space);
    }



    template <int dim>
    std::vector<unsigned long long>
    cost_per_rank(const dealii::Triangulation<dim>      &mesh,
                  const Spaces::ApproximationSpace<dim> &space)
    {
      const auto *parallel =
        dynamic_cast<const dealii::parallel::TriangulationBase<dim> *>(&mesh);
      if (!parallel)
        return {};
      const MPI_Comm comm = parallel->get_communicator();
      if (dynamic_cast<const dealii::parallel::shared::Triangulation<dim> *>(
            &mesh))
        {
          // Every rank sees every cell and its owner.
          std::vector<unsigned long long> cost(
            dealii::Utilities::MPI::n_mpi_processes(comm), 0);
          for (const auto &cell : mesh.active_cell_iterators())
            cost[cell->subdomain_id()] += cell_cost(space, cell);
          return cost;
        }
      unsigned long long own = 0;
      for (const auto &cell : mesh.active_cell_iterators())
        if (cell->is_locally_owned())
          own += cell_cost(space, cell);
      return dealii::Utilities::MPI::all_gather(comm, own);
    }



    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    make_triangulation(const MPI_Comm communicator, const ParallelMesh kind)
    {
      const bool parallel =
        dealii::Utilities::MPI::job_supports_mpi() &&
        dealii::Utilities::MPI::n_mpi_processes(communicator) > 1;
      if constexpr (dim > 1)
        if (parallel && kind == ParallelMesh::distributed)
          // Repartitioned when asked (after each refinement, by cost), so
          // that its copies refine on its partition (Spaces::refined_copy).
          return std::make_unique<
            dealii::parallel::distributed::Triangulation<dim>>(
            communicator,
            dealii::Triangulation<dim>::none,
            dealii::parallel::distributed::Triangulation<
              dim>::no_automatic_repartitioning);
      Assert(kind == ParallelMesh::shared || dim > 1,
             dealii::ExcMessage("p4est meshes have two or three dimensions."));
      if (parallel)
        return std::make_unique<dealii::parallel::shared::Triangulation<dim>>(
          communicator,
          dealii::Triangulation<dim>::none,
          false,
          dealii::parallel::shared::Triangulation<
            dim>::partition_custom_signal);
      return std::make_unique<dealii::Triangulation<dim>>();
    }



    template unsigned int
    cell_cost(const Spaces::ApproximationSpace<1> &,
              const dealii::Triangulation<1>::active_cell_iterator &);
    template void
    partition_by_cost(
      dealii::Triangulation<1> &,
      std::unique_ptr<Spaces::ApproximationSpace<1>> &,
      const std::function<std::unique_ptr<Spaces::ApproximationSpace<1>>()> &,
      bool);
    template std::vector<unsigned long long>
    cost_per_rank(const dealii::Triangulation<1> &,
                  const Spaces::ApproximationSpace<1> &);
    template std::unique_ptr<dealii::Triangulation<1>>
      make_triangulation(MPI_Comm, ParallelMesh);
    template unsigned int
    cell_cost(const Spaces::ApproximationSpace<2> &,
              const dealii::Triangulation<2>::active_cell_iterator &);
    template void
    partition_by_cost(
      dealii::Triangulation<2> &,
      std::unique_ptr<Spaces::ApproximationSpace<2>> &,
      const std::function<std::unique_ptr<Spaces::ApproximationSpace<2>>()> &,
      bool);
    template std::vector<unsigned long long>
    cost_per_rank(const dealii::Triangulation<2> &,
                  const Spaces::ApproximationSpace<2> &);
    template std::unique_ptr<dealii::Triangulation<2>>
      make_triangulation(MPI_Comm, ParallelMesh);
    template unsigned int
    cell_cost(const Spaces::ApproximationSpace<3> &,
              const dealii::Triangulation<3>::active_cell_iterator &);
    template void
    partition_by_cost(
      dealii::Triangulation<3> &,
      std::unique_ptr<Spaces::ApproximationSpace<3>> &,
      const std::function<std::unique_ptr<Spaces::ApproximationSpace<3>>()> &,
      bool);
    template std::vector<unsigned long long>
    cost_per_rank(const dealii::Triangulation<3> &,
                  const Spaces::ApproximationSpace<3> &);
    template std::unique_ptr<dealii::Triangulation<3>>
      make_triangulation(MPI_Comm, ParallelMesh);
  } // namespace LinearAlgebra
} // namespace meshblend
