#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>

#include <meshblend/base/cell_loop.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/dof_distribution.h>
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
      // Multipliers are numbered after the space's DoFs, one per Dirichlet
      // boundary face, in the order of the cell loop (assembly repeats it).
      dealii::types::global_dof_index n_multipliers = 0;
      first_multiplier.clear();
      if (settings.method == DirichletMethod::lagrange)
        {
          first_multiplier.resize(triangulation.n_active_cells());
          for (const auto &cell : triangulation.active_cell_iterators())
            {
              first_multiplier[cell->active_cell_index()] =
                space.n_dofs() + n_multipliers;
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    is_dirichlet(cell->face(f)->boundary_id()))
                  ++n_multipliers;
            }
        }
      const auto n = space.n_dofs() + n_multipliers;
      constraints.clear();
      if (settings.method == DirichletMethod::constraints &&
          !data.dirichlet_ids.empty())
        space.make_dirichlet_constraints(data.dirichlet_ids,
                                         *data.dirichlet,
                                         constraints);
      constraints.close();

      // The local systems of a cell: its own, and with multipliers one per
      // Dirichlet face with that face's multiplier (numbered in cell order).
      std::vector<unsigned int> multiplier_home;
      const auto                cell_systems =
        [&](const cell_iterator &cell, auto &dofs, const auto &add) {
          space.get_dof_indices(cell, dofs);
          add(dofs);
          if (n_multipliers == 0)
            return;
          auto multiplier = first_multiplier[cell->active_cell_index()];
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                is_dirichlet(cell->face(f)->boundary_id()))
              {
                space.get_dof_indices(cell, dofs);
                dofs.push_back(multiplier++);
                add(dofs);
              }
        };
      for (const auto &cell : triangulation.active_cell_iterators())
        if (n_multipliers > 0)
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                is_dirichlet(cell->face(f)->boundary_id()))
              multiplier_home.push_back(cell->active_cell_index());

      this->distribute_dofs(n, multiplier_home, cell_systems);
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
      };

      /// The local systems of one cell: the cell's own and its boundary
      /// faces'. Parts are reused; only the first n_parts are valid.
      struct AssemblyCopy
      {
        struct Part
        {
          dealii::FullMatrix<double>                   A;
          dealii::Vector<double>                       b;
          std::vector<dealii::types::global_dof_index> dofs;
        };
        std::vector<Part> parts;
        unsigned int      n_parts = 0;

        Part &
        next(const unsigned int n)
        {
          if (n_parts == parts.size())
            parts.emplace_back();
          Part &p = parts[n_parts++];
          p.A.reinit(n, n);
          p.b.reinit(n);
          return p;
        }
      };
    } // namespace internal

    using internal::AssemblyCopy;
    using internal::AssemblyScratch;



    template <int dim>
    void
    DiffusionProblem<dim>::assemble_cell(const cell_iterator  &cell,
                                         AssemblyScratch<dim> &scratch,
                                         AssemblyCopy         &copy) const
    {
      const dealii::QGauss<dim>     quadrature(n_q_cell);
      const dealii::QGauss<dim - 1> face_quadrature(n_q_cell);
      auto                         &cd = scratch.cd;
      auto                         &fd = scratch.fd;
      copy.n_parts                     = 0;

      space.reinit(cell, quadrature, cd);
      const unsigned int n    = cd.n_dofs();
      auto              &part = copy.next(n);
      auto              &A    = part.A;
      auto              &b    = part.b;
      part.dofs               = cd.dofs;
      // The test gradients: VCI-corrected ones make the matrix
      // non-symmetric; without VCI only the lower triangle is summed and
      // then mirrored.
      const bool  symmetric = !vci.active();
      const auto *test      = &cd.gradients;
      if (!symmetric)
        {
          vci.corrected_gradients(cd, scratch.test_gradients);
          test = &scratch.test_gradients;
        }
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          const auto  &x  = cd.points[q];
          const double k  = kappa(x, cell->material_id()) * cd.JxW[q];
          const double c  = reaction(x, cell->material_id()) * cd.JxW[q];
          const double fx = data.source ? data.source->value(x) * cd.JxW[q] : 0;
          const dealii::Tensor<1, dim> *grad      = &cd.gradients[q * n];
          const dealii::Tensor<1, dim> *grad_test = &(*test)[q * n];
          const double                 *phi       = &cd.values[q * n];
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int           j_end    = symmetric ? i + 1 : n;
              const dealii::Tensor<1, dim> k_grad_i = k * grad_test[i];
              double                      *row      = &A(i, 0);
              if (c != 0.)
                {
                  const double c_phi_i = c * phi[i];
                  for (unsigned int j = 0; j < j_end; ++j)
                    row[j] += k_grad_i * grad[j] + c_phi_i * phi[j];
                }
              else
                for (unsigned int j = 0; j < j_end; ++j)
                  row[j] += k_grad_i * grad[j];
              b(i) += fx * phi[i];
            }
        }
      if (symmetric)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < i; ++j)
            A(j, i) = A(i, j);

      if (!cell->at_boundary())
        return;
      auto next_multiplier = settings.method == DirichletMethod::lagrange
                               ? first_multiplier[cell->active_cell_index()]
                               : 0;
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
          const bool lagrange =
            weak_bc && settings.method == DirichletMethod::lagrange;
          // With multipliers the face's local system gets one more row
          // and column: the multiplier of this face, numbered in cell order
          // by setup_system().
          const unsigned int n_shape = fd.n_dofs();
          const unsigned int m       = lagrange ? n_shape + 1 : n_shape;
          auto              &face    = copy.next(m);
          auto              &Af      = face.A;
          auto              &bf      = face.b;
          face.dofs                  = fd.dofs;
          if (lagrange)
            face.dofs.push_back(next_multiplier++);
          const double h = cell->diameter() / std::sqrt(double(dim));
          for (unsigned int q = 0; q < fd.n_points(); ++q)
            {
              const auto  &x   = fd.points[q];
              const double JxW = fd.JxW[q];
              if (neumann)
                {
                  const double hx = data.neumann->value(x) * JxW;
                  for (unsigned int i = 0; i < n_shape; ++i)
                    bf(i) += hx * fd.value(i, q);
                  continue;
                }
              const double g = data.dirichlet->value(x);
              if (lagrange)
                {
                  for (unsigned int i = 0; i < n_shape; ++i)
                    {
                      const double phi_i = fd.value(i, q);
                      Af(i, m - 1) += phi_i * JxW;
                      Af(m - 1, i) += phi_i * JxW;
                    }
                  bf(m - 1) += g * JxW;
                  continue;
                }
              const double k    = kappa(x, cell->material_id());
              const double beta = (settings.method == DirichletMethod::penalty
                                     ? settings.weak_dirichlet.penalty
                                     : settings.weak_dirichlet.nitsche) *
                                  k / h;
              for (unsigned int i = 0; i < m; ++i)
                {
                  const double phi_i = fd.value(i, q);
                  const double dn_i  = k * (fd.gradient(i, q) * fd.normals[q]);
                  for (unsigned int j = 0; j < m; ++j)
                    {
                      const double phi_j = fd.value(j, q);
                      double       a     = beta * phi_i * phi_j;
                      if (settings.method == DirichletMethod::nitsche)
                        a -= dn_i * phi_j +
                             k * (fd.gradient(j, q) * fd.normals[q]) * phi_i;
                      Af(i, j) += a * JxW;
                    }
                  double r = beta * g * phi_i;
                  if (settings.method == DirichletMethod::nitsche)
                    r -= dn_i * g;
                  bf(i) += r * JxW;
                }
            }
        }
    }



    template <int dim>
    void
    DiffusionProblem<dim>::assemble_system()
    {
      IO::Progress progress("  assembly", triangulation.n_active_cells());
      unsigned int done   = 0;
      const auto   copier = [&](const AssemblyCopy &copy) {
        for (unsigned int p = 0; p < copy.n_parts; ++p)
          constraints.distribute_local_to_global(copy.parts[p].A,
                                                 copy.parts[p].b,
                                                 copy.parts[p].dofs,
                                                 system_matrix,
                                                 system_rhs);
        progress.update(++done);
      };
      const auto worker = [this](const cell_iterator  &cell,
                                 AssemblyScratch<dim> &scratch,
                                 AssemblyCopy         &copy) {
        copy.n_parts = 0;
        if (partition.is_mine(cell->active_cell_index()))
          assemble_cell(cell, scratch, copy);
      };
      Base::run_cell_loop(triangulation,
                          settings.threads,
                          worker,
                          copier,
                          AssemblyScratch<dim>(),
                          AssemblyCopy());
      system_matrix.compress(dealii::VectorOperation::add);
      system_rhs.compress(dealii::VectorOperation::add);
      record_space_quality(space.max_condition_number(),
                           space.min_covering_particles(),
                           partition.comm(),
                           results);
    }



    template <int dim>
    void
    DiffusionProblem<dim>::compute_errors()
    {
      const dealii::QGauss<dim> quadrature(n_q_cell + 2);
      // The boundary error is sampled at the same points for every method,
      // so that methods of one degree can be compared point by point.
      const dealii::QGauss<dim - 1> face_quadrature(8);
      // One cell's share; the copier adds the shares in cell order, so the
      // errors do not depend on the number of threads.
      struct Share
      {
        double       l2 = 0, h1 = 0, energy = 0, boundary = 0;
        unsigned int zone   = 0;
        double       u_min  = std::numeric_limits<double>::max();
        double       u_max  = -std::numeric_limits<double>::max();
        double       uh_min = std::numeric_limits<double>::max();
        double       uh_max = -std::numeric_limits<double>::max();
      };
      Share                 total;
      std::array<double, 3> l2_by_zone{{0, 0, 0}}, h1_by_zone{{0, 0, 0}};
      const auto            worker = [&](const cell_iterator        &cell,
                              Spaces::CellShapeData<dim> &cd,
                              Share                      &share) {
        share = Share();
        if (!partition.is_mine(cell->active_cell_index()))
          return;
        share.zone = static_cast<unsigned int>(space.zone(cell));
        if (data.exact)
          {
            space.reinit(cell, quadrature, cd);
            for (unsigned int q = 0; q < cd.n_points(); ++q)
              {
                double                 u = 0;
                dealii::Tensor<1, dim> grad;
                for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                  {
                    u += solution_vector[cd.dofs[i]] * cd.value(i, q);
                    grad += solution_vector[cd.dofs[i]] * cd.gradient(i, q);
                  }
                const auto  &x       = cd.points[q];
                const double exact_u = data.exact->value(x);
                const double e       = u - exact_u;
                share.u_min  = std::min(share.u_min, exact_u);
                share.u_max  = std::max(share.u_max, exact_u);
                share.uh_min = std::min(share.uh_min, u);
                share.uh_max = std::max(share.uh_max, u);
                const double e2 =
                  (grad - data.exact->gradient(x)).norm_square();
                share.l2 += e * e * cd.JxW[q];
                share.h1 += e2 * cd.JxW[q];
                share.energy += (kappa(x, cell->material_id()) * e2 +
                                 reaction(x, cell->material_id()) * e * e) *
                                cd.JxW[q];
              }
          }
        if (!cell->at_boundary())
          return;
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              is_dirichlet(cell->face(f)->boundary_id()))
            {
              space.reinit_face(cell, f, face_quadrature, cd);
              for (unsigned int q = 0; q < cd.n_points(); ++q)
                {
                  double u = 0;
                  for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                    u += solution_vector[cd.dofs[i]] * cd.value(i, q);
                  const double g = data.dirichlet->value(cd.points[q]);
                  share.boundary = std::max(share.boundary, std::abs(u - g));
                  // The range of u includes its boundary values: a layer's
                  // extreme sits on the boundary, between Gauss points.
                  share.u_min = std::min(share.u_min, g);
                  share.u_max = std::max(share.u_max, g);
                }
            }
      };
      const auto copier = [&](const Share &share) {
        total.l2 += share.l2;
        total.h1 += share.h1;
        l2_by_zone[share.zone] += share.l2;
        h1_by_zone[share.zone] += share.h1;
        total.energy += share.energy;
        total.boundary = std::max(total.boundary, share.boundary);
        total.u_min    = std::min(total.u_min, share.u_min);
        total.u_max    = std::max(total.u_max, share.u_max);
        total.uh_min   = std::min(total.uh_min, share.uh_min);
        total.uh_max   = std::max(total.uh_max, share.uh_max);
      };
      Base::run_cell_loop(triangulation,
                          settings.threads,
                          worker,
                          copier,
                          Spaces::CellShapeData<dim>(),
                          Share());
      double l2 = total.l2, h1 = total.h1, energy = total.energy;
      double boundary = total.boundary, u_min = total.u_min,
             u_max = total.u_max, uh_min = total.uh_min, uh_max = total.uh_max;
      if (partition.size() > 1)
        {
          const MPI_Comm comm = partition.comm();
          l2                  = dealii::Utilities::MPI::sum(l2, comm);
          for (unsigned int z = 0; z < 3; ++z)
            {
              l2_by_zone[z] = dealii::Utilities::MPI::sum(l2_by_zone[z], comm);
              h1_by_zone[z] = dealii::Utilities::MPI::sum(h1_by_zone[z], comm);
            }
          h1       = dealii::Utilities::MPI::sum(h1, comm);
          energy   = dealii::Utilities::MPI::sum(energy, comm);
          boundary = dealii::Utilities::MPI::max(boundary, comm);
          u_max    = dealii::Utilities::MPI::max(u_max, comm);
          uh_max   = dealii::Utilities::MPI::max(uh_max, comm);
          u_min    = dealii::Utilities::MPI::min(u_min, comm);
          uh_min   = dealii::Utilities::MPI::min(uh_min, comm);
        }
      results.l2     = std::sqrt(l2);
      results.h1     = std::sqrt(h1);
      results.energy = std::sqrt(energy);
      for (unsigned int z = 0; z < 3; ++z)
        {
          results.l2_by_zone[z] = std::sqrt(l2_by_zone[z]);
          results.h1_by_zone[z] = std::sqrt(h1_by_zone[z]);
        }
      results.boundary_max = boundary;
      results.overshoot =
        data.exact ? std::max({0., uh_max - u_max, u_min - uh_min}) : 0.;
    }



    template <int dim>
    DiffusionResults
    DiffusionProblem<dim>::assemble_only()
    {
      dealii::TimerOutput timer(MPI_COMM_WORLD,
                                std::cout,
                                dealii::TimerOutput::never,
                                dealii::TimerOutput::wall_times);
      this->set_up_and_assemble(timer);
      record_seconds(timer, space.phase_seconds(), results);
      return results;
    }



    template class DiffusionProblem<1>;
    template class DiffusionProblem<2>;
    template class DiffusionProblem<3>;
  } // namespace Physics
} // namespace meshblend
