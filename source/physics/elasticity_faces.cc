#include <deal.II/base/quadrature_lib.h>

#include <meshblend/boundary/face_terms.h>
#include <meshblend/boundary/projected_flux_penalty.h>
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
      // Under the augmented Lagrangian the projected terms take r for
      // lambda (its face multipliers hold the rest).
      const double r = augmented.penalty(lambda, mu);
      // Under Nitsche the block holds lambda's whole part, the completed
      // square of its projected terms (add_projected_block()); the
      // penalty's lambda share stays on the faces.
      const bool projected_faces =
        projection && settings.method != DirichletMethod::nitsche;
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
          if (weak_bc && projected_faces)
            extend_face_data(projected_dofs, fd);
          auto &face = systems.next(dim * fd.n_dofs());
          if (weak_bc && projected_faces)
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
              Boundary::IsotropicTraction{projected_faces ? r
                                          : projection    ? 0.
                                                          : lambda,
                                          mu,
                                          projected_faces ? &divergence
                                                          : nullptr,
                                          patches.degree()},
              dirichlet->second,
              *data.dirichlet,
              face.A,
              face.b);
          LinearAlgebra::interleaved_dofs(fd.dofs, dim, face.dofs);
        }
    }



    template <int dim>
    DirichletFaceMoments
    ElasticityProblem<dim>::dirichlet_face_moments(
      const std::vector<cell_iterator>                   &cells,
      const std::vector<dealii::types::global_dof_index> &projected_dofs,
      const DilatationProjection<dim>                    &projection,
      Spaces::CellShapeData<dim>                         &fd) const
    {
      return Physics::dirichlet_face_moments(
        space, cells, projected_dofs, projection, dirichlet_faces(), fd);
    }



    template <int dim>
    DirichletFaces<dim>
    ElasticityProblem<dim>::dirichlet_faces() const
    {
      DirichletFaces<dim> faces;
      faces.parts   = &data.dirichlet_parts;
      faces.values  = data.dirichlet;
      faces.nitsche = settings.method == DirichletMethod::nitsche;
      faces.penalty = settings.weak_dirichlet.penalty;
      faces.face_quadrature =
        [this](
          const cell_iterator &cell) -> const dealii::Quadrature<dim - 1> & {
        return integration.face_quadrature(cell);
      };
      return faces;
    }



    template <int dim>
    bool
    ElasticityProblem<dim>::add_projected_block(
      const unsigned int                                  index,
      const std::vector<cell_iterator>                   &cells,
      const std::vector<dealii::types::global_dof_index> &projected_dofs,
      const std::vector<dealii::types::global_dof_index> &vector_dofs,
      const DilatationProjection<dim>                    &projection,
      Spaces::CellShapeData<dim>                         &fd,
      const double                                        lambda,
      const double                                        r,
      LocalSystems                                       &systems)
    {
      const bool nitsche = settings.method == DirichletMethod::nitsche;
      const bool penalty = settings.method == DirichletMethod::penalty &&
                           augmented.settings().enabled && r < lambda;
      const auto faces =
        nitsche || penalty
          ? dirichlet_face_moments(cells, projected_dofs, projection, fd)
          : DirichletFaceMoments();
      if (faces.empty())
        {
          augmented.set_block(index, vector_dofs, projection, lambda, r);
          return false;
        }
      std::vector<dealii::types::global_dof_index> dofs;
      LinearAlgebra::interleaved_dofs(faces.dofs, dim, dofs);
      if (penalty)
        {
          // lambda's penalty share stays on the faces; the augmented
          // Lagrangian holds it in a multiplier of its own.
          augmented.set_block_with_penalty_faces(
            index,
            dofs,
            projection.projected_trial_coefficients(),
            projection.test_moment_matrix(),
            faces,
            lambda,
            r);
          return false;
        }
      const auto divergence =
        corrected_divergence(projection.projected_trial_coefficients(),
                             projection.test_moment_matrix(),
                             projection.moment_matrix_inverse(),
                             faces);
      auto &block = systems.next(dofs.size());
      add_corrected_volumetric(r, divergence, block.A, block.b);
      block.dofs = dofs;
      augmented.set_block(
        index, dofs, divergence.X, divergence.Y, divergence.x_g, lambda, r);
      return true;
    }



    template <int dim>
    void
    ElasticityProblem<dim>::add_volumetric_block(
      const cell_iterator                                &cell,
      const std::vector<dealii::types::global_dof_index> &cell_dofs,
      const PatchShapeData<dim>                          *patch,
      LocalSystems::Part                                 &part,
      const DilatationProjection<dim>                    &projection,
      Spaces::CellShapeData<dim>                         &fd,
      const double                                        lambda,
      const double                                        r,
      LocalSystems                                       &systems)
    {
      if (!patch)
        {
          if (!add_projected_block(cell->active_cell_index(),
                                   {cell},
                                   cell_dofs,
                                   part.dofs,
                                   projection,
                                   fd,
                                   lambda,
                                   r,
                                   systems))
            projection.add_volumetric_matrix(r, part.A);
          return;
        }
      std::vector<dealii::types::global_dof_index> vector_dofs;
      LinearAlgebra::interleaved_dofs(patch->dofs, dim, vector_dofs);
      if (!add_projected_block(cell->active_cell_index(),
                               patch->cells,
                               patch->dofs,
                               vector_dofs,
                               projection,
                               fd,
                               lambda,
                               r,
                               systems))
        {
          auto &whole = systems.next(vector_dofs.size());
          projection.add_volumetric_matrix(r, whole.A);
          whole.dofs = vector_dofs;
        }
    }



#define MESHBLEND_INSTANTIATE(dim)                                       \
  template void ElasticityProblem<dim>::assemble_faces(                  \
    const cell_iterator &,                                               \
    const std::vector<dealii::types::global_dof_index> &,                \
    const DilatationProjection<dim> *,                                   \
    Spaces::CellShapeData<dim> &,                                        \
    LocalSystems &) const;                                               \
  template DirichletFaceMoments                                          \
  ElasticityProblem<dim>::dirichlet_face_moments(                        \
    const std::vector<cell_iterator> &,                                  \
    const std::vector<dealii::types::global_dof_index> &,                \
    const DilatationProjection<dim> &,                                   \
    Spaces::CellShapeData<dim> &) const;                                 \
  template DirichletFaces<dim> ElasticityProblem<dim>::dirichlet_faces() \
    const;                                                               \
  template bool ElasticityProblem<dim>::add_projected_block(             \
    unsigned int,                                                        \
    const std::vector<cell_iterator> &,                                  \
    const std::vector<dealii::types::global_dof_index> &,                \
    const std::vector<dealii::types::global_dof_index> &,                \
    const DilatationProjection<dim> &,                                   \
    Spaces::CellShapeData<dim> &,                                        \
    double,                                                              \
    double,                                                              \
    LocalSystems &);                                                     \
  template void ElasticityProblem<dim>::add_volumetric_block(            \
    const cell_iterator &,                                               \
    const std::vector<dealii::types::global_dof_index> &,                \
    const PatchShapeData<dim> *,                                         \
    LocalSystems::Part &,                                                \
    const DilatationProjection<dim> &,                                   \
    Spaces::CellShapeData<dim> &,                                        \
    double,                                                              \
    double,                                                              \
    LocalSystems &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
