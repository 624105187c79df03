#include <deal.II/base/exceptions.h>

#include <deal.II/grid/grid_tools.h>

#include <meshblend/postprocess/particle_output.h>
#include <meshblend/postprocess/solution_output.h>
#include <meshblend/spaces/fe_space.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "steady_driver.h"

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      template <int dim>
      double
      SceneRunner<dim>::evaluate_probes(
        MethodRecord                          &record,
        const dealii::Triangulation<dim>      &tria,
        const Spaces::ApproximationSpace<dim> &space,
        const Physics::DiffusionProblem<dim>  *diffusion,
        const Physics::ElasticityProblem<dim> *elastic) const
      {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        record.probes.clear();
        record.probe_errors.clear();
        if (!elastic)
          {
            for (const auto &p : Postprocess::evaluate_at_points(
                   tria, space, diffusion->solution(), probe_points))
              {
                std::vector<double> row;
                for (unsigned int d = 0; d < dim; ++d)
                  row.push_back(p.point[d]);
                row.push_back(p.value);
                for (unsigned int d = 0; d < dim; ++d)
                  row.push_back(p.gradient[d]);
                const double u = exact ? exact->value(p.point) : nan;
                row.push_back(u);
                record.probes.push_back(row);
                record.probe_errors.push_back(std::abs(p.value - u));
              }
            return nan;
          }
        // One scalar evaluation per component of the interleaved solution.
        double                 worst_stress = 0;
        const auto            &solution     = elastic->solution();
        dealii::Vector<double> component(space.n_dofs());
        std::vector<std::vector<Postprocess::PointValue<dim>>> values;
        for (unsigned int c = 0; c < dim; ++c)
          {
            for (unsigned int i = 0; i < space.n_dofs(); ++i)
              component[i] = solution[dim * i + c];
            values.push_back(Postprocess::evaluate_at_points(
              tria, space, component, probe_points));
          }
        for (unsigned int k = 0; k < probe_points.size(); ++k)
          {
            const auto            &x = probe_points[k];
            std::vector<double>    row(x.begin_raw(), x.end_raw());
            dealii::Tensor<2, dim> grad;
            for (unsigned int c = 0; c < dim; ++c)
              {
                row.push_back(values[c][k].value);
                grad[c] = values[c][k].gradient;
              }
            const auto cell =
              dealii::GridTools::find_active_cell_around_point(space.mapping(),
                                                               tria,
                                                               x);
            const auto material = cell.first->material_id();
            const auto sigma    = elastic->stress(grad, material);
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
                const auto exact_sigma = elastic->stress(exact_grad, material);
                for (unsigned int a = 0; a < dim; ++a)
                  for (unsigned int b = a; b < dim; ++b)
                    {
                      row.push_back(exact_sigma[a][b]);
                      worst_stress =
                        std::max(worst_stress,
                                 std::abs(sigma[a][b] - exact_sigma[a][b]));
                    }
              }
            record.probes.push_back(row);
            record.probe_errors.push_back(exact_u ? error : nan);
          }
        return exact_u ? worst_stress : nan;
      }



      template <int dim>
      double
      SceneRunner<dim>::von_mises(const dealii::SymmetricTensor<2, dim> &sigma,
                                  const dealii::types::material_id m) const
      {
        dealii::SymmetricTensor<2, 3> s;
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            s[a][b] = sigma[a][b];
        if (dim == 2 && !scene.elasticity.plane_stress)
          {
            const auto   it = edata.per_material.find(m);
            const double nu = it == edata.per_material.end()
                                ? edata.material.poisson_ratio
                                : it->second.poisson_ratio;
            s[2][2]         = nu * (s[0][0] + s[1][1]);
          }
        const auto d = dealii::deviator(s);
        return std::sqrt(1.5 * (d * d));
      }



      template <int dim>
      std::string
      SceneRunner<dim>::probe_header() const
      {
        const char        *names[] = {"x", "y", "z"};
        std::ostringstream h;
        h << "method";
        for (unsigned int d = 0; d < dim; ++d)
          h << ',' << names[d];
        if (!elasticity)
          {
            h << ",u_h";
            for (unsigned int d = 0; d < dim; ++d)
              h << ",du_h/d" << names[d];
            h << ",u_exact\n";
            return h.str();
          }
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
      void
      SceneRunner<dim>::write_level_output(
        const MethodRecord                    &record,
        const unsigned int                     level,
        const dealii::Triangulation<dim>      &tria,
        const Spaces::ApproximationSpace<dim> &space,
        const dealii::Vector<double>          &solution,
        const Physics::ElasticityProblem<dim> *elastic)
      {
        // The zone of every cell: 0 FE, 1 transition, 2 meshfree.
        dealii::Vector<float> zone(tria.n_active_cells());
        for (const auto &cell : tria.active_cell_iterators())
          zone[cell->active_cell_index()] =
            static_cast<float>(space.zone(cell));
        const std::string filename = output_directory + "/" + record.label +
                                     "_level" + std::to_string(level) + ".vtu";
        if (elastic)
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
            const auto evaluate =
              [this, elastic](const dealii::Point<dim>                  &x,
                              const dealii::types::material_id           m,
                              const std::vector<double>                 &u,
                              const std::vector<dealii::Tensor<1, dim>> &g,
                              std::vector<double> &fields) {
                unsigned int k = 0;
                for (unsigned int d = 0; d < dim; ++d)
                  fields[k++] = u[d];
                if (exact_u)
                  for (unsigned int d = 0; d < dim; ++d)
                    fields[k++] = u[d] - exact_u->value(x, d);
                dealii::Tensor<2, dim> grad;
                for (unsigned int d = 0; d < dim; ++d)
                  grad[d] = g[d];
                const auto sigma = elastic->stress(grad, m);
                for (unsigned int a = 0; a < dim; ++a)
                  for (unsigned int b = a; b < dim; ++b)
                    fields[k++] = sigma[a][b];
                fields[k] = von_mises(sigma, m);
              };
            Postprocess::write_fields_vtu<dim>(tria,
                                               space,
                                               solution,
                                               dim,
                                               names,
                                               evaluate,
                                               filename,
                                               scene.output.subdivisions,
                                               {{"zone", zone}});
          }
        else
          Postprocess::write_vtu(tria,
                                 space,
                                 solution,
                                 exact.get(),
                                 filename,
                                 scene.output.subdivisions,
                                 {{"zone", zone}});
        const Meshfree::ParticleCloud<dim> *particles = space.particle_cloud();
        if (level + 1 != scene.mesh.refinements || particles == nullptr)
          return;
        const auto            &cloud = *particles;
        const unsigned int     first = space.n_fe_dofs();
        dealii::Vector<double> parameters(cloud.size());
        for (unsigned int j = 0; j < cloud.size(); ++j)
          parameters[j] = elastic ? 0. : solution[first + j];
        Postprocess::write_particles_vtu(cloud,
                                         output_directory + "/" + record.label +
                                           "_particles.vtu",
                                         elastic ? nullptr : &parameters);
      }



      template class SceneRunner<1>;
      template class SceneRunner<2>;
      template class SceneRunner<3>;
    } // namespace internal
  }   // namespace App
} // namespace meshblend
