#ifndef meshblend_source_app_steady_driver_h
#define meshblend_source_app_steady_driver_h

// The steady driver's class, shared by the files that define its members
// (scene_runner.cc: inputs, data and the level loop; scene_level_output.cc:
// probes and VTU). Private to source/app.

#include <deal.II/base/function_parser.h>
#include <deal.II/base/symmetric_tensor.h>

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/app/study_results.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/spaces/approximation_space.h>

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
      /**
       * Runs a steady scene: checks its inputs, then every method of
       * Method/Compare on every level (and every Poisson ratio of a sweep),
       * with probes and VTU per level, and hands the results to the writers
       * and expectations of steady_output.h and steady_expectations.h.
       */
      /// The space and problem of one level, kept for its outputs.
      template <int dim>
      struct LevelSolution
      {
        std::unique_ptr<Spaces::ApproximationSpace<dim>> space;
        std::unique_ptr<Physics::DiffusionProblem<dim>>  diffusion;
        std::unique_ptr<Physics::ElasticityProblem<dim>> elasticity;

        const dealii::Vector<double> &
        solution() const
        {
          return elasticity ? elasticity->solution() : diffusion->solution();
        }
      };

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
        std::unique_ptr<dealii::FunctionParser<dim>>
        expression(const std::string &entry,
                   const std::string &text,
                   unsigned int       n_components   = 1,
                   bool               time_dependent = false) const;
        /// Parses the elasticity expressions for the current Poisson ratio
        /// (they may use the constants E, nu, lambda and mu).
        void
        setup_elasticity_data();
        void
        setup_diffusion_data();
        /// The exact solution of the equation, or null.
        const dealii::Function<dim> *
        exact_solution() const
        {
          return elasticity ? exact_u.get() : exact.get();
        }
        Physics::ElasticitySettings
        elasticity_settings_for(const MethodChoice &choice) const;
        Physics::DiffusionSettings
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
        /// probes.csv rows and errors of this level (they replace those of
        /// the coarser one); returns the largest stress error at the probes
        /// (elasticity with an exact solution, NaN otherwise).
        double
        evaluate_probes(MethodRecord                          &record,
                        const dealii::Triangulation<dim>      &tria,
                        const Spaces::ApproximationSpace<dim> &space,
                        const Physics::DiffusionProblem<dim>  *diffusion,
                        const Physics::ElasticityProblem<dim> *elastic) const;
        /// Whether probe stresses are compared with an exact solution.
        bool
        has_probe_stress() const
        {
          return elasticity && exact_u && !probe_points.empty();
        }
        /// The header of probes.csv.
        std::string
        probe_header() const;
        /// The von Mises stress of sigma (with sigma_zz of plane strain).
        double
        von_mises(const dealii::SymmetricTensor<2, dim> &sigma,
                  dealii::types::material_id             m) const;
        void
        write_level_output(const MethodRecord                    &record,
                           unsigned int                           level,
                           const dealii::Triangulation<dim>      &tria,
                           const Spaces::ApproximationSpace<dim> &space,
                           const dealii::Vector<double>          &solution,
                           const Physics::ElasticityProblem<dim> *elastic);

        const Scene                                 &scene;
        const std::string                            output_directory;
        std::ostream                                &out;
        SceneMesh<dim>                               mesh;
        std::vector<dealii::Point<dim>>              probe_points;
        std::unique_ptr<dealii::FunctionParser<dim>> exact, source, kappa,
          reaction, dirichlet, neumann;
        Physics::DiffusionData<dim>                  data;
        const bool                                   elasticity;
        double                                       current_nu;
        std::unique_ptr<dealii::FunctionParser<dim>> exact_u, body_force,
          displacement, traction;
        Physics::ElasticityData<dim>                edata;
        SceneReport                                *report;
        std::vector<MethodRecord>                   records;
        std::vector<std::pair<double, std::string>> pvd_records;
      };
    } // namespace internal
  }   // namespace App
} // namespace meshblend

#endif
