#include <deal.II/base/data_out_base.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/postprocess/particle_output.h>
#include <meshblend/postprocess/solution_output.h>

#include "steady_driver.h"

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      template <int dim>
      std::vector<LevelOutput<dim>>
      SceneRunner<dim>::make_level_outputs()
      {
        std::vector<LevelOutput<dim>> outputs;
        if (scene.output.vtu)
          outputs.push_back(
            {"VTU",
             [this](MethodRecord                          &record,
                    LevelRecord                           &lr,
                    const dealii::Triangulation<dim>      &tria,
                    const Spaces::ApproximationSpace<dim> &space,
                    const dealii::Vector<double>          &solution) {
               write_level_output(record, lr.level, tria, space, solution);
             },
             [this](const MethodRecord               &record,
                    const dealii::Triangulation<dim> &tria) {
               write_pvd(record, tria);
             }});
        if (!probe_points.empty())
          outputs.push_back(
            {"probes",
             [this](MethodRecord                          &record,
                    LevelRecord                           &lr,
                    const dealii::Triangulation<dim>      &tria,
                    const Spaces::ApproximationSpace<dim> &space,
                    const dealii::Vector<double>          &solution) {
               lr.probe_stress_error =
                 evaluate_probes(record, tria, space, solution);
             },
             {}});
        return outputs;
      }



      template <int dim>
      double
      SceneRunner<dim>::evaluate_probes(
        MethodRecord                          &record,
        const dealii::Triangulation<dim>      &tria,
        const Spaces::ApproximationSpace<dim> &space,
        const dealii::Vector<double>          &solution) const
      {
        auto probes =
          equation->evaluate_probes(tria, space, solution, probe_points);
        record.probes       = std::move(probes.rows);
        record.probe_errors = std::move(probes.errors);
        return probes.worst_stress;
      }



      template <int dim>
      void
      SceneRunner<dim>::write_level_output(
        const MethodRecord                    &record,
        const unsigned int                     level,
        const dealii::Triangulation<dim>      &tria,
        const Spaces::ApproximationSpace<dim> &space,
        const dealii::Vector<double>          &solution)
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
        const auto            &cloud  = *particles;
        const unsigned int     first  = space.n_fe_dofs();
        const bool             scalar = equation->is_scalar();
        dealii::Vector<double> parameters(cloud.size());
        for (unsigned int j = 0; j < cloud.size(); ++j)
          parameters[j] = scalar ? solution[first + j] : 0.;
        Postprocess::write_particles_vtu(cloud,
                                         output_directory + "/" + record.label +
                                           "_particles.vtu",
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
