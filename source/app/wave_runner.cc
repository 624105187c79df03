#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/app/expressions.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/postprocessors.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/app/wave_results.h>
#include <meshblend/app/wave_runner.h>
#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/partition_by_cost.h>
#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/physics/collocation_wave_1d.h>
#include <meshblend/physics/wave_problem.h>
#include <meshblend/postprocess/convergence_rate.h>
#include <meshblend/postprocess/oscillation.h>
#include <meshblend/postprocess/solution_output.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/time/critical_time_step.h>
#include <meshblend/time/leap_frog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "wave_discretization.h"


namespace meshblend
{
  namespace App
  {
    namespace
    {
      using Clock      = std::chrono::steady_clock;
      const double nan = std::numeric_limits<double>::quiet_NaN();

      double
      seconds_since(const Clock::time_point start)
      {
        return std::chrono::duration<double>(Clock::now() - start).count();
      }


      template <int dim>
      using Discretization = internal::WaveDiscretization<dim>;



      /// An output of a wave run, called at every step with its energies
      /// and state.
      using StepObserver = std::function<void(const Time::EnergyRecord &,
                                              const Time::StateVector &)>;

      template <int dim>
      class WaveRunner
      {
      public:
        explicit WaveRunner(const WaveSceneContext<dim> &context)
            : context(context)
            , scene(context.scene)
            , out(context.out)
            , directory(context.output_directory)
        {}

        int
        run();

      private:
        /// The initial state, the exact solution and (1D) the string's ends.
        void
        read_inputs();
        /// Every level of @p choice, then its rates and temporal study.
        MethodRuns
        run_method(const MethodChoice &choice);
        /// One level: build, critical step, leap-frog run, L2 error; returns
        /// the final state (the finest level's discretization is kept).
        Time::StateVector
        run_level(MethodRuns &runs, unsigned int level, bool is_finest);
        /// The step of @p record from the critical one; refuses a step
        /// above it unless Wave/Allow unstable.
        void
        check_time_step(const MethodRuns             &runs,
                        const Time::CriticalTimeStep &critical,
                        WaveRecord                   &record) const;
        /// The finest level with the step halved Wave/Time refinements times.
        void
        temporal_study(MethodRuns &runs, const Time::StateVector &finest_state);
        /// Tables, expectations, summary.json and the report; the exit code.
        int
        finish();
        double
        l2_error(const Discretization<dim> &d,
                 const Time::StateVector   &u,
                 double                     time) const;
        void
        write_vtu(const Discretization<dim> &d,
                  const Time::StateVector   &u,
                  double                     time,
                  const std::string         &filename) const;
        /// The outputs of the finest level's run, each called at every
        /// step, built only when the scene names them: the energy history
        /// (always), the VTU series (Output/VTU) and the profiles (1D with
        /// Wave/Profile times).
        std::vector<StepObserver>
        make_step_observers(const Discretization<dim> &d,
                            MethodRuns                &runs,
                            const WaveRecord          &record);
        /// One leap-frog run; the finest level writes its energy history,
        /// VTU series and profiles (make_step_observers).
        Time::StateVector
        simulate(const Discretization<dim> &d,
                 MethodRuns                &runs,
                 WaveRecord                &record,
                 bool                       finest);
        /// The end time of a run: Wave/End time, or Number of steps times
        /// the level's step (the temporal study keeps that end time).
        double
        end_time(const WaveRecord &record) const
        {
          return scene.wave.n_steps > 0 ? scene.wave.n_steps * record.base_dt
                                        : scene.wave.end_time;
        }

        const WaveSceneContext<dim>                 &context;
        const Scene                                 &scene;
        std::ostream                                &out;
        const std::string                            directory;
        std::unique_ptr<dealii::FunctionParser<dim>> u0, v0, exact;
        /// Wave/* entry @p entry = @p text, an expression in x (y, z), t.
        std::unique_ptr<dealii::FunctionParser<dim>>
        time_expression(const std::string &entry, const std::string &text) const
        {
          return parse_expression<dim>(
            scene, context.mesh.coarse(), false, 0, entry, text, 1, true);
        }
        std::vector<MethodRuns> methods;
        /// The finest level of each method (kept for the temporal study).
        std::vector<std::unique_ptr<Discretization<dim>>> finest_levels;
        double x_left = 0, x_right = 1;
      };



      template <int dim>
      double
      WaveRunner<dim>::l2_error(const Discretization<dim> &d,
                                const Time::StateVector   &u,
                                const double               time) const
      {
        if (!exact)
          return nan;
        exact->set_time(time);
        return d.l2_error(u, *exact);
      }



      template <int dim>
      void
      WaveRunner<dim>::write_vtu(const Discretization<dim> &d,
                                 const Time::StateVector   &u,
                                 const double               time,
                                 const std::string         &filename) const
      {
        if (exact)
          exact->set_time(time);
        d.write_vtu(u, exact.get(), filename, scene.output.subdivisions);
      }



      template <int dim>
      std::vector<StepObserver>
      WaveRunner<dim>::make_step_observers(const Discretization<dim> &d,
                                           MethodRuns                &runs,
                                           const WaveRecord          &record)
      {
        std::vector<StepObserver> observers;
        const unsigned int        last = record.steps;
        // The energy history is streamed, so that a run stopped for
        // instability keeps every row up to the stop.
        if (IO::is_output_rank())
          {
            const std::string name =
              directory + "/energy_" + runs.label + ".csv";
            auto energy = std::make_shared<std::ofstream>(name);
            AssertThrow(*energy,
                        dealii::ExcMessage("Cannot write " + name + "."));
            *energy << "step,time,kinetic,strain,total,invariant\n"
                    << std::setprecision(12);
            observers.push_back(
              [this, energy, last](const Time::EnergyRecord &r,
                                   const Time::StateVector &) {
                if (r.step % scene.wave.energy_every == 0 || r.step == last)
                  *energy << r.step << ',' << r.time << ',' << r.kinetic << ','
                          << r.strain << ',' << r.total() << ',' << r.invariant
                          << '\n';
              });
          }
        if (scene.output.vtu)
          {
            auto pvd =
              std::make_shared<std::vector<std::pair<double, std::string>>>();
            observers.push_back(
              [this, &d, &runs, pvd, last](const Time::EnergyRecord &r,
                                           const Time::StateVector  &state) {
                const unsigned int every = scene.wave.output_every;
                if (!(r.step == 0 || r.step == last ||
                      (every > 0 && r.step % every == 0)))
                  return;
                std::ostringstream name;
                name << runs.label << "-" << std::setw(6) << std::setfill('0')
                     << r.step;
                write_vtu(d,
                          state,
                          r.time,
                          directory + "/" + name.str() + ".vtu");
                pvd->emplace_back(r.time,
                                  Postprocess::vtu_file_name(d.tria,
                                                             name.str()));
                std::ostringstream series;
                dealii::DataOutBase::write_pvd_record(series, *pvd);
                IO::write_file_atomically(directory + "/" + runs.label + ".pvd",
                                          series.str());
              });
          }
        if (dim == 1 && !scene.wave.profile_times.empty())
          {
            runs.profiles.clear();
            auto times =
              std::make_shared<std::vector<double>>(scene.wave.profile_times);
            std::sort(times->begin(), times->end());
            auto next = std::make_shared<unsigned int>(0);
            observers.push_back(
              [this, &d, &runs, &record, times, next](
                const Time::EnergyRecord &r, const Time::StateVector &state) {
                while (*next < times->size() &&
                       r.time >= (*times)[*next] - 0.5 * record.dt)
                  {
                    Profile p;
                    p.time   = r.time;
                    p.values = d.sample(x_left, x_right, state);
                    p.high_frequency =
                      Postprocess::high_frequency_fraction(p.values);
                    p.total_variation = Postprocess::total_variation(p.values);
                    runs.profiles.push_back(p);
                    ++*next;
                  }
              });
          }
        return observers;
      }



      template <int dim>
      Time::StateVector
      WaveRunner<dim>::simulate(const Discretization<dim> &d,
                                MethodRuns                &runs,
                                WaveRecord                &record,
                                const bool                 finest)
      {
        const auto       &system = d.system();
        Time::StateVector u, v;
        d.initial_state(*u0, *v0, u, v);

        Time::LeapFrogSettings settings;
        settings.time_step           = record.dt;
        settings.end_time            = end_time(record);
        settings.smoothing           = runs.smoothed ? scene.wave.smoothing : 0;
        settings.energy_growth_bound = scene.wave.energy_growth_bound;
        Time::LeapFrog leap_frog(system, settings);
        record.steps = leap_frog.n_steps();
        record.dt    = leap_frog.time_step();

        // The finest level's outputs, each called at every step.
        const auto observers = finest ? make_step_observers(d, runs, record)
                                      : std::vector<StepObserver>();

        double       reference = 0;
        IO::Progress progress("  " + runs.label + " level " +
                                std::to_string(record.level) + " steps",
                              record.steps);
        const auto   start     = Clock::now();
        const bool   symmetric = system.is_symmetric();
        record.drift           = 0;
        record.output_seconds  = 0;
        leap_frog.run(u,
                      v,
                      [&](const Time::EnergyRecord &r,
                          const Time::StateVector  &state,
                          const Time::StateVector &) {
                        progress.update(r.step);
                        const double e = symmetric ? r.invariant : r.total();
                        if (r.step == 0)
                          reference = e;
                        else if (reference > 0)
                          record.drift =
                            std::max(record.drift, std::abs(e / reference - 1));
                        if (!observers.empty())
                          {
                            const auto output_start = Clock::now();
                            for (const auto &observe : observers)
                              observe(r, state);
                            record.output_seconds +=
                              seconds_since(output_start);
                          }
                        return true;
                      });
        record.stepping_seconds = seconds_since(start) - record.output_seconds;
        return u;
      }



      template <int dim>
      void
      WaveRunner<dim>::read_inputs()
      {
        u0 = time_expression("Wave/Initial displacement",
                             scene.wave.initial_displacement);
        v0 =
          time_expression("Wave/Initial velocity", scene.wave.initial_velocity);
        if (!scene.wave.wave_exact.empty())
          exact = time_expression("Wave/Exact solution", scene.wave.wave_exact);
        if constexpr (dim == 1)
          {
            x_left  = context.mesh.coarse().get_vertices()[0][0];
            x_right = x_left;
            for (const auto &v : context.mesh.coarse().get_vertices())
              {
                x_left  = std::min(x_left, v[0]);
                x_right = std::max(x_right, v[0]);
              }
          }
      }



      template <int dim>
      void
      WaveRunner<dim>::check_time_step(const MethodRuns             &runs,
                                       const Time::CriticalTimeStep &critical,
                                       WaveRecord &record) const
      {
        record.dt_critical              = critical.dt;
        record.critical_step_iterations = critical.iterations;
        record.dt      = scene.wave.time_step > 0 ? scene.wave.time_step
                                                  : scene.wave.cfl * critical.dt;
        record.base_dt = record.dt;
        std::ostringstream step;
        step << std::setprecision(4) << "the time step " << record.dt
             << (scene.wave.time_step > 0 ? " (Wave/Time step)"
                                          : " (Wave/CFL times critical)")
             << " of " << runs.label << " on level " << record.level
             << " is above its critical step " << critical.dt
             << " (2/sqrt(lambda_max), lambda_max = " << critical.lambda_max
             << " after " << critical.iterations << " iterations)";
        AssertThrow(record.dt <= critical.dt || scene.wave.allow_unstable,
                    dealii::ExcMessage(
                      "Unstable time step: " + step.str() +
                      ". Use Wave/Time step <= " + std::to_string(critical.dt) +
                      " or Wave/CFL < 1; to watch the instability "
                      "grow, set Wave/Allow unstable = true."));
        if (record.dt > critical.dt)
          out << "warning: " << step.str()
              << "; running anyway (Wave/Allow unstable)\n";
      }



      template <int dim>
      Time::StateVector
      WaveRunner<dim>::run_level(MethodRuns        &runs,
                                 const unsigned int level,
                                 const bool         is_finest)
      {
        IO::Progress::message(runs.choice.name + ", level " +
                              std::to_string(level));
        auto d = std::make_unique<Discretization<dim>>(
          parallel_mesh(scene.mesh.parallel_mesh,
                        find_method(runs.choice.name),
                        scene.distributed_conditions()));
        WaveRecord record;
        record.level     = level;
        const auto start = Clock::now();
        d->build(scene, context.mesh, runs.choice, level);
        const auto &system = d->system();
        runs.label = system.name() + find_method(runs.choice.name).label_suffix;
        record.setup_seconds = seconds_since(start);
        record.dofs          = system.size();
        // A distributed mesh knows its own and its ghost cells only.
        for (const auto &cell : d->tria.active_cell_iterators())
          if (!cell->is_artificial())
            record.h = std::max(record.h, cell->diameter());
        record.h = dealii::Utilities::MPI::max(record.h, MPI_COMM_WORLD);
        if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
          record.mesh =
            Base::is_distributed(d->tria) ? "distributed" : "shared";

        const auto critical_start = Clock::now();
        const auto critical =
          Time::critical_time_step(system,
                                   0,
                                   scene.wave.critical_step_iterations);
        record.critical_seconds = seconds_since(critical_start);
        check_time_step(runs, critical, record);

        auto       state       = simulate(*d, runs, record, is_finest);
        const auto error_start = Clock::now();
        record.l2              = l2_error(*d, state, end_time(record));
        record.error_seconds   = seconds_since(error_start);
        out << "  " << runs.label << " level " << level << ": " << record.dofs
            << " DoFs, dt_crit " << std::setprecision(4) << record.dt_critical
            << ", dt " << record.dt << ", " << record.steps
            << " steps, L2 error " << record.l2 << ", energy drift "
            << record.drift << '\n';
        runs.levels.push_back(record);
        if (is_finest)
          finest_levels.push_back(std::move(d));
        return state;
      }



      template <int dim>
      void
      WaveRunner<dim>::temporal_study(MethodRuns              &runs,
                                      const Time::StateVector &finest_state)
      {
        // On the finest level: the same space with the step halved,
        // |u_dt - u_dt/2| in the energy's mass norm.
        const auto       &d        = *finest_levels.back();
        const auto       &system   = d.system();
        WaveRecord        record   = runs.levels.back();
        Time::StateVector previous = finest_state;
        runs.time_steps.push_back(record.dt);
        for (unsigned int k = 1; k <= scene.wave.time_refinements; ++k)
          {
            record.dt *= 0.5;
            const auto        next       = simulate(d, runs, record, false);
            Time::StateVector difference = previous;
            difference -= next;
            runs.time_steps.push_back(record.dt);
            runs.time_differences.push_back(
              std::sqrt(system.mass_product(difference, difference)));
            previous = next;
          }
        if (runs.time_differences.size() >= 2)
          runs.time_rate = Postprocess::fitted_rate(
            std::vector<double>(runs.time_steps.begin(),
                                runs.time_steps.end() - 1),
            runs.time_differences);
      }



      template <int dim>
      MethodRuns
      WaveRunner<dim>::run_method(const MethodChoice &choice)
      {
        MethodRuns runs;
        runs.choice   = choice;
        runs.smoothed = find_method(choice.name).smoothed;
        Time::StateVector finest_state;
        for (unsigned int level = 0; level < scene.mesh.refinements; ++level)
          {
            const bool is_finest = level + 1 == scene.mesh.refinements;
            auto       state     = run_level(runs, level, is_finest);
            if (is_finest)
              finest_state = std::move(state);
          }
        if (scene.mesh.refinements >= 2 && exact)
          {
            std::vector<double> h, e;
            for (const auto &r : runs.levels)
              {
                h.push_back(r.h);
                e.push_back(r.l2);
              }
            runs.rate_l2 = Postprocess::fitted_rate(h, e);
          }
        if (scene.wave.time_refinements > 0)
          temporal_study(runs, finest_state);
        return runs;
      }



      template <int dim>
      int
      WaveRunner<dim>::run()
      {
        read_inputs();
        out << "wave u_tt = c^2 lap u, c = " << scene.wave.wave_speed << ", ";
        if (scene.wave.n_steps > 0)
          out << scene.wave.n_steps << " steps";
        else
          out << "end time " << scene.wave.end_time;
        if (scene.wave.time_step > 0)
          out << ", time step " << scene.wave.time_step;
        else
          out << ", CFL " << scene.wave.cfl << " of the critical step";
        out << ", " << scene.wave.mass << " mass\n";

        for (const auto &choice : scene.method.methods)
          methods.push_back(run_method(choice));
        return finish();
      }



      template <int dim>
      int
      WaveRunner<dim>::finish()
      {
        const WaveStudyResults study{scene,
                                     dim,
                                     context.mesh.path().empty()
                                       ? scene.mesh.generator
                                       : context.mesh.path(),
                                     directory,
                                     methods,
                                     x_left,
                                     x_right};
        // The checks first (they print nothing), then the outputs the
        // scene names, summary.json last.
        const auto checks  = check_wave_expectations(study);
        const auto outputs = make_wave_postprocessors(study);
        for (const auto &output : outputs)
          output.execute(study, out);
        IO::write_file_atomically(directory + "/summary.json",
                                  wave_summary_json(study, checks));
        if (context.report)
          {
            context.report->checks = checks;
            for (const auto &m : methods)
              {
                MethodOutcome o;
                o.method  = m.label;
                o.dofs    = m.levels.back().dofs;
                o.l2      = m.levels.back().l2;
                o.rate_l2 = m.rate_l2;
                context.report->methods.push_back(o);
              }
          }
        const bool passed = print_expectations(checks, out);
        out << "\nwrote " << directory << "/summary.json"
            << files_written(outputs) << ", energy_<method>.csv"
            << (scene.output.vtu ? ", VTU/PVD per method" : "") << '\n';
        return passed ? 0 : 1;
      }



    } // namespace



    template <int dim>
    int
    run_wave_scene(const WaveSceneContext<dim> &context)
    {
      return WaveRunner<dim>(context).run();
    }

    template int
    run_wave_scene<1>(const WaveSceneContext<1> &);
    template int
    run_wave_scene<2>(const WaveSceneContext<2> &);
    template int
    run_wave_scene<3>(const WaveSceneContext<3> &);
  } // namespace App
} // namespace meshblend
