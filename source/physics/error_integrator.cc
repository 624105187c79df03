#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_vector.h>

#include <meshblend/base/cell_loop.h>
#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/physics/error_integrator.h>

#include <algorithm>
#include <cmath>

namespace meshblend
{
  namespace Physics
  {
    double
    ErrorNorms::overshoot() const
    {
      return std::max({0., solution_max - exact_max, exact_min - solution_min});
    }



    void
    ErrorNorms::store_in(SolveResults &results) const
    {
      results.l2           = l2;
      results.h1           = h1;
      results.energy       = energy;
      results.l2_by_zone   = l2_by_zone;
      results.h1_by_zone   = h1_by_zone;
      results.boundary_max = boundary_max;
      results.solution_l2  = solution_l2;
      results.solution_h1  = solution_h1;
    }



    namespace
    {
      /// One cell's share of the error integrals.
      struct Share
      {
        ErrorNorms   sums;
        unsigned int zone = 0;
      };

      /// What a worker reuses from cell to cell.
      template <int dim>
      struct Scratch
      {
        Spaces::CellShapeData<dim>          cd;
        dealii::Vector<double>              exact, g;
        std::vector<double>                 u, e, a;
        std::vector<dealii::Tensor<1, dim>> grad, grad_e;
      };
    } // namespace



    namespace
    {
      /// The integrals of one cell, for integrate_errors().
      template <int dim, typename VectorType>
      class CellErrors
      {
      public:
        using cell_iterator = typename ErrorIntegrand<dim>::cell_iterator;

        CellErrors(const Spaces::ApproximationSpace<dim> &space,
                   const unsigned int                     n_components,
                   const VectorType                      &coefficients,
                   const dealii::Quadrature<dim>         &quadrature,
                   const dealii::Quadrature<dim - 1>     &face_quadrature,
                   const ErrorIntegrand<dim>             &integrand)
            : space(space)
            , nc(n_components)
            , coefficients(coefficients)
            , quadrature(quadrature)
            , face_quadrature(face_quadrature)
            , integrand(integrand)
        {}

        /// The norms of u_h - u over @p cell.
        void
        cell_integrals(const cell_iterator &cell,
                       Scratch<dim>        &s,
                       ErrorNorms          &sums) const;
        /// max |u_h - g| on @p cell's Dirichlet faces.
        void
        boundary_error(const cell_iterator &cell,
                       Scratch<dim>        &s,
                       ErrorNorms          &sums) const;

      private:
        /// Every component of @p f at @p x: value() for a scalar problem,
        /// as a scalar problem asks for it.
        void
        evaluate(const dealii::Function<dim> &f,
                 const dealii::Point<dim>    &x,
                 dealii::Vector<double>      &out) const
        {
          if (nc == 1)
            out[0] = f.value(x);
          else
            f.vector_value(x, out);
        }

        const Spaces::ApproximationSpace<dim> &space;
        const unsigned int                     nc;
        const VectorType                      &coefficients;
        const dealii::Quadrature<dim>         &quadrature;
        const dealii::Quadrature<dim - 1>     &face_quadrature;
        const ErrorIntegrand<dim>             &integrand;
      };



      template <int dim, typename VectorType>
      void
      CellErrors<dim, VectorType>::cell_integrals(const cell_iterator &cell,
                                                  Scratch<dim>        &s,
                                                  ErrorNorms &sums) const
      {
        auto &cd = s.cd;
        space.reinit(cell, quadrature, cd);
        LinearAlgebra::cell_coefficients(coefficients, cd.dofs, nc, s.a);
        for (unsigned int q = 0; q < cd.n_points(); ++q)
          {
            std::fill(s.u.begin(), s.u.end(), 0.);
            std::fill(s.grad.begin(), s.grad.end(), dealii::Tensor<1, dim>());
            for (unsigned int i = 0; i < cd.n_dofs(); ++i)
              for (unsigned int c = 0; c < nc; ++c)
                {
                  const double coefficient = s.a[nc * i + c];
                  s.u[c] += coefficient * cd.value(i, q);
                  s.grad[c] += coefficient * cd.gradient(i, q);
                }
            const auto &x = cd.points[q];
            evaluate(*integrand.exact, x, s.exact);
            double l2 = 0, h1 = 0, u2 = 0, grad_u2 = 0;
            for (unsigned int c = 0; c < nc; ++c)
              {
                u2 += s.u[c] * s.u[c];
                grad_u2 += s.grad[c].norm_square();
                s.e[c] = s.u[c] - s.exact[c];
                l2 += s.e[c] * s.e[c];
                if (integrand.with_gradients)
                  {
                    s.grad_e[c] = s.grad[c] - integrand.exact->gradient(x, c);
                    h1 += s.grad_e[c].norm_square();
                  }
              }
            if (nc == 1)
              {
                sums.exact_min    = std::min(sums.exact_min, s.exact[0]);
                sums.exact_max    = std::max(sums.exact_max, s.exact[0]);
                sums.solution_min = std::min(sums.solution_min, s.u[0]);
                sums.solution_max = std::max(sums.solution_max, s.u[0]);
              }
            sums.l2 += l2 * cd.JxW[q];
            sums.h1 += h1 * cd.JxW[q];
            sums.solution_l2 += u2 * cd.JxW[q];
            sums.solution_h1 += grad_u2 * cd.JxW[q];
            if (integrand.energy_density)
              sums.energy +=
                integrand.energy_density(
                  cell,
                  x,
                  dealii::ArrayView<const double>(s.e),
                  dealii::ArrayView<const dealii::Tensor<1, dim>>(s.grad_e)) *
                cd.JxW[q];
          }
      }



      template <int dim, typename VectorType>
      void
      CellErrors<dim, VectorType>::boundary_error(const cell_iterator &cell,
                                                  Scratch<dim>        &s,
                                                  ErrorNorms &sums) const
      {
        auto &cd = s.cd;
        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->face(f)->at_boundary())
              continue;
            const auto part =
              integrand.dirichlet_parts.find(cell->face(f)->boundary_id());
            if (part == integrand.dirichlet_parts.end())
              continue;
            space.reinit_face(cell, f, face_quadrature, cd);
            LinearAlgebra::cell_coefficients(coefficients, cd.dofs, nc, s.a);
            for (unsigned int q = 0; q < cd.n_points(); ++q)
              {
                evaluate(*integrand.dirichlet, cd.points[q], s.g);
                for (unsigned int c = 0; c < nc; ++c)
                  if (part->second[c])
                    {
                      double u = 0;
                      for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                        u += s.a[nc * i + c] * cd.value(i, q);
                      sums.boundary_max =
                        std::max(sums.boundary_max, std::abs(u - s.g[c]));
                      // The range of u includes its boundary values: a
                      // layer's extreme sits on the boundary, between Gauss
                      // points.
                      if (nc == 1)
                        {
                          sums.exact_min = std::min(sums.exact_min, s.g[c]);
                          sums.exact_max = std::max(sums.exact_max, s.g[c]);
                        }
                    }
              }
          }
      }



      /// Adds @p share to @p total (in cell order).
      void
      add_share(const Share &share, ErrorNorms &total)
      {
        const auto &s = share.sums;
        total.l2 += s.l2;
        total.h1 += s.h1;
        total.solution_l2 += s.solution_l2;
        total.solution_h1 += s.solution_h1;
        total.l2_by_zone[share.zone] += s.l2;
        total.h1_by_zone[share.zone] += s.h1;
        total.energy += s.energy;
        total.boundary_max = std::max(total.boundary_max, s.boundary_max);
        total.exact_min    = std::min(total.exact_min, s.exact_min);
        total.exact_max    = std::max(total.exact_max, s.exact_max);
        total.solution_min = std::min(total.solution_min, s.solution_min);
        total.solution_max = std::max(total.solution_max, s.solution_max);
      }



      /// The ranks' sums, then the roots of the squared norms.
      void
      reduce_and_root(const LinearAlgebra::CellPartition &partition,
                      ErrorNorms                         &total)
      {
        if (partition.size() > 1)
          {
            namespace MPI       = dealii::Utilities::MPI;
            const MPI_Comm comm = partition.comm();
            total.l2            = MPI::sum(total.l2, comm);
            total.h1            = MPI::sum(total.h1, comm);
            total.energy        = MPI::sum(total.energy, comm);
            total.solution_l2   = MPI::sum(total.solution_l2, comm);
            total.solution_h1   = MPI::sum(total.solution_h1, comm);
            for (unsigned int z = 0; z < 3; ++z)
              {
                total.l2_by_zone[z] = MPI::sum(total.l2_by_zone[z], comm);
                total.h1_by_zone[z] = MPI::sum(total.h1_by_zone[z], comm);
              }
            total.boundary_max = MPI::max(total.boundary_max, comm);
            total.exact_max    = MPI::max(total.exact_max, comm);
            total.solution_max = MPI::max(total.solution_max, comm);
            total.exact_min    = MPI::min(total.exact_min, comm);
            total.solution_min = MPI::min(total.solution_min, comm);
          }
        total.l2          = std::sqrt(total.l2);
        total.h1          = std::sqrt(total.h1);
        total.energy      = std::sqrt(total.energy);
        total.solution_l2 = std::sqrt(total.solution_l2);
        total.solution_h1 = std::sqrt(total.solution_h1);
        for (unsigned int z = 0; z < 3; ++z)
          {
            total.l2_by_zone[z] = std::sqrt(total.l2_by_zone[z]);
            total.h1_by_zone[z] = std::sqrt(total.h1_by_zone[z]);
          }
      }
    } // namespace



    template <int dim, typename VectorType>
    ErrorNorms
    integrate_errors(const dealii::Triangulation<dim>      &triangulation,
                     const Spaces::ApproximationSpace<dim> &space,
                     const LinearAlgebra::CellPartition    &partition,
                     const unsigned int                     threads,
                     const unsigned int                     nc,
                     const VectorType                      &coefficients,
                     const dealii::Quadrature<dim>         &quadrature,
                     const dealii::Quadrature<dim - 1>     &face_quadrature,
                     const ErrorIntegrand<dim>             &integrand)
    {
      const CellErrors<dim, VectorType> errors(
        space, nc, coefficients, quadrature, face_quadrature, integrand);
      const auto worker = [&](const auto &cell, Scratch<dim> &s, Share &share) {
        share = Share();
        if (!partition.is_mine(cell->active_cell_index()))
          return;
        share.zone = static_cast<unsigned int>(space.zone(cell));
        if (integrand.exact)
          errors.cell_integrals(cell, s, share.sums);
        if (cell->at_boundary() && integrand.dirichlet)
          errors.boundary_error(cell, s, share.sums);
      };
      ErrorNorms   total;
      Scratch<dim> scratch;
      scratch.exact.reinit(nc);
      scratch.g.reinit(nc);
      scratch.u.resize(nc);
      scratch.e.resize(nc);
      scratch.grad.resize(nc);
      scratch.grad_e.resize(nc);
      Base::run_cell_loop(
        triangulation,
        threads,
        worker,
        [&total](const Share &share) { add_share(share, total); },
        scratch,
        Share());
      reduce_and_root(partition, total);
      return total;
    }



#define MESHBLEND_INSTANTIATE(dim, VectorType)           \
  template ErrorNorms integrate_errors<dim, VectorType>( \
    const dealii::Triangulation<dim> &,                  \
    const Spaces::ApproximationSpace<dim> &,             \
    const LinearAlgebra::CellPartition &,                \
    unsigned int,                                        \
    unsigned int,                                        \
    const VectorType &,                                  \
    const dealii::Quadrature<dim> &,                     \
    const dealii::Quadrature<dim - 1> &,                 \
    const ErrorIntegrand<dim> &);

    MESHBLEND_INSTANTIATE(1, dealii::Vector<double>)
    MESHBLEND_INSTANTIATE(2, dealii::Vector<double>)
    MESHBLEND_INSTANTIATE(3, dealii::Vector<double>)
    MESHBLEND_INSTANTIATE(1, dealii::TrilinosWrappers::MPI::Vector)
    MESHBLEND_INSTANTIATE(2, dealii::TrilinosWrappers::MPI::Vector)
    MESHBLEND_INSTANTIATE(3, dealii::TrilinosWrappers::MPI::Vector)
#undef MESHBLEND_INSTANTIATE
  } // namespace Physics
} // namespace meshblend
