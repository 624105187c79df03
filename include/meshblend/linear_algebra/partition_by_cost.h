#ifndef meshblend_linear_algebra_partition_by_cost_h
#define meshblend_linear_algebra_partition_by_cost_h

#include <deal.II/base/config.h>

#include <deal.II/distributed/shared_tria.h>

#include <meshblend/spaces/approximation_space.h>

#include <memory>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * Partitions @p triangulation among its ranks with METIS
     * (GridTools::partition_triangulation), each cell weighted by what it
     * costs in @p space: n^2 + 8 n for the n shape functions on it (its
     * local matrix and its shape functions). A meshfree cell of the
     * hybrid carries about 50 functions against the FE band's 4 or 9, so a
     * partition by cell count would leave the rank with the band idle.
     *
     * The triangulation must have been created by make_triangulation()
     * (partition_custom_signal): its cells
     * then keep these subdomain ids until it is refined again. Every rank
     * computes the same partition (METIS is deterministic on the same
     * graph).
     */
    template <int dim>
    void
    partition_by_cost(dealii::Triangulation<dim>            &triangulation,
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
     * parallel::shared::Triangulation with partition_custom_signal (to be
     * partitioned by partition_by_cost() once a space exists) or, with
     * @p kind distributed (dim > 1), a parallel::distributed::Triangulation
     * partitioned by p4est along its space-filling curve; on one rank a
     * serial one, which partition_by_cost() leaves alone.
     */
    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    make_triangulation(MPI_Comm     communicator = MPI_COMM_WORLD,
                       ParallelMesh kind         = ParallelMesh::shared);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
