#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <deal.II/grid/grid_tools.h>

#include <meshblend/app/expressions.h>
#include <meshblend/app/steady_equation.h>
#include <meshblend/io/short_number.h>
#include <meshblend/physics/dilatation_projection.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/physics/projected_nitsche.h>
#include <meshblend/postprocess/solution_output.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// -div sigma(u) = b with the entries of section Elasticity; the
      /// probes and VTU files carry the stresses and von Mises.
      template <int dim>
      class ElasticityEquation : public SteadyEquation<dim>
      {
      public:
        explicit ElasticityEquation(const Scene &scene)
            : scene(scene)
        {}

        std::vector<double>
        sweep() const override
        {
          if (scene.elasticity.poisson_sweep.empty())
            return {scene.elasticity.poisson_ratio};
          return scene.elasticity.poisson_sweep;
        }

        std::string
        sweep_label(double value) const override;

        std::set<dealii::types::boundary_id>
        essential_ids() const override
        {
          std::set<dealii::types::boundary_id> ids;
          for (const auto &part : scene.elasticity.displacement_parts)
            ids.insert(part.first);
          return ids;
        }

        void
        setup(const SceneMesh<dim> &mesh, double value) override;

        std::unique_ptr<Physics::SteadyProblem<dim>>
        make_problem(const dealii::Triangulation<dim>      &triangulation,
                     const Spaces::ApproximationSpace<dim> &space,
                     const Physics::SteadySettings &settings) const override
        {
          Physics::ElasticitySettings s;
          static_cast<Physics::SteadySettings &>(s) = settings;
          nitsche = s.method == Boundary::DirichletMethod::nitsche;
          return std::make_unique<Physics::ElasticityProblem<dim>>(
            triangulation, space, data, s);
        }

        /// B-bar's pressure lambda Pi div u_h of @p solution, corrected at
        /// Nitsche faces as the problem solved it
        /// (physics/projected_nitsche.h); null without B-bar.
        std::shared_ptr<Physics::ProjectedDivergence<dim>>
        projected_divergence(
          const Spaces::ApproximationSpace<dim>       &space,
          const dealii::TrilinosWrappers::MPI::Vector &solution) const;

        const dealii::Function<dim> *
        exact_solution() const override
        {
          return exact_u.get();
        }

        bool
        has_probe_stress() const override
        {
          return exact_u != nullptr;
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
            &cell_fields) const override;

        bool
        is_scalar() const override
        {
          return false;
        }

      private:
        /// The von Mises stress of sigma (with sigma_zz of plane strain).
        double
        von_mises(const dealii::SymmetricTensor<2, dim> &sigma,
                  dealii::types::material_id             m) const;

        const Scene                                 &scene;
        std::unique_ptr<dealii::FunctionParser<dim>> exact_u, body_force,
          displacement, traction;
        Physics::ElasticityData<dim> data;
        /// Whether the last problem made (whose results are written next)
        /// imposes its displacements by Nitsche.
        mutable bool nitsche = false;
      };



      using IO::short_number;



      template <int dim>
      std::string
      ElasticityEquation<dim>::sweep_label(const double value) const
      {
        return scene.elasticity.poisson_sweep.empty()
                 ? ""
                 : "-nu" + short_number(value);
      }



      template <int dim>
      void
      ElasticityEquation<dim>::setup(const SceneMesh<dim> &mesh,
                                     const double          nu)
      {
        std::set<unsigned int> ids;
        for (const auto &part : scene.elasticity.displacement_parts)
          ids.insert(part.first);
        mesh.check_boundary_ids(ids, "Elasticity/Displacement boundary ids");
        mesh.check_boundary_ids(scene.elasticity.traction_ids,
                                "Elasticity/Traction boundary ids");
        // The expressions may use the constants E, nu, lambda and mu of
        // this Poisson ratio.
        const auto optional = [&](const std::string &entry,
                                  const std::string &text) {
          return text.empty() ? nullptr
                              : parse_expression<dim>(scene,
                                                      mesh.coarse(),
                                                      true,
                                                      nu,
                                                      "Elasticity/" + entry,
                                                      text,
                                                      dim,
                                                      false);
        };
        exact_u =
          optional("Exact displacement", scene.elasticity.exact_displacement);
        body_force = optional("Body force", scene.elasticity.body_force);
        displacement =
          optional("Displacement data", scene.elasticity.displacement_data);
        traction = optional("Traction data", scene.elasticity.traction_data);
        data     = Physics::ElasticityData<dim>();
        data.material     = {scene.elasticity.youngs_modulus, nu};
        data.plane_stress = scene.elasticity.plane_stress;
        for (const auto &[m, values] : scene.elasticity.elastic_per_material)
          data.per_material[m] = {values.first, values.second};
        data.body_force = body_force.get();
        data.dirichlet  = displacement ? displacement.get() : exact_u.get();
        data.traction   = traction.get();
        data.exact      = exact_u.get();
        data.traction_from_exact  = scene.elasticity.traction_from_exact;
        data.projected_dilatation = scene.elasticity.projected_dilatation;
        data.augmented_lagrangian = scene.elasticity.augmented_lagrangian;
        data.incompatible_modes   = scene.elasticity.incompatible_modes;
        for (const auto &[id, mask] : scene.elasticity.displacement_parts)
          data.dirichlet_parts[id] =
            std::vector<bool>(mask.begin(), mask.begin() + dim);
        data.traction_ids.insert(scene.elasticity.traction_ids.begin(),
                                 scene.elasticity.traction_ids.end());
      }



      template <int dim>
      double
      ElasticityEquation<dim>::von_mises(
        const dealii::SymmetricTensor<2, dim> &sigma,
        const dealii::types::material_id       m) const
      {
        dealii::SymmetricTensor<2, 3> s;
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            s[a][b] = sigma[a][b];
        if (dim == 2 && !scene.elasticity.plane_stress)
          {
            const auto   it = data.per_material.find(m);
            const double nu = it == data.per_material.end()
                                ? data.material.poisson_ratio
                                : it->second.poisson_ratio;
            s[2][2]         = nu * (s[0][0] + s[1][1]);
          }
        const auto d = dealii::deviator(s);
        return std::sqrt(1.5 * (d * d));
      }



      template <int dim>
      std::string
      ElasticityEquation<dim>::probe_header() const
      {
        const char        *names[] = {"x", "y", "z"};
        std::ostringstream h;
        h << "method";
        for (unsigned int d = 0; d < dim; ++d)
          h << ',' << names[d];
        for (unsigned int d = 0; d < dim; ++d)
          h << ",u" << names[d] << "_h";
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            h << ",sigma_" << names[a] << names[b];
        h << ",von_mises";
        for (unsigned int d = 0; d < dim; ++d)
          h << ",u" << names[d] << "_exact";
        if (exact_u)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = a; b < dim; ++b)
              h << ",sigma_" << names[a] << names[b] << "_exact";
        h << '\n';
        return h.str();
      }



      template <int dim>
      std::shared_ptr<Physics::ProjectedDivergence<dim>>
      ElasticityEquation<dim>::projected_divergence(
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution) const
      {
        if (!data.projected_dilatation)
          return {};
        auto projected =
          std::make_shared<Physics::ProjectedDivergence<dim>>(space, solution);
        if (nitsche)
          {
            Physics::DirichletFaces<dim> faces;
            faces.parts   = &data.dirichlet_parts;
            faces.values  = data.dirichlet;
            faces.nitsche = true;
            const dealii::QGauss<dim - 1> rule(
              space.default_quadrature_points());
            faces.face_quadrature =
              [rule](
                const typename dealii::Triangulation<dim>::active_cell_iterator
                  &) -> const dealii::Quadrature<dim - 1> & { return rule; };
            projected->set_correction(
              Physics::nitsche_pressure_correction(space, solution, faces));
          }
        return projected;
      }



      template <int dim>
      ProbeValues
      ElasticityEquation<dim>::evaluate_probes(
        const dealii::Triangulation<dim>            &triangulation,
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution,
        const std::vector<dealii::Point<dim>>       &points) const
      {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        ProbeValues  probes;
        // One scalar evaluation per component of the interleaved solution.
        double                                                 worst_stress = 0;
        std::vector<std::vector<Postprocess::PointValue<dim>>> values;
        for (unsigned int c = 0; c < dim; ++c)
          values.push_back(Postprocess::evaluate_at_points(
            triangulation, space, solution, points, dim, c));
        for (unsigned int k = 0; k < points.size(); ++k)
          {
            const auto            &x = points[k];
            std::vector<double>    row(x.begin_raw(), x.end_raw());
            dealii::Tensor<2, dim> grad;
            for (unsigned int c = 0; c < dim; ++c)
              {
                row.push_back(values[c][k].value);
                grad[c] = values[c][k].gradient;
              }
            const auto cell =
              dealii::GridTools::find_active_cell_around_point(space.mapping(),
                                                               triangulation,
                                                               x);
            const auto material = cell.first->material_id();
            auto       sigma    = data.stress(grad, material);
            if (data.projected_dilatation)
              {
                // B-bar: the pressure is lambda Pi div u_h, not lambda div u_h.
                const double lambda = data.lame(material).first;
                const double shift =
                  projected_divergence(space, solution)->value(cell.first, x) -
                  dealii::trace(grad);
                for (unsigned int a = 0; a < dim; ++a)
                  sigma[a][a] += lambda * shift;
              }
            for (unsigned int a = 0; a < dim; ++a)
              for (unsigned int b = a; b < dim; ++b)
                row.push_back(sigma[a][b]);
            row.push_back(von_mises(sigma, material));
            double error = 0;
            for (unsigned int c = 0; c < dim; ++c)
              {
                const double u = exact_u ? exact_u->value(x, c) : nan;
                row.push_back(u);
                error = std::max(error, std::abs(values[c][k].value - u));
              }
            if (exact_u)
              {
                // sigma of the exact displacement (its gradient by the
                // parser's finite differences, accurate to about 1e-8).
                dealii::Tensor<2, dim> exact_grad;
                for (unsigned int c = 0; c < dim; ++c)
                  exact_grad[c] = exact_u->gradient(x, c);
                const auto exact_sigma = data.stress(exact_grad, material);
                for (unsigned int a = 0; a < dim; ++a)
                  for (unsigned int b = a; b < dim; ++b)
                    {
                      row.push_back(exact_sigma[a][b]);
                      worst_stress =
                        std::max(worst_stress,
                                 std::abs(sigma[a][b] - exact_sigma[a][b]));
                    }
              }
            probes.rows.push_back(row);
            probes.errors.push_back(exact_u ? error : nan);
          }
        probes.worst_stress = exact_u ? worst_stress : nan;
        return probes;
      }



      template <int dim>
      void
      ElasticityEquation<dim>::write_vtu(
        const dealii::Triangulation<dim>            &triangulation,
        const Spaces::ApproximationSpace<dim>       &space,
        const dealii::TrilinosWrappers::MPI::Vector &solution,
        const std::string                           &filename,
        const unsigned int                           subdivisions,
        const std::vector<std::pair<std::string, dealii::Vector<float>>>
          &cell_fields) const
      {
        // Displacement, its error, the stresses and von Mises.
        const char              *axes[] = {"x", "y", "z"};
        std::vector<std::string> names(dim, "displacement");
        if (exact_u)
          for (unsigned int d = 0; d < dim; ++d)
            names.push_back("error");
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            names.push_back(std::string("sigma_") + axes[a] + axes[b]);
        names.push_back("von_mises");
        const auto projected = projected_divergence(space, solution);
        const auto evaluate =
          [this, projected](
            const dealii::Point<dim> &x,
            const typename dealii::Triangulation<dim>::active_cell_iterator
                                                      &cell,
            const std::vector<double>                 &u,
            const std::vector<dealii::Tensor<1, dim>> &g,
            std::vector<double>                       &fields) {
            const auto   m = cell->material_id();
            unsigned int k = 0;
            for (unsigned int d = 0; d < dim; ++d)
              fields[k++] = u[d];
            if (exact_u)
              for (unsigned int d = 0; d < dim; ++d)
                fields[k++] = u[d] - exact_u->value(x, d);
            dealii::Tensor<2, dim> grad;
            for (unsigned int d = 0; d < dim; ++d)
              grad[d] = g[d];
            auto sigma = data.stress(grad, m);
            if (projected)
              {
                // B-bar: the pressure is lambda Pi div u_h (as in the probes).
                const double shift =
                  projected->value(cell, x) - dealii::trace(grad);
                for (unsigned int a = 0; a < dim; ++a)
                  sigma[a][a] += data.lame(m).first * shift;
              }
            for (unsigned int a = 0; a < dim; ++a)
              for (unsigned int b = a; b < dim; ++b)
                fields[k++] = sigma[a][b];
            fields[k] = von_mises(sigma, m);
          };
        Postprocess::write_fields_vtu<dim>(triangulation,
                                           space,
                                           solution,
                                           dim,
                                           names,
                                           evaluate,
                                           filename,
                                           subdivisions,
                                           cell_fields);
      }
    } // namespace



    template <int dim>
    std::unique_ptr<SteadyEquation<dim>>
    make_elasticity_equation(const Scene &scene)
    {
      return std::make_unique<ElasticityEquation<dim>>(scene);
    }

    template std::unique_ptr<SteadyEquation<1>>
    make_elasticity_equation<1>(const Scene &);
    template std::unique_ptr<SteadyEquation<2>>
    make_elasticity_equation<2>(const Scene &);
    template std::unique_ptr<SteadyEquation<3>>
    make_elasticity_equation<3>(const Scene &);
  } // namespace App
} // namespace meshblend
