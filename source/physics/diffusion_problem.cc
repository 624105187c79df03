#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>

#include <meshblend/boundary/face_terms.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/dof_distribution.h>
#include <meshblend/linear_algebra/local_constraints.h>
#include <meshblend/physics/cell_product.h>
#include <meshblend/physics/diffusion_problem.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    DiffusionProblem<dim>::DiffusionProblem(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const DiffusionData<dim>              &data,
      const DiffusionSettings               &settings)
        : SteadyProblem<dim>(triangulation, space, settings, 1)
        , data(data)
    {
      IO::check_boundary_ids(triangulation,
                             data.dirichlet_ids,
                             "The Dirichlet boundary ids");
      IO::check_boundary_ids(triangulation,
                             data.neumann_ids,
                             "The Neumann boundary ids");
      AssertThrow(data.dirichlet_ids.empty() || data.dirichlet,
                  dealii::ExcMessage("Dirichlet boundary ids are given but "
                                     "no Dirichlet data."));
      AssertThrow(!settings.vci || settings.method != DirichletMethod::lagrange,
                  dealii::ExcMessage(
                    "VCI is implemented with Dirichlet data imposed as "
                    "constraints, by penalty or by Nitsche, not with "
                    "Lagrange multipliers."));
      AssertThrow(settings.method != DirichletMethod::constraints ||
                    data.dirichlet_ids.empty() || space.has_boundary_dofs(),
                  dealii::ExcMessage(
                    "The space '" + space.name() +
                    "' has no boundary DoFs: impose Dirichlet data by "
                    "penalty or nitsche."));
    }



    namespace
    {
      double
      material_factor(
        const std::map<dealii::types::material_id, double> &factors,
        const dealii::types::material_id                    m)
      {
        const auto it = factors.find(m);
        return it == factors.end() ? 1.0 : it->second;
      }
    } // namespace



    template <int dim>
    double
    DiffusionProblem<dim>::kappa(const dealii::Point<dim>        &x,
                                 const dealii::types::material_id m) const
    {
      return (data.kappa ? data.kappa->value(x) : 1.0) *
             material_factor(data.kappa_per_material, m);
    }



    template <int dim>
    double
    DiffusionProblem<dim>::reaction(const dealii::Point<dim>        &x,
                                    const dealii::types::material_id m) const
    {
      return data.reaction ? data.reaction->value(x) *
                               material_factor(data.reaction_per_material, m)
                           : 0.0;
    }



    template <int dim>
    bool
    DiffusionProblem<dim>::is_dirichlet(
      const dealii::types::boundary_id id) const
    {
      return data.dirichlet_ids.count(id) > 0;
    }



    template <int dim>
    void
    DiffusionProblem<dim>::setup_system()
    {
      multipliers.clear();
      if (settings.method == DirichletMethod::lagrange)
        multipliers.reinit(triangulation, data.dirichlet_ids, space.n_dofs());
      const auto n_multipliers = multipliers.size();
      LinearAlgebra::prepare_constraints(triangulation,
                                         space,
                                         this->partition,
                                         1,
                                         constraints,
                                         n_multipliers > 0
                                           ? multipliers.own(space.n_dofs() +
                                                             n_multipliers)
                                           : dealii::IndexSet());
      if (settings.method == DirichletMethod::constraints &&
          !data.dirichlet_ids.empty())
        space.make_dirichlet_constraints(data.dirichlet_ids,
                                         *data.dirichlet,
                                         constraints);
      constraints.close();

      // The local systems of a cell: its own, and with multipliers one per
      // Dirichlet face with that face's multiplier.
      dealii::Table<2, bool> mask;
      auto                  &couplings = this->point_couplings();
      const auto             cell_systems =
        [&](const cell_iterator &cell, auto &dofs, const auto &add) {
          if (couplings(cell, dofs, mask))
            add(dofs, mask);
          else
            add(dofs);
          if (n_multipliers == 0)
            return;
          auto multiplier = multipliers.first_of(cell);
          for (const unsigned int f : cell->face_indices())
            if (multipliers.on_face(cell, f))
              {
                space.get_dof_indices(cell, dofs);
                dofs.push_back(multiplier++);
                add(dofs);
              }
        };
      this->distribute_dofs(space.n_dofs() + n_multipliers,
                            multipliers.home_cells(),
                            cell_systems);
      results.n_multipliers = n_multipliers;
      results.method =
        space.name() +
        (data.dirichlet_ids.empty() ? "" : "-" + to_string(settings.method));
    }



    namespace internal
    {
      /// What one WorkStream worker reuses from cell to cell.
      template <int dim>
      struct AssemblyScratch
      {
        Spaces::CellShapeData<dim>          cd, fd;
        std::vector<dealii::Tensor<1, dim>> test_gradients;
        /// The cell matrix's product (see assemble_cell()), and the
        /// coefficients times JxW at the points.
        CellProduct         product;
        std::vector<double> k_q, c_q;
      };
    } // namespace internal

    using internal::AssemblyScratch;



    template <int dim>
    void
    DiffusionProblem<dim>::assemble_cell(const cell_iterator  &cell,
                                         AssemblyScratch<dim> &scratch,
                                         LocalSystems         &systems) const
    {
      auto &cd = scratch.cd;
      integration.reinit(cell, cd);
      const unsigned int n    = cd.n_dofs();
      auto              &part = systems.next(n);
      auto              &A    = part.A;
      auto              &b    = part.b;
      part.dofs               = cd.dofs;
      // The test gradients: VCI-corrected ones make the matrix
      // non-symmetric; without VCI its lower triangle is mirrored.
      const bool  symmetric = !vci.active();
      const auto *test      = &cd.gradients;
      if (!symmetric)
        {
          vci.corrected_gradients(cd, scratch.test_gradients);
          test = &scratch.test_gradients;
        }
      // A = T G, one product over the rows r = (q, d): T(i, r) = kappa JxW
      // (grad v_i)_d at point q, G(r, j) = (grad u_j)_d, and where the
      // reaction is not zero a row (q, value) more, c JxW v_i and u_j. The
      // product runs in the vectorized unit (BatchedProducts::combine): a
      // meshfree cell has some 50 functions and 16 to 36 points, and the
      // plain loop over them ran scalar (the degree-2 hybrid's cell worker:
      // 936 million instructions under callgrind against 382 now).
      const unsigned int   n_q    = cd.n_points();
      bool                 reacts = false;
      std::vector<double> &k_q = scratch.k_q, &c_q = scratch.c_q;
      k_q.resize(n_q);
      c_q.resize(n_q);
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const auto &x   = cd.points[q];
          k_q[q]          = kappa(x, cell->material_id()) * cd.JxW[q];
          c_q[q]          = reaction(x, cell->material_id()) * cd.JxW[q];
          reacts          = reacts || c_q[q] != 0.;
          const double fx = data.source ? data.source->value(x) * cd.JxW[q] : 0;
          for (unsigned int i = 0; i < n; ++i)
            b(i) += fx * cd.values[q * n + i];
        }
      const unsigned int per_point = reacts ? dim + 1 : dim;
      const unsigned int m         = n_q * per_point;
      auto              &product   = scratch.product;
      product.reinit(n, m, n);
      auto              &T = product.T, &G = product.G;
      const unsigned int n_pad = product.n_pad;
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int i = 0; i < n; ++i)
          {
            const auto        &g_test = (*test)[q * n + i];
            const auto        &g      = cd.gradients[q * n + i];
            const unsigned int r      = q * per_point;
            for (unsigned int d = 0; d < dim; ++d)
              {
                T[i * m + r + d]       = k_q[q] * g_test[d];
                G[(r + d) * n_pad + i] = g[d];
              }
            if (reacts)
              {
                const double v           = cd.values[q * n + i];
                T[i * m + r + dim]       = c_q[q] * v;
                G[(r + dim) * n_pad + i] = v;
              }
          }
      product.multiply();
      for (unsigned int i = 0; i < n; ++i)
        std::copy_n(&product.out[i * n_pad], n, &A(i, 0));
      // Without VCI the form is symmetric: keep A exactly so (T G rounds
      // (kappa g_i) g_j and (kappa g_j) g_i apart).
      if (symmetric)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < i; ++j)
            A(j, i) = A(i, j);
      if (!cd.hessians.empty())
        add_least_squares(cell, cd, part);

      if (cell->at_boundary())
        assemble_faces(cell, scratch.fd, systems);
    }



    template <int dim>
    void
    DiffusionProblem<dim>::add_least_squares(
      const cell_iterator              &cell,
      const Spaces::CellShapeData<dim> &cd,
      LocalSystems::Part               &part) const
    {
      // alpha h^2 / kappa (L u - f, L v) at each particle (Beissel &
      // Belytschko 1996), with L u = -kappa lap u + c u: the strong operator
      // where kappa is constant near the particle. It vanishes for the
      // exact solution, so the scheme stays consistent; kappa's own
      // gradient is not in L, so across a kink of kappa it is not.
      const double        alpha = integration.least_squares_factor();
      const unsigned int  n     = cd.n_dofs();
      std::vector<double> residual(n);
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          const auto  &x      = cd.points[q];
          const double k      = kappa(x, cell->material_id());
          const double c      = reaction(x, cell->material_id());
          const double f      = data.source ? data.source->value(x) : 0;
          const double V      = cd.JxW[q];
          const double weight = alpha * std::pow(V, 2. / dim) / k * V;
          for (unsigned int i = 0; i < n; ++i)
            residual[i] = -k * dealii::trace(cd.hessians[q * n + i]) +
                          c * cd.values[q * n + i];
          for (unsigned int i = 0; i < n; ++i)
            {
              const double w_r = weight * residual[i];
              for (unsigned int j = 0; j < n; ++j)
                part.A(i, j) += w_r * residual[j];
              part.b(i) += w_r * f;
            }
        }
    }



    template <int dim>
    void
    DiffusionProblem<dim>::assemble_faces(const cell_iterator        &cell,
                                          Spaces::CellShapeData<dim> &fd,
                                          LocalSystems &systems) const
    {
      const auto &face_quadrature = integration.face_quadrature(cell);
      const bool lagrange_method = settings.method == DirichletMethod::lagrange;
      auto next_multiplier = lagrange_method ? multipliers.first_of(cell) : 0;
      const auto k_at      = [&](const dealii::Point<dim> &x) {
        return kappa(x, cell->material_id());
      };
      for (const unsigned int f : cell->face_indices())
        {
          if (!cell->face(f)->at_boundary())
            continue;
          const auto id      = cell->face(f)->boundary_id();
          const bool neumann = data.neumann && data.neumann_ids.count(id);
          const bool weak_bc =
            is_dirichlet(id) && settings.method != DirichletMethod::constraints;
          if (!neumann && !weak_bc)
            continue;
          space.reinit_face(cell, f, face_quadrature, fd);
          // With multipliers the face's local system gets one more row
          // and column: the multiplier of this face.
          const bool lagrange = weak_bc && lagrange_method;
          auto      &face     = systems.next(fd.n_dofs() + (lagrange ? 1 : 0));
          face.dofs           = fd.dofs;
          if (lagrange)
            face.dofs.push_back(next_multiplier++);
          if (neumann)
            Boundary::add_natural(fd, *data.neumann, face.b);
          else if (lagrange)
            Boundary::add_multiplier(fd, *data.dirichlet, face.A, face.b);
          else
            Boundary::add_weak_dirichlet<dim>(fd,
                                              settings.method,
                                              settings.weak_dirichlet,
                                              Boundary::penalty_length<dim>(
                                                cell),
                                              k_at,
                                              *data.dirichlet,
                                              face.A,
                                              face.b);
        }
    }



    template <int dim>
    void
    DiffusionProblem<dim>::assemble_system()
    {
      this->assemble_cells(
        [this](const cell_iterator  &cell,
               AssemblyScratch<dim> &scratch,
               LocalSystems         &systems) {
          assemble_cell(cell, scratch, systems);
        },
        AssemblyScratch<dim>());
    }



    template <int dim>
    void
    DiffusionProblem<dim>::compute_errors()
    {
      ErrorIntegrand<dim> integrand;
      integrand.exact = data.exact;
      integrand.energy_density =
        [this](const cell_iterator                            &cell,
               const dealii::Point<dim>                       &x,
               dealii::ArrayView<const double>                 e,
               dealii::ArrayView<const dealii::Tensor<1, dim>> grad_e) {
          return kappa(x, cell->material_id()) * grad_e[0].norm_square() +
                 reaction(x, cell->material_id()) * e[0] * e[0];
        };
      integrand.dirichlet = data.dirichlet;
      for (const auto id : data.dirichlet_ids)
        integrand.dirichlet_parts[id] = {true};
      const auto norms  = this->integrate_errors(integrand);
      results.overshoot = data.exact ? norms.overshoot() : 0.;
    }



    template class DiffusionProblem<1>;
    template class DiffusionProblem<2>;
    template class DiffusionProblem<3>;
  } // namespace Physics
} // namespace meshblend
