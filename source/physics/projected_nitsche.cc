#include <deal.II/base/exceptions.h>

#include <meshblend/boundary/face_terms.h>
#include <meshblend/boundary/projected_flux_penalty.h>
#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/physics/projected_nitsche.h>

#include <algorithm>

namespace meshblend
{
  namespace Physics
  {
    CorrectedDivergence
    corrected_divergence(const dealii::FullMatrix<double> &D,
                         const dealii::FullMatrix<double> &G_v,
                         const dealii::FullMatrix<double> &M_inverse,
                         const DirichletFaceMoments       &faces)
    {
      const unsigned int n_b = D.m(), n_w = faces.w.size(), n_projected = D.n();
      Assert(G_v.m() == n_b && G_v.n() == n_projected && M_inverse.m() == n_b,
             dealii::ExcInternalError());
      const unsigned int n = n_w > 0 ? faces.w.front().size() : n_projected;
      // E = T w and e_g = T w(g).
      dealii::FullMatrix<double> E(n_b, n);
      std::vector<double>        e_g(n_b, 0.);
      for (unsigned int a = 0; a < n_w; ++a)
        {
          Assert(faces.w[a].size() == n && faces.T[a].size() == n_b,
                 dealii::ExcInternalError());
          for (unsigned int k = 0; k < n_b; ++k)
            {
              const double t = faces.T[a][k];
              if (t == 0)
                continue;
              e_g[k] += t * faces.w_g[a];
              for (unsigned int j = 0; j < n; ++j)
                E(k, j) += t * faces.w[a][j];
            }
        }
      CorrectedDivergence result;
      result.Y.reinit(n_b, n);
      for (unsigned int k = 0; k < n_b; ++k)
        for (unsigned int j = 0; j < n; ++j)
          result.Y(k, j) = (j < n_projected ? G_v(k, j) : 0.) - E(k, j);
      dealii::FullMatrix<double> ME(n_b, n);
      M_inverse.mmult(ME, E);
      result.X.reinit(n_b, n);
      result.x_g.assign(n_b, 0.);
      for (unsigned int k = 0; k < n_b; ++k)
        {
          for (unsigned int j = 0; j < n; ++j)
            result.X(k, j) = (j < n_projected ? D(k, j) : 0.) - ME(k, j);
          for (unsigned int l = 0; l < n_b; ++l)
            result.x_g[k] -= M_inverse(k, l) * e_g[l];
        }
      return result;
    }



    void
    add_corrected_volumetric(const double                lambda,
                             const CorrectedDivergence  &divergence,
                             dealii::FullMatrix<double> &A,
                             dealii::Vector<double>     &b)
    {
      const auto        &X = divergence.X, &Y = divergence.Y;
      const unsigned int n_b = X.m(), n = X.n();
      Assert(A.m() == n && A.n() == n && b.size() == n,
             dealii::ExcInternalError());
      for (unsigned int a = 0; a < n; ++a)
        for (unsigned int k = 0; k < n_b; ++k)
          {
            const double t = lambda * Y(k, a);
            if (t == 0)
              continue;
            b(a) += t * divergence.x_g[k];
            for (unsigned int c = 0; c < n; ++c)
              A(a, c) += t * X(k, c);
          }
    }



    template <int dim>
    DirichletFaceMoments
    dirichlet_face_moments(
      const Spaces::ApproximationSpace<dim> &space,
      const std::vector<
        typename dealii::Triangulation<dim>::active_cell_iterator> &cells,
      const std::vector<dealii::types::global_dof_index> &projected_dofs,
      const DilatationProjection<dim>                    &projection,
      const DirichletFaces<dim>                          &faces_data,
      Spaces::CellShapeData<dim>                         &fd)
    {
      const bool           nitsche = faces_data.nitsche;
      const unsigned int   n_b = projection.projected_trial_coefficients().m();
      DirichletFaceMoments faces;
      faces.dofs = projected_dofs;
      std::vector<double>    q;
      dealii::Vector<double> g(dim);
      for (const auto &cell : cells)
        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->face(f)->at_boundary())
              continue;
            const auto dirichlet =
              faces_data.parts->find(cell->face(f)->boundary_id());
            if (dirichlet == faces_data.parts->end())
              continue;
            const auto &mask = dirichlet->second;
            space.reinit_face(cell, f, faces_data.face_quadrature(cell), fd);
            std::vector<unsigned int> in_block(fd.n_dofs());
            for (unsigned int i = 0; i < fd.n_dofs(); ++i)
              {
                const auto at =
                  std::find(faces.dofs.begin(), faces.dofs.end(), fd.dofs[i]);
                in_block[i] = at - faces.dofs.begin();
                if (at == faces.dofs.end())
                  faces.dofs.push_back(fd.dofs[i]);
              }
            for (const auto &chi : Boundary::orthonormal_face_basis(
                   fd, projection.projection_degree()))
              {
                std::vector<double> row(dim * faces.dofs.size(), 0.),
                  column(nitsche ? n_b : 0, 0.);
                double row_g = 0;
                for (unsigned int p = 0; p < fd.n_points(); ++p)
                  {
                    const double weight = chi[p] * fd.JxW[p];
                    const auto  &normal = fd.normals[p];
                    faces_data.values->vector_value(fd.points[p], g);
                    for (unsigned int c = 0; c < dim; ++c)
                      if (mask[c])
                        {
                          row_g += g[c] * normal[c] * weight;
                          for (unsigned int i = 0; i < fd.n_dofs(); ++i)
                            row[dim * in_block[i] + c] +=
                              fd.value(i, p) * normal[c] * weight;
                        }
                    if (!nitsche)
                      continue;
                    projection.basis_values(fd.points[p], q);
                    for (unsigned int k = 0; k < n_b; ++k)
                      column[k] += q[k] * weight;
                  }
                faces.w.push_back(std::move(row));
                faces.w_g.push_back(row_g);
                faces.T.push_back(std::move(column));
                faces.s.push_back(faces_data.penalty /
                                  Boundary::penalty_length<dim>(cell));
              }
          }
      for (auto &row : faces.w)
        row.resize(dim * faces.dofs.size(), 0.);
      return faces;
    }



    template <int dim>
    typename ProjectedDivergence<dim>::BlockCorrection
    nitsche_pressure_correction(
      const Spaces::ApproximationSpace<dim>       &space,
      const dealii::TrilinosWrappers::MPI::Vector &solution,
      const DirichletFaces<dim>                   &faces)
    {
      return
        [&space, &solution, faces](
          const std::vector<
            typename dealii::Triangulation<dim>::active_cell_iterator> &cells,
          const std::vector<dealii::types::global_dof_index>           &dofs,
          const DilatationProjection<dim> &projection) {
          Spaces::CellShapeData<dim> fd;
          const auto                 moments =
            dirichlet_face_moments(space, cells, dofs, projection, faces, fd);
          std::vector<double> shift;
          if (moments.empty())
            return shift;
          // -M^{-1} T (w(u_h) - w(g)).
          std::vector<double> u;
          LinearAlgebra::cell_coefficients(solution, moments.dofs, dim, u);
          const auto         &M_inverse = projection.moment_matrix_inverse();
          const unsigned int  n_b       = M_inverse.m();
          std::vector<double> flux(n_b, 0.);
          for (unsigned int a = 0; a < moments.w.size(); ++a)
            {
              double w = -moments.w_g[a];
              for (unsigned int j = 0; j < u.size(); ++j)
                w += moments.w[a][j] * u[j];
              for (unsigned int k = 0; k < n_b; ++k)
                flux[k] += moments.T[a][k] * w;
            }
          shift.assign(n_b, 0.);
          for (unsigned int k = 0; k < n_b; ++k)
            for (unsigned int l = 0; l < n_b; ++l)
              shift[k] -= M_inverse(k, l) * flux[l];
          return shift;
        };
    }



#define MESHBLEND_INSTANTIATE(dim)                                  \
  template DirichletFaceMoments dirichlet_face_moments<dim>(        \
    const Spaces::ApproximationSpace<dim> &,                        \
    const std::vector<                                              \
      typename dealii::Triangulation<dim>::active_cell_iterator> &, \
    const std::vector<dealii::types::global_dof_index> &,           \
    const DilatationProjection<dim> &,                              \
    const DirichletFaces<dim> &,                                    \
    Spaces::CellShapeData<dim> &);                                  \
  template typename ProjectedDivergence<dim>::BlockCorrection       \
  nitsche_pressure_correction<dim>(                                 \
    const Spaces::ApproximationSpace<dim> &,                        \
    const dealii::TrilinosWrappers::MPI::Vector &,                  \
    const DirichletFaces<dim> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
