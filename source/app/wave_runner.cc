#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/app/expressions.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/app/wave_results.h>
#include <meshblend/app/wave_runner.h>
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
#include <iomanip>
#include <limits>
#include <sstream>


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


      /**
       * The fraction of the energy of the sine series of the interior
       * samples (u_0 = u_N = 0) in its upper third: zero for a smooth string,
       * large when neighbouring nodes oscillate against each other.
       */
      double
      high_frequency_fraction(const std::vector<double> &u)
      {
        const unsigned int N   = u.size() - 1;
        double             all = 0, upper = 0;
        for (unsigned int m = 1; m < N; ++m)
          {
            double c = 0;
            for (unsigned int k = 1; k < N; ++k)
              c += u[k] * std::sin(M_PI * m * k / N);
            all += c * c;
            if (3 * m > 2 * N)
              upper += c * c;
          }
        return all > 0 ? upper / all : 0;
      }

      double
      total_variation(const std::vector<double> &u)
      {
        double tv = 0;
        for (unsigned int k = 1; k < u.size(); ++k)
          tv += std::abs(u[k] - u[k - 1]);
        return tv;
      }

      /// A space and its semi-discrete wave, or the 1D collocation string.
      template <int dim>
      struct Discretization
      {
        /// Serial, or parallel::shared on several ranks (the Galerkin
        /// matrices are then distributed; collocation runs on every rank).
        std::unique_ptr<dealii::Triangulation<dim>> mesh =
          LinearAlgebra::make_triangulation<dim>();
        dealii::Triangulation<dim>                      &tria = *mesh;
        std::unique_ptr<Spaces::ApproximationSpace<dim>> space;
        std::unique_ptr<Physics::WaveProblem<dim>>       galerkin;
        Meshfree::ParticleCloud<1>                       cloud;
        std::unique_ptr<Meshfree::Kernel<1>>             kernel;
        std::unique_ptr<Physics::CollocationWave1D>      collocation;
        /// Linear elements on the same mesh, to write collocation VTU.
        std::unique_ptr<Spaces::FESpace<dim>> vertex_space;

        const Time::SemiDiscreteWave &
        system() const
        {
          if (galerkin)
            return *galerkin;
          return *collocation;
        }
      };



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
        void
        build(const MethodRuns    &runs,
              unsigned int         level,
              Discretization<dim> &d) const;
        void
        initial_state(const Discretization<dim> &d,
                      dealii::Vector<double>    &u,
                      dealii::Vector<double>    &v) const;
        /// u_h at N + 1 equidistant points of the (1D) domain.
        std::vector<double>
        sample(const Discretization<dim>    &d,
               const dealii::Vector<double> &u) const;
        double
        l2_error(const Discretization<dim>    &d,
                 const dealii::Vector<double> &u,
                 double                        time) const;
        void
        write_vtu(const Discretization<dim>    &d,
                  const dealii::Vector<double> &u,
                  double                        time,
                  const std::string            &filename) const;
        /// One leap-frog run; the finest level writes its energy history,
        /// VTU series and profiles.
        dealii::Vector<double>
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
      void
      WaveRunner<dim>::build(const MethodRuns    &runs,
                             const unsigned int   level,
                             Discretization<dim> &d) const
      {
        context.mesh.refine(level, d.tria);
        if (find_method(runs.choice.name).space == SpaceKind::collocation)
          {
            if constexpr (dim == 1)
              {
                std::vector<double> x;
                for (const auto &v : d.tria.get_vertices())
                  x.push_back(v[0]);
                std::sort(x.begin(), x.end());
                const unsigned int n = x.size();
                const double       dilation =
                  scene.method.dilation > 0 ? scene.method.dilation : 3.5;
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const double left  = i > 0 ? x[i] - x[i - 1] : 0;
                    const double right = i + 1 < n ? x[i + 1] - x[i] : 0;
                    d.cloud.add(dealii::Point<1>(x[i]),
                                dilation * std::max(left, right),
                                0.5 * (left + right));
                  }
                d.kernel = std::make_unique<Meshfree::Kernel<1>>(
                  Meshfree::kernel_type_from_string(scene.method.kernel),
                  Meshfree::support_shape_from_string(
                    scene.method.support_shape));
                // Boundary id 0 is the left end, 1 the right (deal.II's
                // colorized interval and the gmsh interval alike).
                d.collocation = std::make_unique<Physics::CollocationWave1D>(
                  d.cloud,
                  *d.kernel,
                  runs.choice.degree,
                  scene.wave.wave_speed,
                  scene.diffusion.dirichlet_ids.count(0) > 0,
                  scene.diffusion.dirichlet_ids.count(1) > 0);
                d.vertex_space =
                  std::make_unique<Spaces::FESpace<dim>>(d.tria, 1);
              }
            return;
          }
        d.space = make_space(scene, runs.choice, d.tria, essential_ids(scene));
        LinearAlgebra::partition_by_cost(d.tria, *d.space);
        Physics::WaveData<dim>                   data;
        dealii::Functions::ConstantFunction<dim> speed(scene.wave.wave_speed);
        data.speed = &speed;
        data.fixed_ids.insert(scene.diffusion.dirichlet_ids.begin(),
                              scene.diffusion.dirichlet_ids.end());
        Physics::WaveSettings settings;
        settings.mass = Physics::mass_matrix_from_string(scene.wave.mass);
        settings.quadrature_points = scene.method.quadrature_points;
        d.galerkin = std::make_unique<Physics::WaveProblem<dim>>(d.tria,
                                                                 *d.space,
                                                                 data,
                                                                 settings);
      }



      template <int dim>
      void
      WaveRunner<dim>::initial_state(const Discretization<dim> &d,
                                     dealii::Vector<double>    &u,
                                     dealii::Vector<double>    &v) const
      {
        if (d.galerkin)
          {
            d.galerkin->project(*u0, u);
            d.galerkin->project(*v0, v);
            return;
          }
        if constexpr (dim == 1)
          {
            d.collocation->interpolate(*u0, u);
            d.collocation->interpolate(*v0, v);
          }
      }



      template <int dim>
      std::vector<double>
      WaveRunner<dim>::sample(const Discretization<dim>    &d,
                              const dealii::Vector<double> &u) const
      {
        const unsigned int  N = d.tria.n_active_cells();
        std::vector<double> values(N + 1);
        if constexpr (dim == 1)
          {
            std::vector<dealii::Point<dim>> points(N + 1);
            for (unsigned int k = 0; k <= N; ++k)
              points[k][0] = x_left + (x_right - x_left) * k / N;
            if (d.collocation)
              for (unsigned int k = 0; k <= N; ++k)
                values[k] = d.collocation->value(u, points[k][0]);
            else
              {
                const auto pv =
                  Postprocess::evaluate_at_points(d.tria, *d.space, u, points);
                for (unsigned int k = 0; k <= N; ++k)
                  values[k] = pv[k].value;
              }
          }
        return values;
      }



      template <int dim>
      double
      WaveRunner<dim>::l2_error(const Discretization<dim>    &d,
                                const dealii::Vector<double> &u,
                                const double                  time) const
      {
        if (!exact)
          return nan;
        exact->set_time(time);
        if (d.galerkin)
          return d.galerkin->l2_error(u, *exact);
        double sum = 0;
        if constexpr (dim == 1)
          {
            const dealii::QGauss<1> gauss(4);
            for (const auto &cell : d.tria.active_cell_iterators())
              {
                const double a = cell->vertex(0)[0], b = cell->vertex(1)[0];
                for (unsigned int q = 0; q < gauss.size(); ++q)
                  {
                    const double x = a + (b - a) * gauss.point(q)[0];
                    const double e = d.collocation->value(u, x) -
                                     exact->value(dealii::Point<dim>(x));
                    sum += e * e * gauss.weight(q) * (b - a);
                  }
              }
          }
        return std::sqrt(sum);
      }



      template <int dim>
      void
      WaveRunner<dim>::write_vtu(const Discretization<dim>    &d,
                                 const dealii::Vector<double> &u,
                                 const double                  time,
                                 const std::string            &filename) const
      {
        if (exact)
          exact->set_time(time);
        if (d.galerkin)
          {
            Postprocess::write_vtu(d.tria,
                                   *d.space,
                                   u,
                                   exact.get(),
                                   filename,
                                   scene.output.subdivisions);
            return;
          }
        if constexpr (dim == 1)
          {
            // The collocated u_h at the vertices, drawn by linear elements.
            dealii::Vector<double> nodal(d.vertex_space->n_dofs());
            for (const auto &cell :
                 d.vertex_space->get_dof_handler().active_cell_iterators())
              for (unsigned int v = 0; v < 2; ++v)
                nodal[cell->vertex_dof_index(v, 0)] =
                  d.collocation->value(u, cell->vertex(v)[0]);
            Postprocess::write_vtu(
              d.tria, *d.vertex_space, nodal, exact.get(), filename, 1);
          }
      }



      template <int dim>
      dealii::Vector<double>
      WaveRunner<dim>::simulate(const Discretization<dim> &d,
                                MethodRuns                &runs,
                                WaveRecord                &record,
                                const bool                 finest)
      {
        const auto            &system = d.system();
        dealii::Vector<double> u(system.size()), v(system.size());
        initial_state(d, u, v);

        Time::LeapFrogSettings settings;
        settings.time_step           = record.dt;
        settings.end_time            = end_time(record);
        settings.smoothing           = runs.smoothed ? scene.wave.smoothing : 0;
        settings.energy_growth_bound = scene.wave.energy_growth_bound;
        Time::LeapFrog leap_frog(system, settings);
        record.steps = leap_frog.n_steps();
        record.dt    = leap_frog.time_step();

        // The energy history is streamed, so that a run stopped for
        // instability keeps every row up to the stop.
        std::ofstream energy;
        if (finest && IO::is_output_rank())
          {
            energy.open(directory + "/energy_" + runs.label + ".csv");
            AssertThrow(energy,
                        dealii::ExcMessage("Cannot write " + directory +
                                           "/energy_" + runs.label + ".csv."));
            energy << "step,time,kinetic,strain,total,invariant\n"
                   << std::setprecision(12);
          }
        std::vector<std::pair<double, std::string>> pvd;
        const auto write_frame = [&](const unsigned int            step,
                                     const double                  time,
                                     const dealii::Vector<double> &state) {
          std::ostringstream name;
          name << runs.label << "-" << std::setw(6) << std::setfill('0')
               << step;
          write_vtu(d, state, time, directory + "/" + name.str() + ".vtu");
          pvd.emplace_back(time,
                           Postprocess::vtu_file_name(d.tria, name.str()));
          std::ostringstream record;
          dealii::DataOutBase::write_pvd_record(record, pvd);
          IO::write_file_atomically(directory + "/" + runs.label + ".pvd",
                                    record.str());
        };

        std::vector<double> profile_times;
        if (finest && dim == 1)
          profile_times = scene.wave.profile_times;
        std::sort(profile_times.begin(), profile_times.end());
        unsigned int next_profile = 0;
        if (finest)
          runs.profiles.clear();

        double       reference = 0;
        IO::Progress progress("  " + runs.label + " level " +
                                std::to_string(record.level) + " steps",
                              record.steps);
        const auto   start     = Clock::now();
        const bool   symmetric = system.is_symmetric();
        record.drift           = 0;
        leap_frog.run(
          u,
          v,
          [&](const Time::EnergyRecord     &r,
              const dealii::Vector<double> &state,
              const dealii::Vector<double> &) {
            progress.update(r.step);
            const double e = symmetric ? r.invariant : r.total();
            if (r.step == 0)
              reference = e;
            else if (reference > 0)
              record.drift =
                std::max(record.drift, std::abs(e / reference - 1));
            const bool last = r.step == record.steps;
            if (finest && (r.step % scene.wave.energy_every == 0 || last))
              energy << r.step << ',' << r.time << ',' << r.kinetic << ','
                     << r.strain << ',' << r.total() << ',' << r.invariant
                     << '\n';
            if (finest && scene.output.vtu &&
                (r.step == 0 || last ||
                 (scene.wave.output_every > 0 &&
                  r.step % scene.wave.output_every == 0)))
              write_frame(r.step, r.time, state);
            while (next_profile < profile_times.size() &&
                   r.time >= profile_times[next_profile] - 0.5 * record.dt)
              {
                Profile p;
                p.time            = r.time;
                p.values          = sample(d, state);
                p.high_frequency  = high_frequency_fraction(p.values);
                p.total_variation = total_variation(p.values);
                runs.profiles.push_back(p);
                ++next_profile;
              }
            return true;
          });
        record.stepping_seconds = seconds_since(start);
        return u;
      }



      template <int dim>
      int
      WaveRunner<dim>::run()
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
          {
            MethodRuns runs;
            runs.choice   = choice;
            runs.smoothed = find_method(choice.name).smoothed;
            dealii::Vector<double> finest_state;
            Discretization<dim>    finest;
            for (unsigned int level = 0; level < scene.mesh.refinements;
                 ++level)
              {
                const bool is_finest = level + 1 == scene.mesh.refinements;
                IO::Progress::message(choice.name + ", level " +
                                      std::to_string(level));
                auto       d = std::make_unique<Discretization<dim>>();
                WaveRecord record;
                record.level     = level;
                const auto start = Clock::now();
                build(runs, level, *d);
                const auto &system = d->system();
                runs.label =
                  system.name() + find_method(choice.name).label_suffix;
                record.setup_seconds = seconds_since(start);
                record.dofs          = system.size();
                for (const auto &cell : d->tria.active_cell_iterators())
                  record.h = std::max(record.h, cell->diameter());

                const auto critical_start = Clock::now();
                const auto critical =
                  Time::critical_time_step(system,
                                           1e-6,
                                           scene.wave.power_iterations);
                record.critical_seconds = seconds_since(critical_start);
                record.dt_critical      = critical.dt;
                record.power_iterations = critical.iterations;
                record.dt               = scene.wave.time_step > 0
                                            ? scene.wave.time_step
                                            : scene.wave.cfl * critical.dt;
                record.base_dt          = record.dt;
                std::ostringstream step;
                step << std::setprecision(4) << "the time step " << record.dt
                     << (scene.wave.time_step > 0
                           ? " (Wave/Time step)"
                           : " (Wave/CFL times critical)")
                     << " of " << runs.label << " on level " << level
                     << " is above its critical step " << critical.dt
                     << " (2/sqrt(lambda_max), lambda_max = "
                     << critical.lambda_max << " after " << critical.iterations
                     << " power iterations)";
                AssertThrow(
                  record.dt <= critical.dt || scene.wave.allow_unstable,
                  dealii::ExcMessage(
                    "Unstable time step: " + step.str() +
                    ". Use Wave/Time step <= " + std::to_string(critical.dt) +
                    " or Wave/CFL < 1; to watch the instability "
                    "grow, set Wave/Allow unstable = true."));
                if (record.dt > critical.dt)
                  out << "warning: " << step.str()
                      << "; running anyway (Wave/Allow unstable)\n";

                const auto state = simulate(*d, runs, record, is_finest);
                record.l2        = l2_error(*d, state, end_time(record));
                out << "  " << runs.label << " level " << level << ": "
                    << record.dofs << " DoFs, dt_crit " << std::setprecision(4)
                    << record.dt_critical << ", dt " << record.dt << ", "
                    << record.steps << " steps, L2 error " << record.l2
                    << ", energy drift " << record.drift << '\n';
                runs.levels.push_back(record);
                if (is_finest)
                  {
                    finest_state = state;
                    finest_levels.push_back(std::move(d));
                  }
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

            // Temporal convergence on the finest level: the same space with
            // the step halved, |u_dt - u_dt/2| in the energy's mass norm.
            if (scene.wave.time_refinements > 0)
              {
                const auto            &d        = *finest_levels.back();
                const auto            &system   = d.system();
                WaveRecord             record   = runs.levels.back();
                dealii::Vector<double> previous = finest_state;
                runs.time_steps.push_back(record.dt);
                for (unsigned int k = 1; k <= scene.wave.time_refinements; ++k)
                  {
                    record.dt *= 0.5;
                    const auto next = simulate(d, runs, record, false);
                    dealii::Vector<double> difference = previous;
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
            methods.push_back(std::move(runs));
          }

        const WaveStudyResults study{
          scene, dim, directory, methods, x_left, x_right};
        print_wave_tables(study, out);
        const auto checks = check_wave_expectations(study);
        write_wave_tables(study);
        if (dim == 1 && !scene.wave.profile_times.empty())
          write_profile_plot(study, out);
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
        bool passed = true;
        if (!checks.empty())
          out << "\nexpectations\n";
        for (const auto &[what, ok] : checks)
          {
            out << (ok ? "PASS " : "FAIL ") << what << '\n';
            passed = passed && ok;
          }
        out << "\nwrote " << directory
            << "/summary.json, convergence.csv, energy_<method>.csv"
            << (scene.wave.time_refinements > 0 ? ", time_convergence.csv" : "")
            << (scene.wave.profile_times.empty() || dim != 1
                  ? ""
                  : ", profiles.csv, oscillation.csv, profiles.png")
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
