#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <meshblend/app/wave_runner.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/io/progress.h>
#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/parallel/partition_by_cost.h>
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

#ifndef MESHBLEND_GNUPLOT
#  define MESHBLEND_GNUPLOT ""
#endif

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

      using IO::json_number;
      using IO::json_string;

      /// One method on one level.
      struct WaveRecord
      {
        unsigned int  level = 0;
        unsigned long dofs  = 0;
        double        h = 0, dt_critical = 0, dt = 0;
        /// The level's own step (before halvings in the temporal study).
        double       base_dt          = 0;
        unsigned int power_iterations = 0, steps = 0;
        double       l2 = nan, drift = 0;
        double setup_seconds = 0, critical_seconds = 0, stepping_seconds = 0;
      };

      /// A sampled string at one time (1D).
      struct Profile
      {
        double              time = 0;
        std::vector<double> values;
        double              high_frequency = nan, total_variation = nan;
      };

      struct MethodRuns
      {
        MethodChoice            choice;
        std::string             label;
        bool                    smoothed = false;
        std::vector<WaveRecord> levels;
        double                  rate_l2 = nan;
        /// Temporal convergence on the finest level: dt and |u_dt - u_dt/2|.
        std::vector<double>  time_steps, time_differences;
        double               time_rate = nan;
        std::vector<Profile> profiles;
      };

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
          Parallel::make_triangulation<dim>();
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
          return scene.n_steps > 0 ? scene.n_steps * record.base_dt
                                   : scene.end_time;
        }
        void
        print_tables() const;
        void
        write_tables() const;
        void
        write_profile_plot() const;
        std::vector<std::pair<std::string, bool>>
        check_expectations() const;
        std::string
        summary_json(
          const std::vector<std::pair<std::string, bool>> &checks) const;

        const WaveSceneContext<dim>                 &context;
        const Scene                                 &scene;
        std::ostream                                &out;
        const std::string                            directory;
        std::unique_ptr<dealii::FunctionParser<dim>> u0, v0, exact;
        std::vector<MethodRuns>                      methods;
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
        context.refine(level, d.tria);
        const std::string name = runs.choice.name;
        if (name.rfind("collocation", 0) == 0)
          {
            if constexpr (dim == 1)
              {
                std::vector<double> x;
                for (const auto &v : d.tria.get_vertices())
                  x.push_back(v[0]);
                std::sort(x.begin(), x.end());
                const unsigned int n = x.size();
                const double       dilation =
                  scene.dilation > 0 ? scene.dilation : 3.5;
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const double left  = i > 0 ? x[i] - x[i - 1] : 0;
                    const double right = i + 1 < n ? x[i + 1] - x[i] : 0;
                    d.cloud.add(dealii::Point<1>(x[i]),
                                dilation * std::max(left, right),
                                0.5 * (left + right));
                  }
                d.kernel = std::make_unique<Meshfree::Kernel<1>>(
                  Meshfree::kernel_type_from_string(scene.kernel),
                  Meshfree::support_shape_from_string(scene.support_shape));
                // Boundary id 0 is the left end, 1 the right (deal.II's
                // colorized interval and the gmsh interval alike).
                d.collocation = std::make_unique<Physics::CollocationWave1D>(
                  d.cloud,
                  *d.kernel,
                  runs.choice.degree,
                  scene.wave_speed,
                  scene.dirichlet_ids.count(0) > 0,
                  scene.dirichlet_ids.count(1) > 0);
                d.vertex_space =
                  std::make_unique<Spaces::FESpace<dim>>(d.tria, 1);
              }
            return;
          }
        MethodChoice choice = runs.choice;
        if (runs.smoothed)
          choice.name = choice.name.substr(0, choice.name.size() - 9);
        d.space = context.make_space(choice, d.tria);
        Parallel::partition_by_cost(d.tria, *d.space);
        Physics::WaveData<dim>                   data;
        dealii::Functions::ConstantFunction<dim> speed(scene.wave_speed);
        data.speed = &speed;
        data.fixed_ids.insert(scene.dirichlet_ids.begin(),
                              scene.dirichlet_ids.end());
        Physics::WaveSettings settings;
        settings.mass = Physics::mass_matrix_from_string(scene.mass);
        settings.quadrature_points = scene.quadrature_points;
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
            Postprocess::write_vtu(
              d.tria, *d.space, u, exact.get(), filename, scene.subdivisions);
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
        settings.smoothing           = runs.smoothed ? scene.smoothing : 0;
        settings.energy_growth_bound = scene.energy_growth_bound;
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
          profile_times = scene.profile_times;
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
            if (finest && (r.step % scene.energy_every == 0 || last))
              energy << r.step << ',' << r.time << ',' << r.kinetic << ','
                     << r.strain << ',' << r.total() << ',' << r.invariant
                     << '\n';
            if (finest && scene.vtu &&
                (r.step == 0 || last ||
                 (scene.output_every > 0 && r.step % scene.output_every == 0)))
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
        u0 = context.time_expression("Wave/Initial displacement",
                                     scene.initial_displacement);
        v0 = context.time_expression("Wave/Initial velocity",
                                     scene.initial_velocity);
        if (!scene.wave_exact.empty())
          exact =
            context.time_expression("Wave/Exact solution", scene.wave_exact);
        if constexpr (dim == 1)
          {
            x_left  = context.coarse.get_vertices()[0][0];
            x_right = x_left;
            for (const auto &v : context.coarse.get_vertices())
              {
                x_left  = std::min(x_left, v[0]);
                x_right = std::max(x_right, v[0]);
              }
          }
        out << "wave u_tt = c^2 lap u, c = " << scene.wave_speed << ", ";
        if (scene.n_steps > 0)
          out << scene.n_steps << " steps";
        else
          out << "end time " << scene.end_time;
        if (scene.time_step > 0)
          out << ", time step " << scene.time_step;
        else
          out << ", CFL " << scene.cfl << " of the critical step";
        out << ", " << scene.mass << " mass\n";

        for (const auto &choice : scene.methods)
          {
            MethodRuns runs;
            runs.choice              = choice;
            const std::string suffix = "-smoothed";
            runs.smoothed =
              choice.name.size() > suffix.size() &&
              choice.name.compare(choice.name.size() - suffix.size(),
                                  suffix.size(),
                                  suffix) == 0;
            dealii::Vector<double> finest_state;
            Discretization<dim>    finest;
            for (unsigned int level = 0; level < scene.refinements; ++level)
              {
                const bool is_finest = level + 1 == scene.refinements;
                IO::Progress::message(choice.name + ", level " +
                                      std::to_string(level));
                auto       d = std::make_unique<Discretization<dim>>();
                WaveRecord record;
                record.level     = level;
                const auto start = Clock::now();
                build(runs, level, *d);
                const auto &system = d->system();
                runs.label = system.name() + (runs.smoothed ? "-smoothed" : "");
                record.setup_seconds = seconds_since(start);
                record.dofs          = system.size();
                for (const auto &cell : d->tria.active_cell_iterators())
                  record.h = std::max(record.h, cell->diameter());

                const auto critical_start = Clock::now();
                const auto critical =
                  Time::critical_time_step(system,
                                           1e-6,
                                           scene.power_iterations);
                record.critical_seconds = seconds_since(critical_start);
                record.dt_critical      = critical.dt;
                record.power_iterations = critical.iterations;
                record.dt               = scene.time_step > 0 ? scene.time_step
                                                              : scene.cfl * critical.dt;
                record.base_dt          = record.dt;
                std::ostringstream step;
                step << std::setprecision(4) << "the time step " << record.dt
                     << (scene.time_step > 0 ? " (Wave/Time step)"
                                             : " (Wave/CFL times critical)")
                     << " of " << runs.label << " on level " << level
                     << " is above its critical step " << critical.dt
                     << " (2/sqrt(lambda_max), lambda_max = "
                     << critical.lambda_max << " after " << critical.iterations
                     << " power iterations)";
                AssertThrow(record.dt <= critical.dt || scene.allow_unstable,
                            dealii::ExcMessage(
                              "Unstable time step: " + step.str() +
                              ". Use Wave/Time step <= " +
                              std::to_string(critical.dt) +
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
            if (scene.refinements >= 2 && exact)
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
            if (scene.time_refinements > 0)
              {
                const auto            &d        = *finest_levels.back();
                const auto            &system   = d.system();
                WaveRecord             record   = runs.levels.back();
                dealii::Vector<double> previous = finest_state;
                runs.time_steps.push_back(record.dt);
                for (unsigned int k = 1; k <= scene.time_refinements; ++k)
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

        print_tables();
        const auto checks = check_expectations();
        write_tables();
        if (dim == 1 && !scene.profile_times.empty())
          write_profile_plot();
        IO::write_file_atomically(directory + "/summary.json",
                                  summary_json(checks));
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
            << (scene.time_refinements > 0 ? ", time_convergence.csv" : "")
            << (scene.profile_times.empty() || dim != 1
                  ? ""
                  : ", profiles.csv, oscillation.csv, profiles.png")
            << (scene.vtu ? ", VTU/PVD per method" : "") << '\n';
        return passed ? 0 : 1;
      }



      template <int dim>
      void
      WaveRunner<dim>::print_tables() const
      {
        out << '\n'
            << std::left << std::setw(28) << "method" << std::right
            << std::setw(6) << "level" << std::setw(9) << "DoFs"
            << std::setw(12) << "dt_crit" << std::setw(12) << "dt"
            << std::setw(8) << "steps" << std::setw(12) << "L2 error"
            << std::setw(7) << "rate" << std::setw(12) << "drift"
            << std::setw(10) << "time [s]" << '\n';
        for (const auto &m : methods)
          for (unsigned int l = 0; l < m.levels.size(); ++l)
            {
              const auto &r = m.levels[l];
              out << std::left << std::setw(28) << m.label << std::right
                  << std::setw(6) << r.level << std::setw(9) << r.dofs
                  << std::setprecision(3) << std::scientific << std::setw(12)
                  << r.dt_critical << std::setw(12) << r.dt << std::setw(8)
                  << r.steps << std::setw(12) << r.l2 << std::fixed
                  << std::setprecision(2) << std::setw(7)
                  << (l > 0 && std::isfinite(r.l2)
                        ? std::log(m.levels[l - 1].l2 / r.l2) /
                            std::log(m.levels[l - 1].h / r.h)
                        : nan)
                  << std::scientific << std::setprecision(2) << std::setw(12)
                  << r.drift << std::fixed << std::setw(10)
                  << r.setup_seconds + r.critical_seconds + r.stepping_seconds
                  << std::defaultfloat << '\n';
            }
        for (const auto &m : methods)
          if (std::isfinite(m.rate_l2))
            out << m.label << ": fitted L2 rate (finest three levels) "
                << std::setprecision(3) << m.rate_l2 << '\n';
        for (const auto &m : methods)
          if (!m.time_differences.empty())
            {
              out << m.label << ": |u_dt - u_dt/2| on the finest level:";
              for (const double e : m.time_differences)
                out << ' ' << std::setprecision(3) << e;
              out << ", fitted temporal rate " << m.time_rate << '\n';
            }
        bool header = false;
        for (const auto &m : methods)
          for (const auto &p : m.profiles)
            {
              if (!header)
                out << "\nnode-to-node oscillation (finest level)\n"
                    << std::left << std::setw(28) << "method" << std::right
                    << std::setw(12) << "time" << std::setw(16)
                    << "upper-third E" << std::setw(14) << "total var.\n";
              header = true;
              out << std::left << std::setw(28) << m.label << std::right
                  << std::setprecision(4) << std::setw(12) << p.time
                  << std::setw(16) << p.high_frequency << std::setw(14)
                  << p.total_variation << '\n';
            }
      }



      template <int dim>
      void
      WaveRunner<dim>::write_tables() const
      {
        std::ostringstream csv;
        csv << "method,level,dofs,h,dt_critical,power_iterations,dt,steps,"
               "l2,energy_drift,setup_seconds,critical_seconds,"
               "stepping_seconds\n"
            << std::setprecision(10);
        for (const auto &m : methods)
          for (const auto &r : m.levels)
            csv << m.label << ',' << r.level << ',' << r.dofs << ',' << r.h
                << ',' << r.dt_critical << ',' << r.power_iterations << ','
                << r.dt << ',' << r.steps << ',' << r.l2 << ',' << r.drift
                << ',' << r.setup_seconds << ',' << r.critical_seconds << ','
                << r.stepping_seconds << '\n';
        IO::write_file_atomically(directory + "/convergence.csv", csv.str());

        if (scene.time_refinements > 0)
          {
            std::ostringstream t;
            t << "method,dt,difference_to_half_step\n" << std::setprecision(10);
            for (const auto &m : methods)
              for (unsigned int k = 0; k < m.time_differences.size(); ++k)
                t << m.label << ',' << m.time_steps[k] << ','
                  << m.time_differences[k] << '\n';
            IO::write_file_atomically(directory + "/time_convergence.csv",
                                      t.str());
          }
        if (dim == 1 && !scene.profile_times.empty())
          {
            std::ostringstream o;
            o << "method,time,upper_third_energy_fraction,total_variation\n"
              << std::setprecision(8);
            for (const auto &m : methods)
              for (const auto &p : m.profiles)
                o << m.label << ',' << p.time << ',' << p.high_frequency << ','
                  << p.total_variation << '\n';
            IO::write_file_atomically(directory + "/oscillation.csv", o.str());

            // One column per method and time, one row per sample point; the
            // finest levels may differ in N between methods.
            std::ostringstream p;
            p << "# method time: x u_h (blocks of gnuplot's index)\n"
              << std::setprecision(10);
            for (const auto &m : methods)
              for (const auto &profile : m.profiles)
                {
                  p << "# " << m.label << " t=" << profile.time << '\n';
                  const unsigned int N = profile.values.size() - 1;
                  for (unsigned int k = 0; k <= N; ++k)
                    p << x_left + (x_right - x_left) * k / N << ' '
                      << profile.values[k] << '\n';
                  p << "\n\n";
                }
            IO::write_file_atomically(directory + "/profiles.dat", p.str());
            std::ostringstream c;
            c << "method,time,x,u\n" << std::setprecision(10);
            for (const auto &m : methods)
              for (const auto &profile : m.profiles)
                {
                  const unsigned int N = profile.values.size() - 1;
                  for (unsigned int k = 0; k <= N; ++k)
                    c << m.label << ',' << profile.time << ','
                      << x_left + (x_right - x_left) * k / N << ','
                      << profile.values[k] << '\n';
                }
            IO::write_file_atomically(directory + "/profiles.csv", c.str());
          }
      }



      template <int dim>
      void
      WaveRunner<dim>::write_profile_plot() const
      {
        const std::string gnuplot = MESHBLEND_GNUPLOT;
        if (gnuplot.empty())
          {
            out << "(gnuplot not found at configure time: profiles.png not "
                   "drawn; profiles.dat has the data)\n";
            return;
          }
        const unsigned int n_times = scene.profile_times.size();
        std::ostringstream script;
        script << "set terminal png size " << 450 * n_times << ",420\n"
               << "set output 'profiles.png.tmp'\n"
               << "set multiplot layout 1," << n_times << " title '"
               << scene.title << "'\n"
               << "set grid\nset key bottom left font ',8'\nset xlabel 'x'\n"
               << "set ylabel 'u'\n";
        for (unsigned int t = 0; t < n_times; ++t)
          {
            script << "set title 't = " << scene.profile_times[t] << "'\nplot ";
            unsigned int block = 0;
            bool         first = true;
            for (const auto &m : methods)
              for (unsigned int k = 0; k < m.profiles.size(); ++k, ++block)
                if (k == t)
                  {
                    script << (first ? "" : ", ") << "'profiles.dat' index "
                           << block << " using 1:2 with lines lw 2 title '"
                           << m.label << "'";
                    first = false;
                  }
            script << (first ? "0 notitle" : "") << '\n';
          }
        script << "unset multiplot\n";
        IO::run_gnuplot(gnuplot, directory, "profiles", script.str());
      }



      template <int dim>
      std::vector<std::pair<std::string, bool>>
      WaveRunner<dim>::check_expectations() const
      {
        std::vector<std::pair<std::string, bool>> checks;
        const auto                                number = [](const double x) {
          std::ostringstream s;
          s << std::setprecision(4) << x;
          return s.str();
        };
        for (const auto &m : methods)
          {
            const auto &finest = m.levels.back();
            if (scene.min_l2_rate >= 0)
              checks.emplace_back(m.label + ": fitted L2 rate " +
                                    number(m.rate_l2) +
                                    " >= " + number(scene.min_l2_rate),
                                  m.rate_l2 >= scene.min_l2_rate);
            if (scene.expected_l2_rate >= 0)
              checks.emplace_back(m.label + ": fitted L2 rate " +
                                    number(m.rate_l2) + " = " +
                                    number(scene.expected_l2_rate) + " +- " +
                                    number(scene.rate_tolerance),
                                  std::abs(m.rate_l2 -
                                           scene.expected_l2_rate) <=
                                    scene.rate_tolerance);
            if (scene.max_l2_error >= 0)
              checks.emplace_back(m.label + ": L2 error at the end time " +
                                    number(finest.l2) +
                                    " <= " + number(scene.max_l2_error),
                                  finest.l2 <= scene.max_l2_error);
            if (scene.expected_time_rate >= 0)
              checks.emplace_back(m.label + ": fitted temporal rate " +
                                    number(m.time_rate) + " = " +
                                    number(scene.expected_time_rate) + " +- " +
                                    number(scene.rate_tolerance),
                                  std::abs(m.time_rate -
                                           scene.expected_time_rate) <=
                                    scene.rate_tolerance);
            if (scene.min_time_rate >= 0)
              checks.emplace_back(m.label + ": fitted temporal rate " +
                                    number(m.time_rate) +
                                    " >= " + number(scene.min_time_rate),
                                  m.time_rate >= scene.min_time_rate);
            if (scene.max_energy_drift >= 0)
              {
                double drift = 0;
                for (const auto &r : m.levels)
                  drift = std::max(drift, r.drift);
                checks.emplace_back(m.label + ": energy drift " +
                                      number(drift) +
                                      " <= " + number(scene.max_energy_drift),
                                    drift <= scene.max_energy_drift);
              }
          }
        if (scene.smoothing_reduces_oscillation)
          for (const auto &m : methods)
            if (m.smoothed)
              for (const auto &twin : methods)
                if (!twin.smoothed &&
                    twin.choice.name + "-smoothed" == m.choice.name &&
                    twin.choice.degree == m.choice.degree &&
                    !m.profiles.empty() && !twin.profiles.empty())
                  {
                    const double a = m.profiles.back().high_frequency,
                                 b = twin.profiles.back().high_frequency;
                    checks.emplace_back(m.label +
                                          ": upper-third energy fraction " +
                                          number(a) + " < " + number(b) +
                                          " of " + twin.label,
                                        a < b);
                  }
        return checks;
      }



      template <int dim>
      std::string
      WaveRunner<dim>::summary_json(
        const std::vector<std::pair<std::string, bool>> &checks) const
      {
        std::ostringstream j;
        j << "{\n  \"title\": " << json_string(scene.title) << ",\n"
          << "  \"equation\": \"wave\",\n  \"dimension\": " << dim << ",\n"
          << "  \"wave_speed\": " << json_number(scene.wave_speed) << ",\n"
          << "  \"end_time\": " << json_number(scene.end_time) << ",\n"
          << "  \"mass\": " << json_string(scene.mass)
          << ",\n  \"methods\": [\n";
        for (unsigned int i = 0; i < methods.size(); ++i)
          {
            const auto &m = methods[i];
            j << "    {\"method\": " << json_string(m.label)
              << ", \"smoothing\": "
              << json_number(m.smoothed ? scene.smoothing : 0)
              << ", \"rate_l2\": " << json_number(m.rate_l2)
              << ", \"time_rate\": " << json_number(m.time_rate)
              << ",\n     \"levels\": [\n";
            for (unsigned int l = 0; l < m.levels.size(); ++l)
              {
                const auto &r = m.levels[l];
                j << "       {\"level\": " << r.level
                  << ", \"dofs\": " << r.dofs << ", \"h\": " << json_number(r.h)
                  << ", \"dt_critical\": " << json_number(r.dt_critical)
                  << ", \"power_iterations\": " << r.power_iterations
                  << ", \"dt\": " << json_number(r.dt)
                  << ", \"steps\": " << r.steps
                  << ", \"l2\": " << json_number(r.l2)
                  << ", \"energy_drift\": " << json_number(r.drift)
                  << ", \"seconds\": {\"setup\": "
                  << json_number(r.setup_seconds)
                  << ", \"critical step\": " << json_number(r.critical_seconds)
                  << ", \"stepping\": " << json_number(r.stepping_seconds)
                  << "}}" << (l + 1 < m.levels.size() ? "," : "") << '\n';
              }
            j << "     ],\n     \"oscillation\": [";
            for (unsigned int k = 0; k < m.profiles.size(); ++k)
              j << (k ? ", " : "")
                << "{\"time\": " << json_number(m.profiles[k].time)
                << ", \"upper_third_energy\": "
                << json_number(m.profiles[k].high_frequency)
                << ", \"total_variation\": "
                << json_number(m.profiles[k].total_variation) << "}";
            j << "]}" << (i + 1 < methods.size() ? "," : "") << '\n';
          }
        j << "  ],\n  \"expectations\": [\n";
        for (unsigned int i = 0; i < checks.size(); ++i)
          j << "    {\"check\": " << json_string(checks[i].first)
            << ", \"passed\": " << (checks[i].second ? "true" : "false") << "}"
            << (i + 1 < checks.size() ? "," : "") << '\n';
        j << "  ]\n}\n";
        return j.str();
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
