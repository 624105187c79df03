#ifndef meshblend_app_steady_equation_h
#define meshblend_app_steady_equation_h

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/physics/steady_problem.h>
#include <meshblend/physics/steady_settings.h>
#include <meshblend/spaces/approximation_space.h>

#include <limits>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// The probes.csv rows of one level and |u_h - u| at each point.
    struct ProbeValues
    {
      std::vector<std::vector<double>> rows;
      std::vector<double>              errors;
      /// The largest stress error at the points, NaN where the equation
      /// has no stresses or no exact solution.
      double worst_stress = std::numeric_limits<double>::quiet_NaN();
    };

    /**
     * What the steady driver needs from an equation, so that the driver
     * (scene_runner.cc) never asks which equation it runs: the scene's data
     * of the equation parsed and checked against the mesh, a problem on a
     * space, the exact solution, and the equation's own probe columns and
     * VTU fields. One implementation per equation in source/app
     * (diffusion_equation.cc, elasticity_equation.cc), made by its row of
     * the equation table (equations.h).
     */
    template <int dim>
    class SteadyEquation
    {
    public:
      virtual ~SteadyEquation() = default;

      /// The parameter values the scene sweeps (Elasticity/Poisson ratio
      /// sweep); one value, the scene's own, without a sweep.
      virtual std::vector<double>
      sweep() const = 0;

      /// The suffix of the method labels for sweep value @p value ("" when
      /// the scene does not sweep).
      virtual std::string
      sweep_label(double value) const = 0;

      /// The boundary ids of the essential data: the FE band of a hybrid
      /// and the constraints of FEM sit there.
      virtual std::set<dealii::types::boundary_id>
      essential_ids() const = 0;

      /// Checks the boundary ids the scene gives against @p mesh, parses
      /// the expressions for sweep value @p value and checks coefficients.
      virtual void
      setup(const SceneMesh<dim> &mesh, double value) = 0;

      /// The problem of this equation on @p space.
      virtual std::unique_ptr<Physics::SteadyProblem<dim>>
      make_problem(const dealii::Triangulation<dim>      &triangulation,
                   const Spaces::ApproximationSpace<dim> &space,
                   const Physics::SteadySettings         &settings) const = 0;

      /// The exact solution of the scene, or null.
      virtual const dealii::Function<dim> *
      exact_solution() const = 0;

      /// Whether the probes compare stresses with an exact solution.
      virtual bool
      has_probe_stress() const
      {
        return false;
      }

      /// The header line of probes.csv.
      virtual std::string
      probe_header() const = 0;

      /// The probes.csv rows of @p solution at @p points.
      virtual ProbeValues
      evaluate_probes(const dealii::Triangulation<dim>      &triangulation,
                      const Spaces::ApproximationSpace<dim> &space,
                      const dealii::TrilinosWrappers::MPI::Vector &solution,
                      const std::vector<dealii::Point<dim>> &points) const = 0;

      /// The level's VTU file: the solution, its error, the equation's
      /// derived fields, and @p cell_fields.
      virtual void
      write_vtu(const dealii::Triangulation<dim>            &triangulation,
                const Spaces::ApproximationSpace<dim>       &space,
                const dealii::TrilinosWrappers::MPI::Vector &solution,
                const std::string                           &filename,
                unsigned int                                 subdivisions,
                const std::vector<std::pair<std::string, dealii::Vector<float>>>
                  &cell_fields) const = 0;

      /// Whether the particles' parameters are one value each (scalar
      /// equations), for the particles' VTU file.
      virtual bool
      is_scalar() const = 0;
    };
  } // namespace App
} // namespace meshblend

#endif
