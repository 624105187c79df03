#ifndef meshblend_linear_algebra_partition_by_cost_h
#define meshblend_linear_algebra_partition_by_cost_h

#include <deal.II/base/config.h>

#include <deal.II/distributed/shared_tria.h>

#include <meshblend/spaces/approximation_space.h>

#include <functional>
#include <memory>
#include <vector>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * What @p cell costs in @p space: n^2 + 8 n for the n shape functions
     * on it (its local matrix and its shape functions). A meshfree cell of
     * the hybrid carries about 50 functions against the FE band's 4 or 9,
     * so a partition by cell count would leave the rank with the band idle.
     */
    template <int dim>
    unsigned int
    cell_cost(
      const Spaces::ApproximationSpace<dim>                           &space,
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell);

    /**
     * Balances the ranks' cost (cell_cost()) in @p space.
     *
     * On a parallel::shared::Triangulation (made by make_triangulation(),
     * partition_custom_signal) METIS partitions the cells
     * (GridTools::partition_triangulation); the cells keep these subdomain
     * ids until the mesh is refined again, and every rank computes the same
     * partition. The space stays as it is.
     *
     * On a parallel::distributed::Triangulation p4est moves the cells
     * along its space-filling curve, each weighted by its cost (the
     * triangulation's `weight` signal, connected for this one
     * repartition()). The space was built on the old partition, so it is
     * released before the cells move and built again by @p make_space.
     * When every cell costs the same (FEM) nothing moves.
     *
     * On a serial mesh nothing happens. With @p by_cost false (the
     * scene's `Mesh/Partition by cost`) every cell weighs the same: METIS
     * by cell count on the shared mesh, p4est's partition left alone.
     */
    template <int dim>
    void
    partition_by_cost(
      dealii::Triangulation<dim>                       &triangulation,
      std::unique_ptr<Spaces::ApproximationSpace<dim>> &space,
      const std::function<std::unique_ptr<Spaces::ApproximationSpace<dim>>()>
          &make_space,
      bool by_cost = true);

    /**
     * The summed cell_cost() of each rank's own cells, the same on every
     * rank (collective on a distributed mesh); empty on a serial mesh.
     * `summary.json` reports it, so a partition that leaves a rank idle is
     * seen.
     */
    template <int dim>
    std::vector<unsigned long long>
    cost_per_rank(const dealii::Triangulation<dim>      &triangulation,
                  const Spaces::ApproximationSpace<dim> &space);

    /// The two parallel meshes of deal.II a method can run on.
    enum class ParallelMesh
    {
      /// parallel::shared::Triangulation: every rank holds every cell.
      shared,
      /// parallel::distributed::Triangulation (p4est): a rank holds its
      /// own cells, one layer of ghost cells and the coarse mesh.
      distributed
    };

    /**
     * The program's mesh: on more than one rank of @p communicator a
     * parallel::shared::Triangulation with partition_custom_signal or,
     * with @p kind distributed (dim > 1), a
     * parallel::distributed::Triangulation with no_automatic_repartitioning:
     * the caller repartitions it after refining (SceneMesh::refine, by cell
     * count along p4est's space-filling curve after every step), so that
     * its copies refine on its partition (Spaces::refined_copy). Both are
     * partitioned by cost by partition_by_cost() once a space exists. On
     * one rank a serial one.
     */
    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    make_triangulation(MPI_Comm     communicator = MPI_COMM_WORLD,
                       ParallelMesh kind         = ParallelMesh::shared);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
