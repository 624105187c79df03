#include <deal.II/base/quadrature_lib.h>

#include <meshblend/boundary/face_terms.h>
#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/physics/elasticity_problem.h>

#include <algorithm>

// The boundary faces of the elasticity problem: tractions, and penalty or
// Nitsche displacements, those of the projected operator under B-bar.

namespace meshblend
{
  namespace Physics
  {
    namespace
    {
      /**
       * The face data @p fd extended by the functions of the projection
       * (@p projected_dofs) that are not among the face's, with zero values
       * and gradients at the face points: their Pi div does not vanish on
       * the face when the projection runs over a patch, so the projected
       * Nitsche terms couple them with the face's functions.
       */
      template <int dim>
      void
      extend_face_data(
        const std::vector<dealii::types::global_dof_index> &projected_dofs,
        Spaces::CellShapeData<dim>                         &fd)
      {
        std::vector<dealii::types::global_dof_index> extra;
        for (const auto i : projected_dofs)
          if (std::find(fd.dofs.begin(), fd.dofs.end(), i) == fd.dofs.end())
            extra.push_back(i);
        if (extra.empty())
          return;
        const unsigned int  m = fd.n_dofs(), n = m + extra.size();
        std::vector<double> values(n * fd.n_points(), 0.);
        std::vector<dealii::Tensor<1, dim>> gradients(n * fd.n_points());
        for (unsigned int q = 0; q < fd.n_points(); ++q)
          for (unsigned int i = 0; i < m; ++i)
            {
              values[q * n + i]    = fd.value(i, q);
              gradients[q * n + i] = fd.gradient(i, q);
            }
        fd.values.swap(values);
        fd.gradients.swap(gradients);
        fd.hessians.clear();
        fd.dofs.insert(fd.dofs.end(), extra.begin(), extra.end());
      }

      /// Pi div of every face function (i, d) at the face points, in the
      /// layout of Boundary::IsotropicTraction: the face's functions are
      /// found in the projection's list by global index (a function that
      /// reaches the face but none of the cell's points has Pi div = 0
      /// there).
      template <int dim>
      void
      projected_face_divergence(
        const std::vector<dealii::types::global_dof_index> &projected_dofs,
        const DilatationProjection<dim>                    &projection,
        const Spaces::CellShapeData<dim>                   &fd,
        std::vector<double>                                &divergence)
      {
        const unsigned int        m = fd.n_dofs();
        std::vector<unsigned int> in_cell(m);
        for (unsigned int i = 0; i < m; ++i)
          in_cell[i] = std::find(projected_dofs.begin(),
                                 projected_dofs.end(),
                                 fd.dofs[i]) -
                       projected_dofs.begin();
        divergence.resize(fd.n_points() * m * dim);
        for (unsigned int q = 0; q < fd.n_points(); ++q)
          for (unsigned int i = 0; i < m; ++i)
            for (unsigned int d = 0; d < dim; ++d)
              divergence[(q * m + i) * dim + d] =
                projection.projected_divergence(fd.points[q], in_cell[i], d);
      }

    } // namespace



    template <int dim>
    void
    ElasticityProblem<dim>::assemble_faces(
      const cell_iterator                                &cell,
      const std::vector<dealii::types::global_dof_index> &projected_dofs,
      const DilatationProjection<dim>                    *projection,
      Spaces::CellShapeData<dim>                         &fd,
      LocalSystems                                       &systems) const
    {
      std::vector<double> divergence;
      const auto         &face_quadrature = integration.face_quadrature(cell);
      const bool weak         = settings.method != DirichletMethod::constraints;
      const auto [lambda, mu] = lame(cell->material_id());
      // sigma(u) n on a traction face: given, or that of the exact solution.
      const auto load = [&](const dealii::Point<dim>     &x,
                            const dealii::Tensor<1, dim> &n,
                            dealii::Vector<double>       &t) {
        if (!data.traction_from_exact)
          {
            data.traction->vector_value(x, t);
            return;
          }
        dealii::Tensor<2, dim> grad;
        for (unsigned int c = 0; c < dim; ++c)
          grad[c] = data.exact->gradient(x, c);
        const auto sigma_n = stress(grad, cell->material_id()) * n;
        for (unsigned int c = 0; c < dim; ++c)
          t[c] = sigma_n[c];
      };
      for (const unsigned int f : cell->face_indices())
        {
          if (!cell->face(f)->at_boundary())
            continue;
          const auto id       = cell->face(f)->boundary_id();
          const bool traction = data.traction_ids.count(id) > 0 &&
                                (data.traction || data.traction_from_exact);
          const auto dirichlet = data.dirichlet_parts.find(id);
          const bool weak_bc = weak && dirichlet != data.dirichlet_parts.end();
          if (!traction && !weak_bc)
            continue;
          space.reinit_face(cell, f, face_quadrature, fd);
          if (weak_bc && projection)
            extend_face_data(projected_dofs, fd);
          auto &face = systems.next(dim * fd.n_dofs());
          if (weak_bc && projection)
            projected_face_divergence(projected_dofs,
                                      *projection,
                                      fd,
                                      divergence);
          if (traction)
            Boundary::add_natural<dim>(fd, load, face.b);
          else
            Boundary::add_weak_dirichlet(
              fd,
              settings.method,
              settings.weak_dirichlet,
              Boundary::penalty_length<dim>(cell),
              Boundary::IsotropicTraction{lambda,
                                          mu,
                                          projection ? &divergence : nullptr,
                                          patches.degree()},
              dirichlet->second,
              *data.dirichlet,
              face.A,
              face.b);
          LinearAlgebra::interleaved_dofs(fd.dofs, dim, face.dofs);
        }
    }



#define MESHBLEND_INSTANTIATE(dim)                        \
  template void ElasticityProblem<dim>::assemble_faces(   \
    const cell_iterator &,                                \
    const std::vector<dealii::types::global_dof_index> &, \
    const DilatationProjection<dim> *,                    \
    Spaces::CellShapeData<dim> &,                         \
    LocalSystems &) const;
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
