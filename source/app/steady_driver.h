#ifndef meshblend_source_app_steady_driver_h
#define meshblend_source_app_steady_driver_h

// The steady driver's class, shared by the files that define its members
// (scene_runner.cc: inputs and the level loop; scene_level_output.cc:
// probes and VTU). Private to source/app.

#include <deal.II/base/function.h>

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/app/steady_equation.h>
#include <meshblend/app/study_results.h>
#include <meshblend/physics/steady_problem.h>
#include <meshblend/spaces/approximation_space.h>

#include <functional>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      /// The space and problem of one level, kept for its outputs.
      template <int dim>
      struct LevelSolution
      {
        std::unique_ptr<Spaces::ApproximationSpace<dim>> space;
        std::unique_ptr<Physics::SteadyProblem<dim>>     problem;

        const dealii::TrilinosWrappers::MPI::Vector &
        solution() const
        {
          return problem->solution();
        }
      };

      /**
       * An output of every solved level (VTU, probes), built only when the
       * scene names it: write() after each level, finish() (if set) after
       * the last level of a method.
       */
      template <int dim>
      struct LevelOutput
      {
        std::string name;
        std::function<void(MethodRecord &,
                           LevelRecord &,
                           const dealii::Triangulation<dim> &,
                           const Spaces::ApproximationSpace<dim> &,
                           const dealii::TrilinosWrappers::MPI::Vector &)>
          write;
        std::function<void(const MethodRecord &,
                           const dealii::Triangulation<dim> &)>
          finish;
      };

      /**
       * Runs a steady scene: checks its inputs, then every method of
       * Method/Compare on every level (and every Poisson ratio of a sweep),
       * with probes and VTU per level, and hands the results to the writers
       * and expectations of steady_output.h and steady_expectations.h. What
       * depends on the equation, it asks the scene's SteadyEquation.
       */
      template <int dim>
      class SceneRunner
      {
      public:
        SceneRunner(const Scene       &scene,
                    const std::string &output_directory,
                    std::ostream      &out,
                    SceneReport       *report);

        int
        run();

      private:
        void
        check_inputs();
        /// The exact solution of the equation, or null.
        const dealii::Function<dim> *
        exact_solution() const
        {
          return equation->exact_solution();
        }
        /// The settings of every steady problem for @p choice.
        Physics::SteadySettings
        settings_for(const MethodChoice &choice) const;
        /// Every level of @p record's method, its rates and its PVD file.
        void
        run_method(MethodRecord &record);
        /// Refines @p tria to @p level and solves on it (Output/Timing
        /// repeats times, the phase times into @p lr).
        LevelSolution<dim>
        solve_level(const MethodRecord         &record,
                    unsigned int                level,
                    dealii::Triangulation<dim> &tria,
                    LevelRecord                &lr);
        /// The label, sizes and zones of a solved level, its VTU and probes.
        void
        record_level(MethodRecord                     &record,
                     const dealii::Triangulation<dim> &tria,
                     const LevelSolution<dim>         &solution,
                     LevelRecord                      &lr);
        /// The rates fitted on the finest three levels.
        void
        fit_rates(MethodRecord &record) const;
        /// The PVD file of @p record's levels.
        void
        write_pvd(const MethodRecord               &record,
                  const dealii::Triangulation<dim> &tria) const;
        /// Tables, CSV, summary.json and the report after every solve;
        /// the exit code.
        int
        finish();
        /// The outputs of every level that the scene names (Output/VTU:
        /// the VTU files and a PVD per method; probe points: the probes).
        std::vector<LevelOutput<dim>>
        make_level_outputs();
        /// probes.csv rows and errors of this level (they replace those of
        /// the coarser one); returns the largest stress error at the probes
        /// (NaN without stresses or an exact solution).
        double
        evaluate_probes(
          MethodRecord                                &record,
          const dealii::Triangulation<dim>            &tria,
          const Spaces::ApproximationSpace<dim>       &space,
          const dealii::TrilinosWrappers::MPI::Vector &solution) const;
        /// The probes of a distributed mesh, each evaluated by a rank that
        /// owns its cell, gathered on every rank.
        ProbeValues
        evaluate_owned_probes(
          const dealii::Triangulation<dim>            &tria,
          const Spaces::ApproximationSpace<dim>       &space,
          const dealii::TrilinosWrappers::MPI::Vector &solution) const;
        /// Whether probe stresses are compared with an exact solution.
        bool
        has_probe_stress() const
        {
          return equation->has_probe_stress() && !probe_points.empty();
        }
        /// The header of probes.csv.
        std::string
        probe_header() const
        {
          return equation->probe_header();
        }
        void
        write_level_output(
          const MethodRecord                          &record,
          unsigned int                                 level,
          const dealii::Triangulation<dim>            &tria,
          const Spaces::ApproximationSpace<dim>       &space,
          const dealii::TrilinosWrappers::MPI::Vector &solution);

        const Scene                    &scene;
        const std::string               output_directory;
        std::ostream                   &out;
        SceneMesh<dim>                  mesh;
        std::vector<dealii::Point<dim>> probe_points;
        /// The equation of the scene (null for the wave equation, which
        /// has a driver of its own).
        std::unique_ptr<SteadyEquation<dim>>        equation;
        std::vector<LevelOutput<dim>>               level_outputs;
        SceneReport                                *report;
        std::vector<MethodRecord>                   records;
        std::vector<std::pair<double, std::string>> pvd_records;
      };
    } // namespace internal
  }   // namespace App
} // namespace meshblend

#endif
