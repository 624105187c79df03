#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/full_matrix.h>

#include <meshblend/base/cell_loop.h>
#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/sum_over_holders.h>
#include <meshblend/physics/variationally_consistent_integration.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshblend
{
  namespace Physics
  {
    template <int dim>
    bool
    is_present(const Spaces::CellShapeData<dim> &data, const unsigned int i)
    {
      for (unsigned int q = 0; q < data.n_points(); ++q)
        if (data.value(i, q) != 0. || data.gradient(i, q).norm_square() != 0.)
          return true;
      return false;
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::monomials(
      const unsigned int k, const dealii::Point<dim> &x, double *q) const
    {
      q[0] = 1.;
      if (order >= 2)
        for (unsigned int d = 0; d < dim; ++d)
          q[1 + d] = (x[d] - centre[k][d]) / scale[k];
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::touch(const unsigned int   k,
                                                   const cell_iterator &cell)
    {
      if (scale[k] == 0.)
        {
          centre[k] = cell->center();
          scale[k]  = cell->diameter();
        }
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::add_cell_integrals(
      const Spaces::CellShapeData<dim> &cd, CellSums &sums) const
    {
      const unsigned int n = n_monomials();
      double             q[dim + 1];
      for (unsigned int i = 0; i < cd.n_dofs(); ++i)
        {
          if (!is_present(cd, i))
            continue;
          const unsigned int k = slot(cd.dofs[i]);
          sums.cell_slots.push_back(k);
          sums.moments.resize(sums.moments.size() + n * n, 0.);
          sums.cell_defect.resize(sums.cell_defect.size() + n);
          double *m = &sums.moments[sums.moments.size() - n * n];
          dealii::Tensor<1, dim> *r =
            &sums.cell_defect[sums.cell_defect.size() - n];
          for (unsigned int p = 0; p < cd.n_points(); ++p)
            {
              monomials(k, cd.points[p], q);
              const double w   = cd.JxW[p];
              const double psi = cd.value(i, p);
              const auto  &g   = cd.gradient(i, p);
              for (unsigned int a = 0; a < n; ++a)
                {
                  for (unsigned int b = a; b < n; ++b)
                    m[a * n + b] += q[a] * q[b] * w;
                  // - int d_i psi q_a - int psi d_i q_a
                  r[a] -= g * (q[a] * w);
                  if (a > 0)
                    r[a][a - 1] -= psi * w / scale[k];
                }
            }
          // The moments are symmetric: the upper triangle, mirrored.
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int b = 0; b < a; ++b)
              m[a * n + b] = m[b * n + a];
        }
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::add_face_integrals(
      const Spaces::CellShapeData<dim> &cd, CellSums &sums) const
    {
      const unsigned int n = n_monomials();
      double             q[dim + 1];
      for (unsigned int i = 0; i < cd.n_dofs(); ++i)
        {
          const unsigned int k = slot(cd.dofs[i]);
          sums.face_slots.push_back(k);
          sums.face_defect.resize(sums.face_defect.size() + n);
          dealii::Tensor<1, dim> *r =
            &sums.face_defect[sums.face_defect.size() - n];
          for (unsigned int p = 0; p < cd.n_points(); ++p)
            {
              monomials(k, cd.points[p], q);
              const double psi_w = cd.value(i, p) * cd.JxW[p];
              for (unsigned int a = 0; a < n; ++a)
                r[a] += cd.normals[p] * (psi_w * q[a]);
            }
        }
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::agree_on_centres(
      const dealii::IndexSet &owned, const MPI_Comm comm)
    {
      // Each rank that touched a DoF proposes the centre and scale of its
      // first own cell; all take the mean of the proposals. (The
      // correction field does not depend on the centre, only its
      // round-off does.)
      std::vector<double> flat(scale.size() * (dim + 2), 0.);
      for (unsigned int k = 0; k < scale.size(); ++k)
        if (scale[k] > 0.)
          {
            for (unsigned int d = 0; d < dim; ++d)
              flat[k * (dim + 2) + d] = centre[k][d];
            flat[k * (dim + 2) + dim]     = scale[k];
            flat[k * (dim + 2) + dim + 1] = 1.;
          }
      LinearAlgebra::sum_over_holders(owned, held, dim + 2, comm, flat);
      for (unsigned int k = 0; k < scale.size(); ++k)
        {
          const double proposals = flat[k * (dim + 2) + dim + 1];
          if (proposals == 0.)
            continue; // on no rank's own cells: never present
          for (unsigned int d = 0; d < dim; ++d)
            centre[k][d] = flat[k * (dim + 2) + d] / proposals;
          scale[k] = flat[k * (dim + 2) + dim] / proposals;
        }
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::sum_over_ranks(
      const dealii::IndexSet              &owned,
      const MPI_Comm                       comm,
      std::vector<double>                 &moments,
      std::vector<dealii::Tensor<1, dim>> &defect) const
    {
      const unsigned int  n = n_monomials();
      std::vector<double> flat(defect.size() * dim);
      for (unsigned int k = 0; k < defect.size(); ++k)
        for (unsigned int d = 0; d < dim; ++d)
          flat[k * dim + d] = defect[k][d];
      if (owned.size() > 0)
        {
          LinearAlgebra::sum_over_holders(owned, held, n * n, comm, moments);
          LinearAlgebra::sum_over_holders(owned, held, n * dim, comm, flat);
        }
      else
        {
          dealii::Utilities::MPI::sum(moments, comm, moments);
          dealii::Utilities::MPI::sum(flat, comm, flat);
        }
      for (unsigned int k = 0; k < defect.size(); ++k)
        for (unsigned int d = 0; d < dim; ++d)
          defect[k][d] = flat[k * dim + d];
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::hold_dofs(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const dealii::IndexSet                &owned)
    {
      held = dealii::complete_index_set(space.n_dofs());
      if (owned.size() == 0)
        return;
      held = owned;
      std::vector<dealii::types::global_dof_index> dofs;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            space.get_dof_indices(cell, dofs);
            std::sort(dofs.begin(), dofs.end());
            held.add_indices(dofs.begin(), dofs.end());
          }
      held.compress();
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::integrate_cells(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const unsigned int                     n_points,
      const LinearAlgebra::CellPartition    *partition,
      const CellIntegration<dim>            *integration,
      const unsigned int                     threads,
      std::vector<double>                   &moments,
      std::vector<dealii::Tensor<1, dim>>   &defect) const
    {
      const unsigned int            n = n_monomials();
      const dealii::QGauss<dim>     quadrature(n_points);
      const dealii::QGauss<dim - 1> face_quadrature(n_points);
      IO::Progress progress("  VCI", triangulation.n_active_cells());
      const auto   worker = [&](const cell_iterator &cell,
                              CellScratch         &scratch,
                              CellSums            &sums) {
        sums.clear();
        sums.cell_index = cell->active_cell_index();
        if (partition && !partition->is_mine(cell->active_cell_index()))
          return;
        // The corrections make the identities exact at the points the
        // assembly uses: Gauss points, or those of another scheme.
        if (integration)
          integration->reinit(cell, scratch.cd);
        else
          space.reinit(cell, quadrature, scratch.cd);
        add_cell_integrals(scratch.cd, sums);
        if (!cell->at_boundary())
          return;
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              space.reinit_face(cell,
                                f,
                                integration ? integration->face_quadrature(cell)
                                              : face_quadrature,
                                scratch.cd);
              add_face_integrals(scratch.cd, sums);
            }
      };
      // In cell order, as the serial loop adds them: the sums do not depend
      // on the number of threads.
      const auto copier = [&](const CellSums &sums) {
        progress.update(sums.cell_index + 1);
        for (unsigned int s = 0; s < sums.cell_slots.size(); ++s)
          {
            const unsigned int k = sums.cell_slots[s];
            for (unsigned int a = 0; a < n * n; ++a)
              moments[k * n * n + a] += sums.moments[s * n * n + a];
            for (unsigned int a = 0; a < n; ++a)
              defect[k * n + a] += sums.cell_defect[s * n + a];
          }
        for (unsigned int s = 0; s < sums.face_slots.size(); ++s)
          for (unsigned int a = 0; a < n; ++a)
            defect[sums.face_slots[s] * n + a] += sums.face_defect[s * n + a];
      };
      Base::run_cell_loop(
        triangulation, threads, worker, copier, CellScratch(), CellSums());
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::initialize(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const unsigned int                     n_points,
      const unsigned int                     exactness,
      const LinearAlgebra::CellPartition    *partition,
      const CellIntegration<dim>            *integration,
      const unsigned int                     threads)
    {
      AssertThrow(exactness == 1 || exactness == 2,
                  dealii::ExcMessage(
                    "Variationally consistent integration is built for "
                    "exactness degree 1 or 2; got " +
                    std::to_string(exactness) + "."));
      order                 = exactness;
      const unsigned int n  = n_monomials();
      const bool         mp = partition && partition->size() > 1;
      // On a distributed mesh a rank holds the DoFs of its own cells (all
      // its assembly reads) and the space's owned ones (whose sums it
      // collects); elsewhere every DoF.
      const dealii::IndexSet owned =
        mp ? space.locally_owned_dofs() : dealii::IndexSet();
      AssertThrow(!mp || !Base::is_distributed(triangulation) ||
                    owned.size() > 0,
                  dealii::ExcMessage(
                    "VCI on a distributed mesh needs a space that numbers "
                    "its DoFs across the ranks (locally_owned_dofs)."));
      hold_dofs(triangulation, space, owned);
      const unsigned int n_held = held.n_elements();

      centre.assign(n_held, dealii::Point<dim>());
      scale.assign(n_held, 0.);
      // Per DoF: the moment matrix of the q_a over its cells, and the
      // defect (boundary term minus domain terms) of every identity.
      std::vector<double>                 moments(n_held * n * n, 0.);
      std::vector<dealii::Tensor<1, dim>> defect(n_held * n);

      // The monomials of a DoF are centred at the first cell that lists
      // it, in global cell order, before the pass over the cells (whose
      // threads must not race to set them). On several ranks they must be
      // the same on each (on a distributed mesh: the mean of the first own
      // cells of the ranks that have one). The correction field itself
      // does not depend on this choice.
      {
        std::vector<dealii::types::global_dof_index> dofs;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (owned.size() == 0 || cell->is_locally_owned())
            {
              space.get_dof_indices(cell, dofs);
              for (const auto dof : dofs)
                touch(slot(dof), cell);
            }
        if (mp && owned.size() > 0)
          agree_on_centres(owned, partition->comm());
      }

      integrate_cells(triangulation,
                      space,
                      n_points,
                      partition,
                      integration,
                      threads,
                      moments,
                      defect);
      if (mp)
        sum_over_ranks(owned, partition->comm(), moments, defect);
      xi.assign(n_held * n, dealii::Tensor<1, dim>());
      dealii::FullMatrix<double> M(n, n);
      for (unsigned int k = 0; k < n_held; ++k)
        {
          const double *m = &moments[k * n * n];
          if (m[0] <= 0.)
            continue; // never present: nothing to correct
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int b = 0; b < n; ++b)
              M(a, b) = m[a * n + b];
          // The q_a are linear and the DoF's cells hold at least one full
          // Gauss rule, so M is symmetric positive definite.
          M.gauss_jordan();
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int b = 0; b < n; ++b)
              xi[k * n + a] += M(a, b) * defect[k * n + b];
        }
    }



    template <int dim>
    void
    VariationallyConsistentIntegration<dim>::corrected_gradients(
      const Spaces::CellShapeData<dim>    &data,
      std::vector<dealii::Tensor<1, dim>> &gradients) const
    {
      gradients = data.gradients;
      if (!active())
        return;
      const unsigned int n  = n_monomials();
      const unsigned int nd = data.n_dofs();
      double             q[dim + 1];
      for (unsigned int i = 0; i < nd; ++i)
        {
          Assert(held.is_element(data.dofs[i]), dealii::ExcInternalError());
          const unsigned int k = slot(data.dofs[i]);
          if (scale[k] == 0. || !is_present(data, i))
            continue;
          for (unsigned int p = 0; p < data.n_points(); ++p)
            {
              monomials(k, data.points[p], q);
              for (unsigned int a = 0; a < n; ++a)
                gradients[p * nd + i] += q[a] * xi[k * n + a];
            }
        }
    }



    template <int dim>
    double
    VariationallyConsistentIntegration<dim>::max_correction() const
    {
      double m = 0;
      for (const auto &x : xi)
        m = std::max(m, x.norm());
      return m;
    }



    template class VariationallyConsistentIntegration<1>;
    template class VariationallyConsistentIntegration<2>;
    template class VariationallyConsistentIntegration<3>;
    template bool
    is_present(const Spaces::CellShapeData<1> &, unsigned int);
    template bool
    is_present(const Spaces::CellShapeData<2> &, unsigned int);
    template bool
    is_present(const Spaces::CellShapeData<3> &, unsigned int);
  } // namespace Physics
} // namespace meshblend
