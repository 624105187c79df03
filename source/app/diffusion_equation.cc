#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <meshblend/app/expressions.h>
#include <meshblend/app/steady_equation.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/postprocess/particle_output.h>
#include <meshblend/postprocess/solution_output.h>

#include <cmath>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// -div(kappa grad u) + c u = f with the entries of section Equation.
      template <int dim>
      class DiffusionEquation : public SteadyEquation<dim>
      {
      public:
        explicit DiffusionEquation(const Scene &scene)
            : scene(scene)
        {}

        std::vector<double>
        sweep() const override
        {
          return {scene.elasticity.poisson_ratio};
        }

        std::string
        sweep_label(double) const override
        {
          return "";
        }

        std::set<dealii::types::boundary_id>
        essential_ids() const override
        {
          return {scene.diffusion.dirichlet_ids.begin(),
                  scene.diffusion.dirichlet_ids.end()};
        }

        void
        setup(const SceneMesh<dim> &mesh, double value) override;

        std::unique_ptr<Physics::SteadyProblem<dim>>
        make_problem(const dealii::Triangulation<dim>      &triangulation,
                     const Spaces::ApproximationSpace<dim> &space,
                     const Physics::SteadySettings &settings) const override
        {
          Physics::DiffusionSettings s;
          static_cast<Physics::SteadySettings &>(s) = settings;
          return std::make_unique<Physics::DiffusionProblem<dim>>(triangulation,
                                                                  space,
                                                                  data,
                                                                  s);
        }

        const dealii::Function<dim> *
        exact_solution() const override
        {
          return exact.get();
        }

        std::string
        probe_header() const override;

        ProbeValues
        evaluate_probes(
          const dealii::Triangulation<dim>            &triangulation,
          const Spaces::ApproximationSpace<dim>       &space,
          const dealii::TrilinosWrappers::MPI::Vector &solution,
          const std::vector<dealii::Point<dim>>       &points) const override;

        void
        write_vtu(
          const dealii::Triangulation<dim>            &triangulation,
          const Spaces::ApproximationSpace<dim>       &space,
          const dealii::TrilinosWrappers::MPI::Vector &solution,
          const std::string                           &filename,
          unsigned int                                 subdivisions,
          const std::vector<std::pair<std::string, dealii::Vector<float>>>
            &cell_fields) const override
        {
          Postprocess::write_vtu(triangulation,
                                 space,
                                 solution,
                                 exact.get(),
                                 filename,
                                 subdivisions,
                                 cell_fields);
        }

        bool
        is_scalar() const override
        {
          return true;
        }

      private:
        const Scene                                 &scene;
        std::unique_ptr<dealii::FunctionParser<dim>> exact, source, kappa,
          reaction, dirichlet, neumann;
        Physics::DiffusionData<dim> data;
      };



      template <int dim>
      void
      DiffusionEquation<dim>::setup(const SceneMesh<dim> &mesh,
                                    const double          value)
      {
        mesh.check_equation_boundary_ids(scene);
        const auto expression = [&](const std::string &entry,
                                    const std::string &text) {
          return parse_expression<dim>(
            scene, mesh.coarse(), false, value, entry, text, 1, false);
        };
        const auto optional = [&](const std::string &entry,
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

        data           = Physics::DiffusionData<dim>();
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
      std::string
      DiffusionEquation<dim>::probe_header() const
      {
        const char        *names[] = {"x", "y", "z"};
        std::ostringstream h;
        h << "method";
        for (unsigned int d = 0; d < dim; ++d)
          h << ',' << names[d];
        h << ",u_h";
        for (unsigned int d = 0; d < dim; ++d)
          h << ",du_h/d" << names[d];
        h << ",u_exact\n";
        return h.str();
      }



      template <int dim>
      ProbeValues
      DiffusionEquation<dim>::evaluate_probes(
        const dealii::Triangulation<dim>            &triangulation,
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution,
        const std::vector<dealii::Point<dim>>       &points) const
      {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        ProbeValues  probes;
        for (const auto &p : Postprocess::evaluate_at_points(
               triangulation, space, solution, points))
          {
            std::vector<double> row;
            for (unsigned int d = 0; d < dim; ++d)
              row.push_back(p.point[d]);
            row.push_back(p.value);
            for (unsigned int d = 0; d < dim; ++d)
              row.push_back(p.gradient[d]);
            const double u = exact ? exact->value(p.point) : nan;
            row.push_back(u);
            probes.rows.push_back(row);
            probes.errors.push_back(std::abs(p.value - u));
          }
        return probes;
      }
    } // namespace



    template <int dim>
    std::unique_ptr<SteadyEquation<dim>>
    make_diffusion_equation(const Scene &scene)
    {
      return std::make_unique<DiffusionEquation<dim>>(scene);
    }

    template std::unique_ptr<SteadyEquation<1>>
    make_diffusion_equation<1>(const Scene &);
    template std::unique_ptr<SteadyEquation<2>>
    make_diffusion_equation<2>(const Scene &);
    template std::unique_ptr<SteadyEquation<3>>
    make_diffusion_equation<3>(const Scene &);
  } // namespace App
} // namespace meshblend
