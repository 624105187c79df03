#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria_base.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/postprocess/particle_output.h>
#include <meshblend/postprocess/solution_output.h>

#include <cmath>
#include <tuple>

#include "steady_driver.h"

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      namespace
      {
        /// This rank's own particles on a distributed mesh, with their
        /// parameters in @p parameters (zeros unless @p scalar).
        template <int dim>
        Meshfree::ParticleCloud<dim>
        own_particles(const Spaces::ApproximationSpace<dim>       &space,
                      const dealii::TrilinosWrappers::MPI::Vector &solution,
                      const bool                                   scalar,
                      dealii::Vector<double>                      &parameters)
        {
          const auto        &held  = *space.particle_cloud();
          const unsigned int n_own = space.n_locally_owned_particles();
          Meshfree::ParticleCloud<dim> cloud;
          parameters.reinit(n_own);
          for (unsigned int j = 0; j < n_own; ++j)
            {
              cloud.add(held.position(j), held.radii(j), held.volume(j));
              parameters[j] = scalar ? solution[space.global_dof_index(j)] : 0.;
            }
          return cloud;
        }
      } // namespace


      template <int dim>
      std::vector<LevelOutput<dim>>
      SceneRunner<dim>::make_level_outputs()
      {
        std::vector<LevelOutput<dim>> outputs;
        if (scene.output.vtu)
          outputs.push_back(
            {"VTU",
             [this](MethodRecord                                &record,
                    LevelRecord                                 &lr,
                    const dealii::Triangulation<dim>            &tria,
                    const Spaces::ApproximationSpace<dim>       &space,
                    const dealii::TrilinosWrappers::MPI::Vector &solution) {
               write_level_output(record, lr.level, tria, space, solution);
             },
             [this](const MethodRecord               &record,
                    const dealii::Triangulation<dim> &tria) {
               write_pvd(record, tria);
             }});
        if (!probe_points.empty())
          outputs.push_back(
            {"probes",
             [this](MethodRecord                                &record,
                    LevelRecord                                 &lr,
                    const dealii::Triangulation<dim>            &tria,
                    const Spaces::ApproximationSpace<dim>       &space,
                    const dealii::TrilinosWrappers::MPI::Vector &solution) {
               lr.probe_stress_error =
                 evaluate_probes(record, tria, space, solution);
             },
             {}});
        return outputs;
      }



      template <int dim>
      double
      SceneRunner<dim>::evaluate_probes(
        MethodRecord                                &record,
        const dealii::Triangulation<dim>            &tria,
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution) const
      {
        auto probes =
          Base::is_distributed(tria)
            ? evaluate_owned_probes(tria, space, solution)
            : equation->evaluate_probes(tria, space, solution, probe_points);
        record.probes       = std::move(probes.rows);
        record.probe_errors = std::move(probes.errors);
        return probes.worst_stress;
      }



      template <int dim>
      ProbeValues
      SceneRunner<dim>::evaluate_owned_probes(
        const dealii::Triangulation<dim>            &tria,
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution) const
      {
        // On a distributed mesh a rank knows the solution on its own cells
        // only: each probe is evaluated by the lowest rank that owns a cell
        // around it, and every rank gets the rows in the probes' order.
        const MPI_Comm     comm = MPI_COMM_WORLD;
        const unsigned int rank =
          dealii::Utilities::MPI::this_mpi_process(comm);
        const unsigned int n = dealii::Utilities::MPI::n_mpi_processes(comm);
        std::vector<unsigned int> owner(probe_points.size(), n);
        for (unsigned int k = 0; k < probe_points.size(); ++k)
          try
            {
              const auto found =
                dealii::GridTools::find_active_cell_around_point(
                  space.mapping(), tria, probe_points[k]);
              if (found.first.state() == dealii::IteratorState::valid &&
                  found.first->is_locally_owned())
                owner[k] = rank;
            }
          catch (...)
            {}
        dealii::Utilities::MPI::min(owner, comm, owner);
        std::vector<dealii::Point<dim>> points;
        std::vector<unsigned int>       which;
        for (unsigned int k = 0; k < probe_points.size(); ++k)
          {
            AssertThrow(owner[k] < n,
                        dealii::ExcMessage("No rank owns a cell around probe "
                                           "point " +
                                           std::to_string(k + 1) +
                                           "; move it into the domain."));
            if (owner[k] == rank)
              {
                points.push_back(probe_points[k]);
                which.push_back(k);
              }
          }
        const auto local =
          equation->evaluate_probes(tria, space, solution, points);
        const auto all = dealii::Utilities::MPI::all_gather(
          comm,
          std::make_tuple(which, local.rows, local.errors, local.worst_stress));
        ProbeValues probes;
        probes.rows.resize(probe_points.size());
        probes.errors.resize(probe_points.size());
        bool any_stress = false;
        for (const auto &[indices, rows, errors, worst] : all)
          {
            for (unsigned int i = 0; i < indices.size(); ++i)
              {
                probes.rows[indices[i]]   = rows[i];
                probes.errors[indices[i]] = errors[i];
              }
            if (!indices.empty() && !std::isnan(worst))
              {
                probes.worst_stress =
                  any_stress ? std::max(probes.worst_stress, worst) : worst;
                any_stress = true;
              }
          }
        return probes;
      }



      template <int dim>
      void
      SceneRunner<dim>::write_level_output(
        const MethodRecord                          &record,
        const unsigned int                           level,
        const dealii::Triangulation<dim>            &tria,
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution)
      {
        // The zone of every cell: 0 FE, 1 transition, 2 meshfree.
        dealii::Vector<float> zone(tria.n_active_cells());
        for (const auto &cell : tria.active_cell_iterators())
          zone[cell->active_cell_index()] =
            static_cast<float>(space.zone(cell));
        const std::string filename = output_directory + "/" + record.label +
                                     "_level" + std::to_string(level) + ".vtu";
        equation->write_vtu(tria,
                            space,
                            solution,
                            filename,
                            scene.output.subdivisions,
                            {{"zone", zone}});
        const Meshfree::ParticleCloud<dim> *particles = space.particle_cloud();
        if (level + 1 != scene.mesh.refinements || particles == nullptr)
          return;
        // The particles' parameters where there is one per particle.
        const bool        scalar = equation->is_scalar();
        const std::string file =
          output_directory + "/" + record.label + "_particles.vtu";
        dealii::Vector<double> parameters;
        if (Base::is_distributed(tria))
          {
            // A rank holds its own particles and ghosts: each writes its
            // own into a piece, rank 0 the record.
            const auto cloud =
              own_particles(space, solution, scalar, parameters);
            Postprocess::write_particle_pieces(
              cloud,
              file,
              scalar ? &parameters : nullptr,
              dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(
                tria)
                .get_communicator());
            return;
          }
        parameters.reinit(particles->size());
        for (unsigned int j = 0; j < particles->size(); ++j)
          parameters[j] = scalar ? solution[space.global_dof_index(j)] : 0.;
        Postprocess::write_particles_vtu(*particles,
                                         file,
                                         scalar ? &parameters : nullptr);
      }



      template <int dim>
      void
      SceneRunner<dim>::write_pvd(const MethodRecord               &record,
                                  const dealii::Triangulation<dim> &tria) const
      {
        std::vector<std::pair<double, std::string>> files;
        for (unsigned int level = 0; level < scene.mesh.refinements; ++level)
          files.emplace_back(
            level,
            Postprocess::vtu_file_name(tria,
                                       record.label + "_level" +
                                         std::to_string(level)));
        std::ostringstream pvd;
        dealii::DataOutBase::write_pvd_record(pvd, files);
        IO::write_file_atomically(output_directory + "/" + record.label +
                                    ".pvd",
                                  pvd.str());
      }



      /// The DoFs each rank owned and held as ghosts ("null" on one rank).
      template class SceneRunner<1>;
      template class SceneRunner<2>;
      template class SceneRunner<3>;
    } // namespace internal
  }   // namespace App
} // namespace meshblend
