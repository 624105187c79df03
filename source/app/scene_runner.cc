#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <meshblend/app/expressions.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/app/steady_expectations.h>
#include <meshblend/app/steady_output.h>
#include <meshblend/app/study_results.h>
#include <meshblend/app/wave_runner.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/error_message.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/io/memory.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/partition_by_cost.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/postprocess/convergence_rate.h>
#include <meshblend/postprocess/particle_output.h>
#include <meshblend/postprocess/solution_output.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "steady_driver.h"


namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      using Clock = std::chrono::steady_clock;

      double
      seconds_since(const Clock::time_point start)
      {
        return std::chrono::duration<double>(Clock::now() - start).count();
      }



      /// A number as a short label ("0.4999", "1e+04").
      std::string
      short_number(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }

      double
      median(std::vector<double> values)
      {
        std::sort(values.begin(), values.end());
        const auto n = values.size();
        return n % 2 ? values[n / 2]
                     : 0.5 * (values[n / 2 - 1] + values[n / 2]);
      }

      template <int dim>
      SceneRunner<dim>::SceneRunner(const Scene       &scene,
                                    const std::string &output_directory,
                                    std::ostream      &out,
                                    SceneReport       *report)
          : scene(scene)
          , output_directory(output_directory)
          , out(out)
          , elasticity(scene.equation == "elasticity")
          , current_nu(scene.elasticity.poisson_ratio)
          , report(report)
      {}



      template <int dim>
      std::unique_ptr<dealii::FunctionParser<dim>>
      SceneRunner<dim>::expression(const std::string &entry,
                                   const std::string &text,
                                   const unsigned int n_components,
                                   const bool         time_dependent) const
      {
        return parse_expression<dim>(scene,
                                     mesh.coarse(),
                                     elasticity,
                                     current_nu,
                                     entry,
                                     text,
                                     n_components,
                                     time_dependent);
      }



      template <int dim>
      void
      SceneRunner<dim>::setup_diffusion_data()
      {
        const auto optional = [this](const std::string &entry,
                                     const std::string &text) {
          return text.empty() ? nullptr : expression(entry, text);
        };
        exact =
          optional("Equation/Exact solution", scene.diffusion.exact_solution);
        source = expression("Equation/Right-hand side",
                            scene.diffusion.right_hand_side);
        kappa  = expression("Equation/Diffusion coefficient",
                           scene.diffusion.coefficient);
        reaction =
          expression("Equation/Reaction coefficient", scene.diffusion.reaction);
        dirichlet =
          optional("Equation/Dirichlet data", scene.diffusion.dirichlet_data);
        neumann =
          expression("Equation/Neumann data", scene.diffusion.neumann_data);
        // Coefficients at the coarse vertices: a negative or NaN kappa or c
        // is a scene error, not a solver failure later.
        for (const auto &v : mesh.coarse().get_vertices())
          {
            const double       k = kappa->value(v), c = reaction->value(v);
            std::ostringstream where;
            where << v;
            AssertThrow(std::isfinite(k) && k > 0,
                        dealii::ExcMessage(
                          "Equation/Diffusion coefficient is " +
                          std::to_string(k) + " at (" + where.str() +
                          "); it must be positive and finite."));
            AssertThrow(std::isfinite(c) && c >= 0,
                        dealii::ExcMessage(
                          "Equation/Reaction coefficient is " +
                          std::to_string(c) + " at (" + where.str() +
                          "); it must be non-negative and finite."));
          }

        data.kappa     = kappa.get();
        data.reaction  = reaction.get();
        data.source    = source.get();
        data.exact     = exact.get();
        data.dirichlet = dirichlet ? dirichlet.get() : exact.get();
        data.neumann   = neumann.get();
        data.dirichlet_ids.insert(scene.diffusion.dirichlet_ids.begin(),
                                  scene.diffusion.dirichlet_ids.end());
        data.neumann_ids.insert(scene.diffusion.neumann_ids.begin(),
                                scene.diffusion.neumann_ids.end());
        for (const auto &[m, factor] : scene.diffusion.diffusion_per_material)
          data.kappa_per_material[m] = factor;
        for (const auto &[m, factor] : scene.diffusion.reaction_per_material)
          data.reaction_per_material[m] = factor;
      }



      template <int dim>
      void
      SceneRunner<dim>::setup_elasticity_data()
      {
        const auto optional = [this](const std::string &entry,
                                     const std::string &text) {
          return text.empty() ? nullptr
                              : expression("Elasticity/" + entry, text, dim);
        };
        exact_u =
          optional("Exact displacement", scene.elasticity.exact_displacement);
        body_force = optional("Body force", scene.elasticity.body_force);
        displacement =
          optional("Displacement data", scene.elasticity.displacement_data);
        traction = optional("Traction data", scene.elasticity.traction_data);
        edata    = Physics::ElasticityData<dim>();
        edata.material     = {scene.elasticity.youngs_modulus, current_nu};
        edata.plane_stress = scene.elasticity.plane_stress;
        for (const auto &[m, values] : scene.elasticity.elastic_per_material)
          edata.per_material[m] = {values.first, values.second};
        edata.body_force = body_force.get();
        edata.dirichlet  = displacement ? displacement.get() : exact_u.get();
        edata.traction   = traction.get();
        edata.exact      = exact_u.get();
        edata.traction_from_exact = scene.elasticity.traction_from_exact;
        for (const auto &[id, mask] : scene.elasticity.displacement_parts)
          edata.dirichlet_parts[id] =
            std::vector<bool>(mask.begin(), mask.begin() + dim);
        edata.traction_ids.insert(scene.elasticity.traction_ids.begin(),
                                  scene.elasticity.traction_ids.end());
      }



      template <int dim>
      void
      SceneRunner<dim>::check_inputs()
      {
        mesh.read(scene);
        const auto check_ids = [this](const std::set<unsigned int> &ids,
                                      const std::string            &entry) {
          mesh.check_boundary_ids(ids, entry);
        };
        if (elasticity)
          {
            std::set<unsigned int> ids;
            for (const auto &part : scene.elasticity.displacement_parts)
              ids.insert(part.first);
            check_ids(ids, "Elasticity/Displacement boundary ids");
            check_ids(scene.elasticity.traction_ids,
                      "Elasticity/Traction boundary ids");
            setup_elasticity_data();
          }
        else
          {
            check_ids(scene.diffusion.dirichlet_ids,
                      "Equation/Dirichlet boundary ids");
            check_ids(scene.diffusion.neumann_ids,
                      "Equation/Neumann boundary ids");
            if (scene.equation == "diffusion")
              setup_diffusion_data();
          }

        // Probe points from the scene and from a file.
        std::vector<std::vector<double>> points = scene.output.probe_points;
        if (!scene.output.probe_file.empty())
          {
            const std::string path =
              resolve_file(scene, scene.output.probe_file, "probe file");
            std::ifstream in(path);
            AssertThrow(in,
                        dealii::ExcMessage("Cannot read the probe file '" +
                                           path + "'."));
            unsigned int line_number = 0;
            for (std::string line; std::getline(in, line);)
              {
                ++line_number;
                if (line.find('#') != std::string::npos)
                  line.erase(line.find('#'));
                std::istringstream  words(line);
                std::vector<double> p;
                for (double x; words >> x;)
                  p.push_back(x);
                if (p.empty() && words.eof())
                  continue;
                AssertThrow(p.size() == dim && words.eof(),
                            dealii::ExcMessage(
                              "Probe file '" + path + "', line " +
                              std::to_string(line_number) + ": expected " +
                              std::to_string(dim) + " numbers."));
                points.push_back(p);
              }
          }
        for (const auto &p : points)
          {
            dealii::Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = p[d];
            probe_points.push_back(x);
          }
        // Every probe point must be inside the (coarse) mesh now, not after
        // the solves.
        if (!probe_points.empty())
          {
            const Spaces::FESpace<dim> fe(mesh.coarse(), 1);
            Postprocess::evaluate_at_points(mesh.coarse(),
                                            fe,
                                            dealii::Vector<double>(fe.n_dofs()),
                                            probe_points);
          }

        // The output directory must be writable before any work is done.
        IO::ensure_directory(output_directory);
        IO::write_file_atomically(output_directory + "/.meshblend-write-test",
                                  "");
        std::filesystem::remove(output_directory + "/.meshblend-write-test");
      }



      template <int dim>
      Physics::DiffusionSettings
      SceneRunner<dim>::settings_for(const MethodChoice &choice) const
      {
        const MethodDescription   &method = find_method(choice.name);
        Physics::DiffusionSettings s;
        s.method         = method.dirichlet;
        s.weak_dirichlet = scene.weak_dirichlet;
        // FE shape functions are polynomials that the Gauss rule integrates
        // exactly: VCI would change nothing but the symmetry of the system.
        s.vci               = scene.method.vci && method.is_meshfree();
        s.quadrature_points = scene.method.quadrature_points;
        s.solver            = scene.solver;
        s.threads           = scene.method.assembly_threads;
        return s;
      }



      template <int dim>
      Physics::ElasticitySettings
      SceneRunner<dim>::elasticity_settings_for(
        const MethodChoice &choice) const
      {
        // Both equations take the same steady settings.
        Physics::ElasticitySettings s;
        static_cast<Physics::SteadySettings &>(s) = settings_for(choice);
        return s;
      }



      template <int dim>
      void
      SceneRunner<dim>::run_method(MethodRecord &record)
      {
        // On several ranks the mesh is deal.II's parallel::shared
        // triangulation: every rank holds all of it, and its subdomain ids
        // (METIS, weighted by cost once the space exists) say which rank
        // assembles, integrates and writes which cell.
        const auto mesh = LinearAlgebra::make_triangulation<dim>();
        dealii::Triangulation<dim> &tria = *mesh;
        for (unsigned int level = 0; level < scene.mesh.refinements; ++level)
          {
            IO::Progress::message(record.choice.name + " (degree " +
                                  std::to_string(record.choice.degree) +
                                  "), level " + std::to_string(level + 1) +
                                  "/" + std::to_string(scene.mesh.refinements));
            LevelRecord lr;
            lr.level            = level;
            const auto solution = solve_level(record, level, tria, lr);
            record_level(record, tria, solution, lr);
            record.levels.push_back(lr);
          }
        fit_rates(record);
        if (scene.output.vtu)
          write_pvd(record, tria);
      }



      template <int dim>
      LevelSolution<dim>
      SceneRunner<dim>::solve_level(const MethodRecord         &record,
                                    const unsigned int          level,
                                    dealii::Triangulation<dim> &tria,
                                    LevelRecord                &lr)
      {
        // Output/Timing repeats solves from the mesh on; the phase times
        // are the medians, the last solve is kept.
        LevelSolution<dim> solution;
        auto              &space   = solution.space;
        auto              &problem = solution.diffusion;
        auto              &elastic = solution.elasticity;
        std::map<std::string, std::vector<double>> samples;
        for (unsigned int repeat = 0; repeat < scene.output.timing_repeats;
             ++repeat)
          {
            problem.reset();
            elastic.reset();
            space.reset();
            auto start = Clock::now();
            this->mesh.refine(level, tria);
            const double mesh_seconds = seconds_since(start);
            start                     = Clock::now();
            space =
              App::make_space(scene, record.choice, tria, essential_ids(scene));
            LinearAlgebra::partition_by_cost(tria, *space);
            const double space_seconds = seconds_since(start);
            if (elasticity)
              {
                elastic = std::make_unique<Physics::ElasticityProblem<dim>>(
                  tria, *space, edata, elasticity_settings_for(record.choice));
                lr.results = elastic->run();
              }
            else
              {
                problem = std::make_unique<Physics::DiffusionProblem<dim>>(
                  tria, *space, data, settings_for(record.choice));
                lr.results = problem->run();
              }
            auto &s    = lr.results.seconds;
            s["mesh"]  = mesh_seconds;
            s["space"] = space_seconds;
            s["total"] += mesh_seconds + space_seconds;
            for (const auto &[phase, seconds] : s)
              samples[phase].push_back(seconds);
          }
        for (const auto &[phase, values] : samples)
          lr.seconds[phase] = median(values);
        return solution;
      }



      template <int dim>
      void
      SceneRunner<dim>::record_level(MethodRecord                     &record,
                                     const dealii::Triangulation<dim> &tria,
                                     const LevelSolution<dim>         &solution,
                                     LevelRecord                      &lr)
      {
        const auto              &space   = solution.space;
        const auto              *problem = solution.diffusion.get();
        const auto              *elastic = solution.elasticity.get();
        const unsigned int       level   = lr.level;
        const MethodDescription &method  = find_method(record.choice.name);
        if (record.label.empty() && method.space == SpaceKind::hybrid &&
            essential_ids(scene).empty())
          out << "note: " << record.choice.name
              << " without an essential boundary has no FE band; it runs "
                 "as the pure meshfree space "
              << space->name() << ".\n";
        if (record.label.empty())
          record.label = space->name() + method.label_suffix +
                         (scene.elasticity.poisson_sweep.empty()
                            ? ""
                            : "-nu" + short_number(record.nu));
        lr.fe_dofs = space->n_fe_dofs();
        if (const auto *cloud = space->particle_cloud())
          lr.particle_dofs = cloud->size();
        for (const auto &cell : tria.active_cell_iterators())
          ++lr.zones[static_cast<unsigned int>(space->zone(cell))];
        IO::Progress::message("  " + std::to_string(lr.results.n_dofs) +
                              " DoFs, " + lr.results.solver.solver + " " +
                              std::to_string(lr.results.solver.iterations) +
                              " it., " + std::to_string(lr.seconds["total"]) +
                              " s");
        if (scene.output.vtu)
          {
            const auto start = Clock::now();
            write_level_output(
              record, level, tria, *space, solution.solution(), elastic);
            lr.seconds["output"] = seconds_since(start);
          }
        if (!probe_points.empty())
          lr.probe_stress_error =
            evaluate_probes(record, tria, *space, problem, elastic);
        lr.peak_memory_mb = IO::peak_resident_memory_mb();
      }



      template <int dim>
      void
      SceneRunner<dim>::fit_rates(MethodRecord &record) const
      {
        if (record.levels.size() >= 2 && exact_solution())
          {
            std::vector<double> hs, l2, h1, energy;
            for (const auto &lr : record.levels)
              {
                hs.push_back(
                  Postprocess::mean_cell_size(lr.results.n_cells, dim));
                l2.push_back(lr.results.l2);
                h1.push_back(lr.results.h1);
                energy.push_back(lr.results.energy);
              }
            record.rate_l2     = Postprocess::fitted_rate(hs, l2);
            record.rate_h1     = Postprocess::fitted_rate(hs, h1);
            record.rate_energy = Postprocess::fitted_rate(hs, energy);
            if (has_probe_stress())
              {
                std::vector<double> stress;
                for (const auto &lr : record.levels)
                  stress.push_back(lr.probe_stress_error);
                record.rate_probe_stress = Postprocess::fitted_rate(hs, stress);
              }
          }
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
      template <int dim>
      int
      SceneRunner<dim>::run()
      {
        check_inputs();
        if (!scene.title.empty())
          out << scene.title << "\n";
        out << "mesh: "
            << (mesh.path().empty() ? "deal.II " + scene.mesh.generator
                                    : mesh.path())
            << ", " << mesh.coarse().n_active_cells() << " coarse cells, "
            << scene.mesh.refinements << " level(s)\n";
        if (scene.equation == "wave")
          {
            WaveSceneContext<dim> context{
              scene, output_directory, out, mesh, report};
            return run_wave_scene(context);
          }
        // One pass over the methods per Poisson ratio of a sweep (elasticity);
        // the expressions are parsed again for each, as they may use nu.
        std::vector<double> ratios{current_nu};
        if (elasticity && !scene.elasticity.poisson_sweep.empty())
          ratios = scene.elasticity.poisson_sweep;
        for (const double nu : ratios)
          {
            if (elasticity && nu != current_nu)
              {
                current_nu = nu;
                setup_elasticity_data();
              }
            for (const auto &choice : scene.method.methods)
              {
                MethodRecord record;
                record.choice = choice;
                record.nu     = nu;
                run_method(record);
                records.push_back(std::move(record));
              }
          }
        return finish();
      }
      // Instantiated by run_scene() below; scene_level_output.cc
      // instantiates the members it defines.
    } // namespace internal



    int
    run_scene(const Scene      &scene,
              const RunOptions &options,
              std::ostream     &out,
              SceneReport      *report)
    {
      const std::string directory = options.output_directory.empty()
                                      ? scene.output.output_directory
                                      : options.output_directory;
      switch (scene.dimension)
        {
          case 1:
            return internal::SceneRunner<1>(scene, directory, out, report)
              .run();
          case 2:
            return internal::SceneRunner<2>(scene, directory, out, report)
              .run();
          default:
            return internal::SceneRunner<3>(scene, directory, out, report)
              .run();
        }
    }
  } // namespace App
} // namespace meshblend
