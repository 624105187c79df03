#include "wave_discretization.h"

#include <deal.II/base/quadrature_lib.h>

#include <meshblend/app/methods.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/postprocess/solution_output.h>

#include <algorithm>
#include <cmath>

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      template <int dim>
      void
      WaveDiscretization<dim>::build(const Scene          &scene,
                                     const SceneMesh<dim> &scene_mesh,
                                     const MethodChoice   &choice,
                                     const unsigned int    level)
      {
        scene_mesh.refine(level, tria);
        if (find_method(choice.name).space == SpaceKind::collocation)
          {
            build_collocation(scene, choice);
            return;
          }
        // The wave equation's fixed parts carry the FE band.
        const std::set<dealii::types::boundary_id> fixed(
          scene.diffusion.dirichlet_ids.begin(),
          scene.diffusion.dirichlet_ids.end());
        const auto build_space = [&]() {
          return make_space(scene, choice, tria, fixed);
        };
        space = build_space();
        LinearAlgebra::partition_by_cost<dim>(
          tria, space, build_space, scene_mesh.partition_by_cost(tria));
        Physics::WaveData<dim>                   data;
        dealii::Functions::ConstantFunction<dim> speed(scene.wave.wave_speed);
        data.speed = &speed;
        data.fixed_ids.insert(scene.diffusion.dirichlet_ids.begin(),
                              scene.diffusion.dirichlet_ids.end());
        Physics::WaveSettings settings;
        settings.mass = Physics::mass_matrix_from_string(scene.wave.mass);
        settings.quadrature_points = scene.method.quadrature_points;
        settings.integration       = find_method(choice.name).is_meshfree()
                                       ? scene.method.integration
                                       : Physics::IntegrationSettings();
        galerkin = std::make_unique<Physics::WaveProblem<dim>>(tria,
                                                               *space,
                                                               data,
                                                               settings);
      }



      template <int dim>
      void
      WaveDiscretization<dim>::build_collocation(const Scene        &scene,
                                                 const MethodChoice &choice)
      {
        if constexpr (dim == 1)
          {
            std::vector<double> x;
            for (const auto &v : tria.get_vertices())
              x.push_back(v[0]);
            std::sort(x.begin(), x.end());
            const unsigned int n = x.size();
            const double       dilation =
              scene.method.dilation > 0 ? scene.method.dilation : 3.5;
            for (unsigned int i = 0; i < n; ++i)
              {
                const double left  = i > 0 ? x[i] - x[i - 1] : 0;
                const double right = i + 1 < n ? x[i + 1] - x[i] : 0;
                cloud.add(dealii::Point<1>(x[i]),
                          dilation * std::max(left, right),
                          0.5 * (left + right));
              }
            kernel = std::make_unique<Meshfree::Kernel<1>>(
              Meshfree::kernel_type_from_string(scene.method.kernel),
              Meshfree::support_shape_from_string(scene.method.support_shape));
            // Boundary id 0 is the left end, 1 the right (deal.II's
            // colorized interval and the gmsh interval alike).
            collocation = std::make_unique<Physics::CollocationWave1D>(
              cloud,
              *kernel,
              choice.degree,
              scene.wave.wave_speed,
              scene.diffusion.dirichlet_ids.count(0) > 0,
              scene.diffusion.dirichlet_ids.count(1) > 0);
            vertex_space = std::make_unique<Spaces::FESpace<dim>>(tria, 1);
          }
        (void)scene;
        (void)choice;
      }



      template <int dim>
      void
      WaveDiscretization<dim>::initial_state(const dealii::Function<dim> &u0,
                                             const dealii::Function<dim> &v0,
                                             Time::StateVector           &u,
                                             Time::StateVector &v) const
      {
        if (galerkin)
          {
            galerkin->project(u0, u);
            galerkin->project(v0, v);
            return;
          }
        if constexpr (dim == 1)
          {
            collocation->interpolate(u0, u);
            collocation->interpolate(v0, v);
          }
      }



      template <int dim>
      std::vector<double>
      WaveDiscretization<dim>::sample(const double             x_left,
                                      const double             x_right,
                                      const Time::StateVector &u) const
      {
        const unsigned int  N = tria.n_active_cells();
        std::vector<double> values(N + 1);
        if constexpr (dim == 1)
          {
            std::vector<dealii::Point<dim>> points(N + 1);
            for (unsigned int k = 0; k <= N; ++k)
              points[k][0] = x_left + (x_right - x_left) * k / N;
            if (collocation)
              for (unsigned int k = 0; k <= N; ++k)
                values[k] = collocation->value(u, points[k][0]);
            else
              {
                const auto pv = Postprocess::evaluate_at_points(
                  tria, *space, galerkin->ghosted(u), points);
                for (unsigned int k = 0; k <= N; ++k)
                  values[k] = pv[k].value;
              }
          }
        (void)x_left;
        (void)x_right;
        (void)u;
        return values;
      }



      template <int dim>
      double
      WaveDiscretization<dim>::l2_error(
        const Time::StateVector &u, const dealii::Function<dim> &exact) const
      {
        if (galerkin)
          return galerkin->l2_error(u, exact);
        double sum = 0;
        if constexpr (dim == 1)
          {
            const dealii::QGauss<1> gauss(4);
            for (const auto &cell : tria.active_cell_iterators())
              {
                const double a = cell->vertex(0)[0], b = cell->vertex(1)[0];
                for (unsigned int q = 0; q < gauss.size(); ++q)
                  {
                    const double x = a + (b - a) * gauss.point(q)[0];
                    const double e = collocation->value(u, x) -
                                     exact.value(dealii::Point<dim>(x));
                    sum += e * e * gauss.weight(q) * (b - a);
                  }
              }
          }
        return std::sqrt(sum);
      }



      template <int dim>
      void
      WaveDiscretization<dim>::write_vtu(const Time::StateVector     &u,
                                         const dealii::Function<dim> *exact,
                                         const std::string           &filename,
                                         const unsigned int subdivisions) const
      {
        if (galerkin)
          {
            Postprocess::write_vtu(tria,
                                   *space,
                                   galerkin->ghosted(u),
                                   exact,
                                   filename,
                                   subdivisions);
            return;
          }
        if constexpr (dim == 1)
          {
            // The collocated u_h at the vertices, drawn by linear elements.
            dealii::Vector<double> nodal(vertex_space->n_dofs());
            for (const auto &cell :
                 vertex_space->get_dof_handler().active_cell_iterators())
              for (unsigned int v = 0; v < 2; ++v)
                nodal[cell->vertex_dof_index(v, 0)] =
                  collocation->value(u, cell->vertex(v)[0]);
            Postprocess::write_vtu(
              tria, *vertex_space, nodal, exact, filename, 1);
          }
      }



      template struct WaveDiscretization<1>;
      template struct WaveDiscretization<2>;
      template struct WaveDiscretization<3>;
    } // namespace internal
  }   // namespace App
} // namespace meshblend
