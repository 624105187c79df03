#include <deal.II/base/exceptions.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/distributed/tria_base.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/spaces/distributed_particles.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/particle_file.h>
#include <meshblend/spaces/vertex_particles.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

namespace meshblend
{
  namespace Spaces
  {



    template <int dim>
    double
    EFGSpace<dim>::default_dilation(const unsigned int degree)
    {
      return degree <= 1 ? 2.5 : 3.5;
    }



    template <int dim>
    EFGSpace<dim>::EFGSpace(const dealii::Triangulation<dim> &triangulation,
                            const EFGSettings                &s)
        : settings(s)
        , mapping_q(s.mapping_degree)
        , geometry_fe(1)
        , kernel(s.kernel, s.shape)
        , scratch([this]() {
          return std::make_unique<MeshfreeScratch<dim>>(
            mapping_q,
            geometry_fe,
            dealii::update_quadrature_points | dealii::update_JxW_values,
            *evaluator);
        })
    {
      if (settings.dilation <= 0)
        settings.dilation = default_dilation(settings.degree);
      AssertThrow(settings.dilation >= 1.0,
                  dealii::ExcMessage(
                    "The EFG support dilation must be at least 1 (got " +
                    std::to_string(settings.dilation) + ")."));

      AssertThrow(settings.perturbation >= 0 && settings.perturbation < 0.5,
                  dealii::ExcMessage(
                    "The particle perturbation must lie in [0, 0.5) of the "
                    "spacing (got " +
                    std::to_string(settings.perturbation) + ")."));
      if (Base::is_distributed(triangulation))
        add_distributed_particles(triangulation);
      else if (!settings.particle_file.empty())
        cloud = file_particles(triangulation,
                               mapping_q,
                               settings.particle_file,
                               settings.dilation);
      else if (settings.particle_refinement > 0)
        {
          dealii::Triangulation<dim> refined;
          refined.copy_triangulation(triangulation);
          refined.refine_global(settings.particle_refinement);
          cloud =
            vertex_particles(refined,
                             settings.dilation,
                             settings.perturbation,
                             settings.seed,
                             {},
                             settings.shape == Meshfree::SupportShape::box,
                             settings.perturbation_draws);
        }
      else
        cloud = vertex_particles(triangulation,
                                 settings.dilation,
                                 settings.perturbation,
                                 settings.seed,
                                 {},
                                 settings.shape == Meshfree::SupportShape::box,
                                 settings.perturbation_draws);
      make_particle_functions(cloud, kernel, settings, search, evaluator);
    }



    template <int dim>
    void
    EFGSpace<dim>::add_distributed_particles(
      const dealii::Triangulation<dim> &mesh)
    {
      distributed = true;
      const MPI_Comm communicator =
        dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(mesh)
          .get_communicator();
      // A particle file takes the place of the vertices, as on one process.
      AssertThrow(!settings.particle_file.empty() ||
                    settings.perturbation == 0 ||
                    settings.perturbation_draws == PerturbationDraws::position,
                  dealii::ExcMessage(
                    "EFG on a distributed mesh places its particles at the "
                    "vertices of the mesh or of its refined copy, unperturbed "
                    "or perturbed by position, or where a particle file "
                    "says: a perturbation drawn in sequence needs the shared "
                    "mesh (Mesh/Parallel mesh = shared), or set "
                    "Particles/Perturbation draws = position."));
      // Particles/Refinement: the vertices of a refined copy on the same
      // partition, as the serial path takes those of its refined copy.
      const auto refined =
        settings.particle_file.empty() && settings.particle_refinement > 0
          ? refined_copy(mesh, settings.particle_refinement)
          : nullptr;
      auto particles =
        settings.particle_file.empty()
          ? distributed_vertex_particles(refined ? *refined : mesh,
                                         settings.dilation,
                                         settings.shape ==
                                           Meshfree::SupportShape::box,
                                         communicator,
                                         {},
                                         settings.perturbation,
                                         settings.seed,
                                         &mesh)
          : distributed_file_particles(mesh,
                                       mapping_q,
                                       settings.particle_file,
                                       settings.dilation,
                                       communicator);
      cloud        = std::move(particles.cloud);
      global_index = std::move(particles.global_index);
      owned        = std::move(particles.owned);
      n_global     = particles.n_global;
    }



    template <int dim>
    void
    EFGSpace<dim>::to_global(CellShapeData<dim> &data) const
    {
      if (distributed)
        for (auto &dof : data.dofs)
          dof = global_index[dof];
    }



    template <int dim>
    std::string
    EFGSpace<dim>::name() const
    {
      return "efg-" + Meshfree::to_string(settings.correction) + "-" +
             std::to_string(settings.degree);
    }



    template <int dim>
    void
    EFGSpace<dim>::get_dof_indices(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &dofs) const
    {
      particle_dofs(search->particles_meeting(particle_query_box<dim>(cell)),
                    dofs);
    }



    template <int dim>
    void
    EFGSpace<dim>::particle_dofs(
      const std::vector<unsigned int>              &ids,
      std::vector<dealii::types::global_dof_index> &dofs) const
    {
      dofs.resize(ids.size());
      for (unsigned int i = 0; i < ids.size(); ++i)
        dofs[i] = distributed ? global_index[ids[i]] : ids[i];
    }



    template <int dim>
    void
    EFGSpace<dim>::point_supports(
      const cell_iterator                          &cell,
      const std::vector<dealii::Point<dim>>        &points,
      std::vector<dealii::types::global_dof_index> &dofs,
      std::vector<std::uint64_t>                   &bits) const
    {
      const auto ids = search->particles_meeting(particle_query_box<dim>(cell));
      particle_dofs(ids, dofs);
      bits.assign(ids.size() * ((points.size() + 63) / 64), 0);
      search->mark_covered_points(ids, points, 0, bits);
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit_cell(const cell_iterator           &cell,
                               const dealii::Quadrature<dim> &quadrature,
                               const unsigned int             flags,
                               CellShapeData<dim>            &data) const
    {
      auto &thread = scratch.get();
      copy_geometry(thread.fe_values.reinit(cell, quadrature), false, data);
      evaluate_particle_functions(*search,
                                  cell,
                                  "cell " + cell->id().to_string(),
                                  flags,
                                  0,
                                  thread,
                                  data);
      to_global(data);
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit(const cell_iterator           &cell,
                          const dealii::Quadrature<dim> &quadrature,
                          CellShapeData<dim>            &data) const
    {
      reinit_cell(cell,
                  quadrature,
                  Meshfree::values | Meshfree::gradients,
                  data);
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit_values(const cell_iterator           &cell,
                                 const dealii::Quadrature<dim> &quadrature,
                                 CellShapeData<dim>            &data) const
    {
      reinit_cell(cell, quadrature, Meshfree::values, data);
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit_with_hessians(
      const cell_iterator           &cell,
      const dealii::Quadrature<dim> &quadrature,
      CellShapeData<dim>            &data) const
    {
      reinit_cell(cell,
                  quadrature,
                  Meshfree::values | Meshfree::gradients | Meshfree::hessians,
                  data);
    }



    template <int dim>
    void
    EFGSpace<dim>::reinit_face(const cell_iterator               &cell,
                               const unsigned int                 face,
                               const dealii::Quadrature<dim - 1> &quadrature,
                               CellShapeData<dim>                &data) const
    {
      auto &thread = scratch.get();
      copy_geometry(thread.fe_values.reinit(cell, face, quadrature),
                    true,
                    data);
      evaluate_particle_functions(*search,
                                  cell,
                                  "cell " + cell->id().to_string(),
                                  Meshfree::values | Meshfree::gradients,
                                  0,
                                  thread,
                                  data);
      to_global(data);
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    EFGSpace<dim>::dof_positions() const
    {
      // On a distributed mesh the space says which DoFs are whose itself.
      Assert(!distributed, dealii::ExcNotImplemented());
      std::vector<dealii::Point<dim>> points(cloud.size());
      for (unsigned int j = 0; j < cloud.size(); ++j)
        points[j] = cloud.position(j);
      return points;
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    EFGSpace<dim>::positions_of(const dealii::IndexSet &dofs) const
    {
      if (!distributed)
        return ApproximationSpace<dim>::positions_of(dofs);
      DofPositions<dim> positions(dofs);
      for (unsigned int j = 0; j < cloud.size(); ++j)
        positions.put(global_index[j], cloud.position(j));
      return positions.take();
    }



    template class EFGSpace<1>;
    template class EFGSpace<2>;
    template class EFGSpace<3>;
  } // namespace Spaces
} // namespace meshblend
