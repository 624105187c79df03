#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <meshblend/app/equations.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/app/steady_expectations.h>
#include <meshblend/app/steady_output.h>
#include <meshblend/app/study_results.h>
#include <meshblend/app/wave_runner.h>
#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/error_message.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/io/memory.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/partition_by_cost.h>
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
          , equation(find_equation(scene.equation).is_steady()
                       ? make_steady_equation<dim>(scene)
                       : nullptr)
          , report(report)
      {}



      template <int dim>
      void
      SceneRunner<dim>::check_inputs()
      {
        mesh.read(scene);
        if (equation)
          equation->setup(mesh, equation->sweep().front());
        else
          mesh.check_equation_boundary_ids(scene); // the wave equation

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

        level_outputs = make_level_outputs();

        // The output directory must be writable before any work is done.
        IO::ensure_directory(output_directory);
        IO::write_file_atomically(output_directory + "/.meshblend-write-test",
                                  "");
        std::filesystem::remove(output_directory + "/.meshblend-write-test");
      }



      template <int dim>
      Physics::SteadySettings
      SceneRunner<dim>::settings_for(const MethodChoice &choice) const
      {
        const MethodDescription &method = find_method(choice.name);
        Physics::SteadySettings  s;
        s.method         = method.dirichlet;
        s.weak_dirichlet = scene.weak_dirichlet;
        // FE shape functions are polynomials that the Gauss rule integrates
        // exactly: VCI would change nothing but the symmetry of the system.
        s.vci               = scene.method.vci && method.is_meshfree();
        s.quadrature_points = scene.method.quadrature_points;
        s.integration       = method.is_meshfree() ? scene.method.integration
                                                   : Physics::IntegrationSettings();
        s.solver            = scene.solver;
        s.threads           = scene.method.assembly_threads;
        s.kept_shape_data_bytes = std::size_t(scene.method.kept_shape_data_mib)
                                  << 20;
        return s;
      }



      template <int dim>
      void
      SceneRunner<dim>::run_method(MethodRecord &record)
      {
        // On several ranks the mesh is distributed (p4est: each rank holds
        // its cells and a ghost layer) for the methods that run on it, or
        // deal.II's parallel::shared triangulation: every rank holds all of
        // it, and its subdomain ids (METIS, weighted by cost once the space
        // exists) say which rank assembles, integrates and writes which
        // cell.
        const auto mesh = LinearAlgebra::make_triangulation<dim>(
          MPI_COMM_WORLD,
          parallel_mesh(scene.mesh.parallel_mesh,
                        find_method(record.choice.name),
                        scene.distributed_conditions()));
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
        for (const auto &output : level_outputs)
          if (output.finish)
            output.finish(record, tria);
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
        LevelSolution<dim>                         solution;
        auto                                      &space   = solution.space;
        auto                                      &problem = solution.problem;
        std::map<std::string, std::vector<double>> samples;
        for (unsigned int repeat = 0; repeat < scene.output.timing_repeats;
             ++repeat)
          {
            problem.reset();
            space.reset();
            auto start = Clock::now();
            this->mesh.refine(level, tria);
            const double mesh_seconds = seconds_since(start);
            start                     = Clock::now();
            const auto build_space    = [&]() {
              return App::make_space(scene,
                                     record.choice,
                                     tria,
                                     equation->essential_ids());
            };
            space = build_space();
            LinearAlgebra::partition_by_cost<dim>(
              tria, space, build_space, this->mesh.partition_by_cost(tria));
            const double space_seconds = seconds_since(start);
            problem =
              equation->make_problem(tria, *space, settings_for(record.choice));
            lr.results = problem->run();
            auto &s    = lr.results.seconds;
            s["mesh"]  = mesh_seconds;
            s["space"] = space_seconds;
            s["total"] += mesh_seconds + space_seconds;
            // The time to the solution: all but the error integral and the
            // solver diagnostics measured after the solve.
            double after = 0;
            for (const char *phase : {"errors", "diagnostics"})
              if (s.count(phase))
                after += s[phase];
            s["to solution"] = s["total"] - after;
            for (const auto &[phase, seconds] : s)
              samples[phase].push_back(seconds);
          }
        for (const auto &[phase, values] : samples)
          lr.seconds[phase] = median(values);
        // Once, for the partition the kept solve ran on.
        lr.results.cost_per_rank = LinearAlgebra::cost_per_rank(tria, *space);
        return solution;
      }



      template <int dim>
      void
      SceneRunner<dim>::record_level(MethodRecord                     &record,
                                     const dealii::Triangulation<dim> &tria,
                                     const LevelSolution<dim>         &solution,
                                     LevelRecord                      &lr)
      {
        const auto              &space  = solution.space;
        const MethodDescription &method = find_method(record.choice.name);
        if (record.label.empty() && method.space == SpaceKind::hybrid &&
            equation->essential_ids().empty())
          out << "note: " << record.choice.name
              << " without an essential boundary has no FE band; it runs "
                 "as the pure meshfree space "
              << space->name() << ".\n";
        if (record.label.empty())
          record.label = space->name() + method.label_suffix +
                         equation->sweep_label(record.nu);
        lr.fe_dofs = space->n_fe_dofs();
        if (space->particle_cloud())
          lr.particle_dofs = space->n_dofs() - space->n_fe_dofs();
        const bool distributed = Base::is_distributed(tria);
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned() || !distributed)
            ++lr.zones[static_cast<unsigned int>(space->zone(cell))];
        if (distributed)
          for (auto &count : lr.zones)
            count = dealii::Utilities::MPI::sum(count, MPI_COMM_WORLD);
        IO::Progress::message("  " + std::to_string(lr.results.n_dofs) +
                              " DoFs, " + lr.results.solver.solver + " " +
                              std::to_string(lr.results.solver.iterations) +
                              " it., " + std::to_string(lr.seconds["total"]) +
                              " s");
        // The level outputs the scene names, timed together.
        const auto start = Clock::now();
        for (const auto &output : level_outputs)
          output.write(record, lr, tria, *space, solution.solution());
        if (!level_outputs.empty())
          lr.seconds["output"] = seconds_since(start);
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
        if (!equation) // the wave equation, which has its own driver
          {
            WaveSceneContext<dim> context{
              scene, output_directory, out, mesh, report};
            return run_wave_scene(context);
          }
        // One pass over the methods per value of the equation's sweep (the
        // Poisson ratios of elasticity); the expressions are parsed again
        // for each, as they may use it.
        const std::vector<double> sweep   = equation->sweep();
        double                    current = sweep.front();
        for (const double value : sweep)
          {
            if (value != current)
              {
                current = value;
                equation->setup(mesh, value);
              }
            for (const auto &choice : scene.method.methods)
              {
                MethodRecord record;
                record.choice = choice;
                record.nu     = value;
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
