#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <meshblend/base/cell_loop.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/physics/elasticity_problem.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace meshblend
{
  namespace Physics
  {
    namespace
    {
      /// One component of a vector function, as a scalar function (for the
      /// scalar space's boundary interpolation).
      template <int dim>
      class ComponentOf : public dealii::Function<dim>
      {
      public:
        ComponentOf(const dealii::Function<dim> &f, const unsigned int c)
            : dealii::Function<dim>(1)
            , f(f)
            , c(c)
        {}
        double
        value(const dealii::Point<dim> &p, const unsigned int) const override
        {
          return f.value(p, c);
        }

      private:
        const dealii::Function<dim> &f;
        const unsigned int           c;
      };

      /// sigma(phi e_d) n, component c, for a scalar shape function with
      /// gradient @p g (see the Nitsche terms in assemble_system()).
      template <int dim>
      double
      shape_traction(const dealii::Tensor<1, dim> &g,
                     const dealii::Tensor<1, dim> &n,
                     const unsigned int            d,
                     const unsigned int            c,
                     const double                  lambda,
                     const double                  mu)
      {
        return lambda * g[d] * n[c] +
               mu * ((c == d ? g * n : 0.) + g[c] * n[d]);
      }
    } // namespace



    template <int dim>
    ElasticityProblem<dim>::ElasticityProblem(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const ElasticityData<dim>             &data,
      const ElasticitySettings              &settings)
        : SteadyProblem<dim>(triangulation, space, settings, dim)
        , data(data)
    {
      const auto check_material = [](const ElasticMaterial &m,
                                     const std::string     &where) {
        std::ostringstream s;
        s << "E = " << m.youngs_modulus << ", nu = " << m.poisson_ratio;
        AssertThrow(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0,
                    dealii::ExcMessage("The Young's modulus of " + where +
                                       " (" + s.str() +
                                       ") must be positive and finite."));
        AssertThrow(std::isfinite(m.poisson_ratio) && m.poisson_ratio < 0.5 &&
                      m.poisson_ratio > -1,
                    dealii::ExcMessage(
                      "The Poisson ratio of " + where + " (" + s.str() +
                      ") must lie in (-1, 0.5): at 0.5 the material is "
                      "incompressible and lambda is infinite. Use at most "
                      "0.4999, and expect locking of low-order methods."));
      };
      check_material(data.material, "the material");
      for (const auto &[id, m] : data.per_material)
        check_material(m, "material " + std::to_string(id));
      AssertThrow(!data.plane_stress || dim == 2,
                  dealii::ExcMessage("Plane stress is a 2D model."));
      AssertThrow(settings.method != DirichletMethod::lagrange,
                  dealii::ExcMessage(
                    "Lagrange multipliers are not implemented for "
                    "elasticity; use constraints (fem, hybrid), nitsche or "
                    "penalty."));
      AssertThrow(settings.method != DirichletMethod::constraints ||
                    data.dirichlet_parts.empty() || space.has_boundary_dofs(),
                  dealii::ExcMessage(
                    "The space '" + space.name() +
                    "' has no boundary DoFs: impose displacements by penalty "
                    "or nitsche."));
      std::set<dealii::types::boundary_id> displacement_ids;
      for (const auto &[id, mask] : data.dirichlet_parts)
        {
          displacement_ids.insert(id);
          AssertThrow(mask.size() == dim,
                      dealii::ExcMessage("A component mask needs " +
                                         std::to_string(dim) + " entries."));
        }
      IO::check_boundary_ids(triangulation,
                             displacement_ids,
                             "The displacement boundary ids");
      IO::check_boundary_ids(triangulation,
                             data.traction_ids,
                             "The traction boundary ids");
      for (const auto *f :
           {data.body_force, data.dirichlet, data.traction, data.exact})
        AssertThrow(!f || f->n_components == dim,
                    dealii::ExcMessage("Elasticity needs vector data with " +
                                       std::to_string(dim) +
                                       " components (one expression per "
                                       "component, separated by ';')."));
      AssertThrow(data.dirichlet_parts.empty() || data.dirichlet,
                  dealii::ExcMessage(
                    "Displacement boundary parts are given but no "
                    "displacement data."));
      AssertThrow(!data.traction_from_exact || data.exact,
                  dealii::ExcMessage(
                    "Tractions from the exact solution need an exact "
                    "solution."));
    }



    template <int dim>
    std::pair<double, double>
    ElasticityProblem<dim>::lame(const dealii::types::material_id m) const
    {
      const auto  it = data.per_material.find(m);
      const auto &mat =
        it == data.per_material.end() ? data.material : it->second;
      const double E = mat.youngs_modulus, nu = mat.poisson_ratio;
      const double mu     = E / (2 * (1 + nu));
      double       lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
      if (data.plane_stress)
        lambda = 2 * lambda * mu / (lambda + 2 * mu);
      return {lambda, mu};
    }



    template <int dim>
    dealii::SymmetricTensor<2, dim>
    ElasticityProblem<dim>::stress(const dealii::Tensor<2, dim>    &grad_u,
                                   const dealii::types::material_id m) const
    {
      const auto [lambda, mu] = lame(m);
      const auto eps          = dealii::symmetrize(grad_u);
      return lambda * dealii::trace(eps) *
               dealii::unit_symmetric_tensor<dim>() +
             2 * mu * eps;
    }



    template <int dim>
    void
    ElasticityProblem<dim>::setup_system()
    {
      const auto n = dim * space.n_dofs();
      constraints.clear();
      if (settings.method == DirichletMethod::constraints)
        for (unsigned int c = 0; c < dim; ++c)
          {
            std::set<dealii::types::boundary_id> ids;
            for (const auto &[id, mask] : data.dirichlet_parts)
              if (mask[c])
                ids.insert(id);
            if (ids.empty())
              continue;
            // The scalar space's boundary constraints, lifted to component c.
            dealii::AffineConstraints<double> scalar;
            space.make_dirichlet_constraints(
              ids, ComponentOf<dim>(*data.dirichlet, c), scalar);
            for (const auto &line : scalar.get_lines())
              {
                const auto row = dim * line.index + c;
                constraints.add_line(row);
                for (const auto &[column, weight] : line.entries)
                  constraints.add_entry(row, dim * column + c, weight);
                constraints.set_inhomogeneity(row, line.inhomogeneity);
              }
          }
      constraints.close();

      std::vector<dealii::types::global_dof_index> vector_dofs;
      const auto                                   cell_system =
        [&](const cell_iterator &cell, auto &scalar_dofs, const auto &add) {
          space.get_dof_indices(cell, scalar_dofs);
          vector_dofs.resize(dim * scalar_dofs.size());
          for (unsigned int i = 0; i < scalar_dofs.size(); ++i)
            for (unsigned int c = 0; c < dim; ++c)
              vector_dofs[dim * i + c] = dim * scalar_dofs[i] + c;
          add(vector_dofs);
        };
      this->distribute_dofs(n, {}, cell_system);
      results.method = space.name();
    }



    template <int dim>
    void
    ElasticityProblem<dim>::assemble_system()
    {
      const dealii::QGauss<dim>     quadrature(n_q_cell);
      const dealii::QGauss<dim - 1> face_quadrature(n_q_cell);
      IO::Progress progress("  assembly", triangulation.n_active_cells());
      const bool   weak = settings.method != DirichletMethod::constraints;

      // What one WorkStream worker reuses from cell to cell.
      struct Scratch
      {
        Spaces::CellShapeData<dim>                   cd, fd;
        std::vector<dealii::Tensor<1, dim>>          test_gradients;
        dealii::FullMatrix<double>                   A;
        dealii::Vector<double>                       b, force, load, g;
        std::vector<dealii::types::global_dof_index> vector_dofs;
        Scratch()
            : force(dim)
            , load(dim)
            , g(dim)
        {}
      };
      // The local systems of one cell and its boundary faces; parts are
      // reused, the first n are valid.
      struct Copy
      {
        std::vector<dealii::FullMatrix<double>>                   A;
        std::vector<dealii::Vector<double>>                       b;
        std::vector<std::vector<dealii::types::global_dof_index>> dofs;
        unsigned int                                              n = 0;
      };

      const auto worker = [&](const cell_iterator &cell,
                              Scratch             &scratch,
                              Copy                &copy) {
        auto &cd             = scratch.cd;
        auto &fd             = scratch.fd;
        auto &test_gradients = scratch.test_gradients;
        auto &A              = scratch.A;
        auto &b              = scratch.b;
        auto &force          = scratch.force;
        auto &load           = scratch.load;
        auto &g              = scratch.g;
        auto &vector_dofs    = scratch.vector_dofs;
        copy.n               = 0;
        if (!partition.is_mine(cell->active_cell_index()))
          return;
        const auto lift = [&vector_dofs](const Spaces::CellShapeData<dim> &d) {
          vector_dofs.resize(dim * d.n_dofs());
          for (unsigned int i = 0; i < d.n_dofs(); ++i)
            for (unsigned int c = 0; c < dim; ++c)
              vector_dofs[dim * i + c] = dim * d.dofs[i] + c;
        };
        const auto emit = [&]() {
          if (copy.n == copy.A.size())
            {
              copy.A.emplace_back();
              copy.b.emplace_back();
              copy.dofs.emplace_back();
            }
          copy.A[copy.n]    = A;
          copy.b[copy.n]    = b;
          copy.dofs[copy.n] = vector_dofs;
          ++copy.n;
        };
        const auto [lambda, mu] = lame(cell->material_id());
        space.reinit(cell, quadrature, cd);
        const unsigned int n = cd.n_dofs();
        A.reinit(dim * n, dim * n);
        b.reinit(dim * n);
        // The (possibly VCI-corrected) test gradients.
        vci.corrected_gradients(cd, test_gradients);
        for (unsigned int q = 0; q < cd.n_points(); ++q)
          {
            const double JxW = cd.JxW[q];
            if (data.body_force)
              data.body_force->vector_value(cd.points[q], force);
            for (unsigned int i = 0; i < n; ++i)
              {
                const auto &gi = test_gradients[q * n + i];
                for (unsigned int j = 0; j < n; ++j)
                  {
                    const auto  &gj = cd.gradient(j, q);
                    const double gg = mu * (gi * gj);
                    for (unsigned int c = 0; c < dim; ++c)
                      for (unsigned int d = 0; d < dim; ++d)
                        A(dim * i + c, dim * j + d) +=
                          (lambda * gi[c] * gj[d] + mu * gi[d] * gj[c] +
                           (c == d ? gg : 0.)) *
                          JxW;
                  }
                if (data.body_force)
                  for (unsigned int c = 0; c < dim; ++c)
                    b(dim * i + c) += force[c] * cd.value(i, q) * JxW;
              }
          }
        lift(cd);
        emit();

        if (!cell->at_boundary())
          return;
        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->face(f)->at_boundary())
              continue;
            const auto id       = cell->face(f)->boundary_id();
            const bool traction = data.traction_ids.count(id) > 0 &&
                                  (data.traction || data.traction_from_exact);
            const auto dirichlet = data.dirichlet_parts.find(id);
            const bool weak_bc =
              weak && dirichlet != data.dirichlet_parts.end();
            if (!traction && !weak_bc)
              continue;
            space.reinit_face(cell, f, face_quadrature, fd);
            const unsigned int m = fd.n_dofs();
            A.reinit(dim * m, dim * m);
            b.reinit(dim * m);
            const double h    = cell->diameter() / std::sqrt(double(dim));
            const double beta = (settings.method == DirichletMethod::penalty
                                   ? settings.weak_dirichlet.penalty
                                   : settings.weak_dirichlet.nitsche) *
                                (lambda + 2 * mu) / h;
            for (unsigned int q = 0; q < fd.n_points(); ++q)
              {
                const auto  &x   = fd.points[q];
                const auto  &nq  = fd.normals[q];
                const double JxW = fd.JxW[q];
                if (traction)
                  {
                    if (data.traction_from_exact)
                      {
                        dealii::Tensor<2, dim> grad;
                        for (unsigned int c = 0; c < dim; ++c)
                          grad[c] = data.exact->gradient(x, c);
                        const auto t = stress(grad, cell->material_id()) * nq;
                        for (unsigned int c = 0; c < dim; ++c)
                          load[c] = t[c];
                      }
                    else
                      data.traction->vector_value(x, load);
                    for (unsigned int i = 0; i < m; ++i)
                      for (unsigned int c = 0; c < dim; ++c)
                        b(dim * i + c) += load[c] * fd.value(i, q) * JxW;
                    continue;
                  }
                const auto &mask = dirichlet->second;
                data.dirichlet->vector_value(x, g);
                const bool nitsche =
                  settings.method == DirichletMethod::nitsche;
                for (unsigned int i = 0; i < m; ++i)
                  {
                    const double phi_i = fd.value(i, q);
                    const auto  &gi    = fd.gradient(i, q);
                    for (unsigned int a = 0; a < dim; ++a)
                      {
                        double r = mask[a] ? beta * g[a] * phi_i : 0.;
                        if (nitsche)
                          for (unsigned int c = 0; c < dim; ++c)
                            if (mask[c])
                              r -=
                                g[c] * shape_traction(gi, nq, a, c, lambda, mu);
                        b(dim * i + a) += r * JxW;
                        for (unsigned int j = 0; j < m; ++j)
                          {
                            const double phi_j = fd.value(j, q);
                            const auto  &gj    = fd.gradient(j, q);
                            for (unsigned int bb = 0; bb < dim; ++bb)
                              {
                                double v = (a == bb && mask[a])
                                             ? beta * phi_i * phi_j
                                             : 0.;
                                if (nitsche)
                                  {
                                    if (mask[a])
                                      v -= phi_i * shape_traction(
                                                     gj, nq, bb, a, lambda, mu);
                                    if (mask[bb])
                                      v -= phi_j * shape_traction(
                                                     gi, nq, a, bb, lambda, mu);
                                  }
                                A(dim * i + a, dim * j + bb) += v * JxW;
                              }
                          }
                      }
                  }
              }
            lift(fd);
            emit();
          }
      };

      unsigned int done   = 0;
      const auto   copier = [&](const Copy &copy) {
        for (unsigned int p = 0; p < copy.n; ++p)
          constraints.distribute_local_to_global(
            copy.A[p], copy.b[p], copy.dofs[p], system_matrix, system_rhs);
        progress.update(++done);
      };
      Base::run_cell_loop(
        triangulation, settings.threads, worker, copier, Scratch(), Copy());
      system_matrix.compress(dealii::VectorOperation::add);
      system_rhs.compress(dealii::VectorOperation::add);
      record_space_quality(space.max_condition_number(),
                           space.min_covering_particles(),
                           partition.comm(),
                           results);
    }



    template <int dim>
    void
    ElasticityProblem<dim>::compute_errors()
    {
      const dealii::QGauss<dim>     quadrature(n_q_cell + 2);
      const dealii::QGauss<dim - 1> face_quadrature(8);
      struct Scratch
      {
        Spaces::CellShapeData<dim> cd;
        dealii::Vector<double>     exact_value{dim}, g{dim};
      };
      // One cell's share; the copier adds the shares in cell order, so the
      // errors do not depend on the number of threads.
      struct Share
      {
        double       l2 = 0, h1 = 0, energy = 0, boundary = 0;
        unsigned int zone = 0;
      };
      Share                 total;
      std::array<double, 3> l2_by_zone{{0, 0, 0}}, h1_by_zone{{0, 0, 0}};
      const auto            worker =
        [&](const cell_iterator &cell, Scratch &scratch, Share &share) {
          share    = Share();
          auto &cd = scratch.cd;
          if (!partition.is_mine(cell->active_cell_index()))
            return;
          share.zone = static_cast<unsigned int>(space.zone(cell));
          if (data.exact)
            {
              space.reinit(cell, quadrature, cd);
              for (unsigned int q = 0; q < cd.n_points(); ++q)
                {
                  dealii::Tensor<1, dim> u;
                  dealii::Tensor<2, dim> grad;
                  for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                    for (unsigned int c = 0; c < dim; ++c)
                      {
                        const double coefficient =
                          solution_vector[dim * cd.dofs[i] + c];
                        u[c] += coefficient * cd.value(i, q);
                        grad[c] += coefficient * cd.gradient(i, q);
                      }
                  const auto &x = cd.points[q];
                  data.exact->vector_value(x, scratch.exact_value);
                  for (unsigned int c = 0; c < dim; ++c)
                    {
                      u[c] -= scratch.exact_value[c];
                      grad[c] -= data.exact->gradient(x, c);
                    }
                  share.l2 += u.norm_square() * cd.JxW[q];
                  share.h1 += grad.norm_square() * cd.JxW[q];
                  share.energy +=
                    dealii::scalar_product(stress(grad, cell->material_id()),
                                           dealii::symmetrize(grad)) *
                    cd.JxW[q];
                }
            }
          if (!cell->at_boundary())
            return;
          for (const unsigned int f : cell->face_indices())
            {
              if (!cell->face(f)->at_boundary())
                continue;
              const auto part =
                data.dirichlet_parts.find(cell->face(f)->boundary_id());
              if (part == data.dirichlet_parts.end())
                continue;
              space.reinit_face(cell, f, face_quadrature, cd);
              for (unsigned int q = 0; q < cd.n_points(); ++q)
                {
                  data.dirichlet->vector_value(cd.points[q], scratch.g);
                  for (unsigned int c = 0; c < dim; ++c)
                    if (part->second[c])
                      {
                        double u = 0;
                        for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                          u += solution_vector[dim * cd.dofs[i] + c] *
                               cd.value(i, q);
                        share.boundary =
                          std::max(share.boundary, std::abs(u - scratch.g[c]));
                      }
                }
            }
        };
      const auto copier = [&](const Share &share) {
        total.l2 += share.l2;
        total.h1 += share.h1;
        total.energy += share.energy;
        total.boundary = std::max(total.boundary, share.boundary);
        l2_by_zone[share.zone] += share.l2;
        h1_by_zone[share.zone] += share.h1;
      };
      Base::run_cell_loop(
        triangulation, settings.threads, worker, copier, Scratch(), Share());
      double l2 = total.l2, h1 = total.h1, energy = total.energy,
             boundary = total.boundary;
      if (partition.size() > 1)
        {
          l2       = dealii::Utilities::MPI::sum(l2, partition.comm());
          h1       = dealii::Utilities::MPI::sum(h1, partition.comm());
          energy   = dealii::Utilities::MPI::sum(energy, partition.comm());
          boundary = dealii::Utilities::MPI::max(boundary, partition.comm());
          for (unsigned int z = 0; z < 3; ++z)
            {
              l2_by_zone[z] =
                dealii::Utilities::MPI::sum(l2_by_zone[z], partition.comm());
              h1_by_zone[z] =
                dealii::Utilities::MPI::sum(h1_by_zone[z], partition.comm());
            }
        }
      results.l2           = std::sqrt(l2);
      results.h1           = std::sqrt(h1);
      results.energy       = std::sqrt(energy);
      results.boundary_max = boundary;
      for (unsigned int z = 0; z < 3; ++z)
        {
          results.l2_by_zone[z] = std::sqrt(l2_by_zone[z]);
          results.h1_by_zone[z] = std::sqrt(h1_by_zone[z]);
        }
    }



    template class ElasticityProblem<1>;
    template class ElasticityProblem<2>;
    template class ElasticityProblem<3>;
  } // namespace Physics
} // namespace meshblend
