#include <deal.II/base/bounding_box.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi.templates.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/base/rank_range.h>
#include <meshblend/spaces/distributed_particles.h>
#include <meshblend/spaces/vertex_particles.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      /// What travels to another rank per particle: its global index, its
      /// position, its per-direction support and its volume.
      template <int dim>
      void
      append_record(std::vector<double>                  &record,
                    const dealii::types::global_dof_index index,
                    const Meshfree::ParticleCloud<dim>   &cloud,
                    const unsigned int                    j)
      {
        record.push_back(static_cast<double>(index));
        for (unsigned int d = 0; d < dim; ++d)
          record.push_back(cloud.position(j)[d]);
        for (unsigned int d = 0; d < dim; ++d)
          record.push_back(cloud.radii(j)[d]);
        record.push_back(cloud.volume(j));
      }

      /// The bounding box of this rank's cells, widened as the cell search
      /// widens a cell's box, as 2 dim numbers (lower corner, upper corner).
      template <int dim>
      std::vector<double>
      owned_box(const dealii::Triangulation<dim> &mesh)
      {
        std::vector<double> box(2 * dim);
        for (unsigned int d = 0; d < dim; ++d)
          {
            box[d]       = std::numeric_limits<double>::max();
            box[dim + d] = -std::numeric_limits<double>::max();
          }
        for (const auto &cell : mesh.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              auto b = cell->bounding_box();
              b.extend(0.1 * cell->diameter());
              for (unsigned int d = 0; d < dim; ++d)
                {
                  box[d]       = std::min(box[d], b.lower_bound(d));
                  box[dim + d] = std::max(box[dim + d], b.upper_bound(d));
                }
            }
        return box;
      }

      /// The cell @p id of @p mesh if this rank knows it (an own or ghost
      /// cell, or one of their parents), else mesh.end().
      template <int dim>
      typename dealii::Triangulation<dim>::cell_iterator
      known_cell(const dealii::Triangulation<dim> &mesh,
                 const dealii::CellId             &id)
      {
        auto cell = mesh.create_cell_iterator(
          dealii::CellId(id.get_coarse_cell_id(), std::vector<std::uint8_t>()));
        for (const auto child : id.get_child_indices())
          {
            if (!cell->has_children())
              return mesh.end();
            cell = cell->child(child);
          }
        return cell->is_active() && cell->is_artificial() ? mesh.end() : cell;
      }
    } // namespace



    template <int dim>
    DistributedParticles<dim>
    distributed_vertex_particles(const dealii::Triangulation<dim> &mesh,
                                 const double                      dilation,
                                 const bool               per_direction,
                                 const MPI_Comm           communicator,
                                 const std::vector<bool> &skip,
                                 const double             perturbation,
                                 const unsigned int       seed,
                                 const dealii::Triangulation<dim> *space_mesh)
    {
      const unsigned int rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      constexpr unsigned int none = std::numeric_limits<unsigned int>::max();

      // Per vertex, over the cells this rank knows (owned and ghost), the
      // same spacing, volume and extent as vertex_particles(), the lowest
      // owner of a cell around it and whether an owned cell touches it.
      const auto         &vertices = mesh.get_vertices();
      std::vector<double> spacing(vertices.size(), 0.),
        volume(vertices.size(), 0.);
      std::vector<dealii::Tensor<1, dim>> extent(vertices.size());
      std::vector<unsigned int>           owner(vertices.size(), none);
      std::vector<bool>                   touched(vertices.size(), false);
      std::vector<bool>                   on_boundary(vertices.size(), false);
      for (const auto &cell : mesh.active_cell_iterators())
        {
          if (cell->is_artificial())
            continue;
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              for (const unsigned int v : cell->face(f)->vertex_indices())
                on_boundary[cell->face(f)->vertex_index(v)] = true;
          const double h    = cell->diameter() / std::sqrt(double(dim));
          const auto   bbox = cell->bounding_box();
          for (const unsigned int v : cell->vertex_indices())
            {
              const unsigned int i = cell->vertex_index(v);
              for (unsigned int d = 0; d < dim; ++d)
                extent[i][d] = std::max(extent[i][d], bbox.side_length(d));
              spacing[i] = std::max(spacing[i], h);
              volume[i] += cell->measure() / cell->n_vertices();
              owner[i] = std::min(owner[i], cell->subdomain_id());
              if (cell->is_locally_owned())
                touched[i] = true;
            }
        }

      DistributedParticles<dim> result;
      auto                     &cloud = result.cloud;
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (touched[v] && owner[v] == rank && (skip.empty() || !skip[v]))
          {
            const dealii::Point<dim> x =
              perturbation > 0 && !on_boundary[v]
                ? perturbed_position(vertices[v],
                                     perturbation * spacing[v],
                                     seed)
                : vertices[v];
            if (per_direction)
              cloud.add(x, dilation * extent[v], volume[v]);
            else
              cloud.add(x, dilation * spacing[v], volume[v]);
          }
      result.n_owned = cloud.size();
      number_and_share_particles(space_mesh ? *space_mesh : mesh,
                                 communicator,
                                 result);
      return result;
    }



    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    refined_copy(const dealii::Triangulation<dim> &mesh,
                 const unsigned int                refinement)
    {
      if constexpr (dim == 1)
        {
          (void)mesh;
          (void)refinement;
          AssertThrow(false, dealii::ExcNotImplemented());
          return {};
        }
      else
        {
          using Distributed = dealii::parallel::distributed::Triangulation<dim>;
          const auto &original = dynamic_cast<const Distributed &>(mesh);
          auto        copy =
            std::make_unique<Distributed>(original.get_communicator());
          copy->copy_triangulation(original);
          copy->refine_global(refinement);
          // Every cell the copy knows descends from one the mesh knows, on
          // the same rank: otherwise the hybrid could not tell a refined
          // vertex's zone. All ranks refuse together.
          unsigned int strangers = 0;
          for (const auto &cell : copy->active_cell_iterators())
            if (!cell->is_artificial())
              {
                typename dealii::Triangulation<dim>::cell_iterator ancestor =
                  cell;
                for (unsigned int r = 0; r < refinement; ++r)
                  ancestor = ancestor->parent();
                const auto there = known_cell(mesh, ancestor->id());
                strangers += there == mesh.end() ||
                             there->subdomain_id() != cell->subdomain_id();
              }
          AssertThrow(
            dealii::Utilities::MPI::sum(strangers,
                                        original.get_communicator()) == 0,
            dealii::ExcMessage("The refined copy of the distributed mesh lies "
                               "on another partition than the mesh (a mesh "
                               "that repartitions by itself on refinement); "
                               "run Particles/Refinement on the shared mesh "
                               "(Mesh/Parallel mesh = shared)."));
          return copy;
        }
    }



    template <int dim>
    void
    number_and_share_particles(const dealii::Triangulation<dim> &mesh,
                               const MPI_Comm                    communicator,
                               DistributedParticles<dim>        &result)
    {
      const unsigned int rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      const unsigned int n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(communicator);
      const auto [first, total] =
        Base::rank_range(result.n_owned, communicator);
      result.n_global = total;
      result.owned.set_size(result.n_global);
      result.owned.add_range(first, first + result.n_owned);
      for (unsigned int j = 0; j < result.n_owned; ++j)
        result.global_index.push_back(first + j);

      // Each own particle goes to every other rank whose cells its support
      // may reach; the particles the others send become ghosts.
      auto      &cloud = result.cloud;
      const auto boxes =
        dealii::Utilities::MPI::all_gather(communicator, owned_box(mesh));
      std::map<unsigned int, std::vector<double>> outgoing;
      for (unsigned int j = 0; j < result.n_owned; ++j)
        {
          const auto support = cloud.support_box(j);
          for (unsigned int r = 0; r < n_ranks; ++r)
            {
              if (r == rank)
                continue;
              bool meets = true;
              for (unsigned int d = 0; d < dim; ++d)
                meets = meets && support.lower_bound(d) <= boxes[r][dim + d] &&
                        support.upper_bound(d) >= boxes[r][d];
              if (meets)
                append_record(outgoing[r], result.global_index[j], cloud, j);
            }
        }
      const auto incoming =
        dealii::Utilities::MPI::some_to_some(communicator, outgoing);
      constexpr unsigned int size = 2 * dim + 2;
      for (const auto &[from, records] : incoming)
        for (unsigned int k = 0; k + size <= records.size(); k += size)
          {
            dealii::Point<dim>     x;
            dealii::Tensor<1, dim> radii;
            for (unsigned int d = 0; d < dim; ++d)
              {
                x[d]     = records[k + 1 + d];
                radii[d] = records[k + 1 + dim + d];
              }
            cloud.add(x, radii, records[k + 1 + 2 * dim]);
            result.global_index.push_back(
              static_cast<dealii::types::global_dof_index>(records[k]));
          }
    }



    template void
    number_and_share_particles(const dealii::Triangulation<1> &,
                               MPI_Comm,
                               DistributedParticles<1> &);
    template DistributedParticles<1>
    distributed_vertex_particles(const dealii::Triangulation<1> &,
                                 double,
                                 bool,
                                 MPI_Comm,
                                 const std::vector<bool> &,
                                 double,
                                 unsigned int,
                                 const dealii::Triangulation<1> *);
    template std::unique_ptr<dealii::Triangulation<1>>
    refined_copy(const dealii::Triangulation<1> &, unsigned int);
    template void
    number_and_share_particles(const dealii::Triangulation<2> &,
                               MPI_Comm,
                               DistributedParticles<2> &);
    template DistributedParticles<2>
    distributed_vertex_particles(const dealii::Triangulation<2> &,
                                 double,
                                 bool,
                                 MPI_Comm,
                                 const std::vector<bool> &,
                                 double,
                                 unsigned int,
                                 const dealii::Triangulation<2> *);
    template std::unique_ptr<dealii::Triangulation<2>>
    refined_copy(const dealii::Triangulation<2> &, unsigned int);
    template void
    number_and_share_particles(const dealii::Triangulation<3> &,
                               MPI_Comm,
                               DistributedParticles<3> &);
    template DistributedParticles<3>
    distributed_vertex_particles(const dealii::Triangulation<3> &,
                                 double,
                                 bool,
                                 MPI_Comm,
                                 const std::vector<bool> &,
                                 double,
                                 unsigned int,
                                 const dealii::Triangulation<3> *);
    template std::unique_ptr<dealii::Triangulation<3>>
    refined_copy(const dealii::Triangulation<3> &, unsigned int);
  } // namespace Spaces
} // namespace meshblend
