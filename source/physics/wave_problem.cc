#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>

#include <meshblend/base/cell_loop.h>
#include <meshblend/base/hashed_random.h>
#include <meshblend/io/memory.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/local_constraints.h>
#include <meshblend/linear_algebra/local_to_global.h>
#include <meshblend/physics/error_integrator.h>
#include <meshblend/physics/local_systems.h>
#include <meshblend/physics/point_couplings.h>
#include <meshblend/physics/wave_problem.h>

#include <Epetra_CrsMatrix.h>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace meshblend
{
  namespace Physics
  {
    MassMatrix
    mass_matrix_from_string(const std::string &name)
    {
      if (name == "consistent")
        return MassMatrix::consistent;
      AssertThrow(name == "lumped",
                  dealii::ExcMessage("Unknown mass matrix '" + name +
                                     "'; use consistent or lumped."));
      return MassMatrix::lumped;
    }



    template <int dim>
    WaveProblem<dim>::WaveProblem(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const WaveData<dim>                   &data,
      const WaveSettings                    &settings)
        : triangulation(triangulation)
        , space(space)
        , data(data)
        , settings(settings)
        , n_q(settings.quadrature_points > 0
                ? settings.quadrature_points
                : space.default_quadrature_points())
        , partition(triangulation, settings.mpi_communicator)
    {
      IO::check_boundary_ids(triangulation,
                             data.fixed_ids,
                             "The fixed boundary ids");
      AssertThrow(data.fixed_ids.empty() || space.has_boundary_dofs(),
                  dealii::ExcMessage(
                    "The space '" + space.name() +
                    "' has no boundary DoFs, so it cannot hold a fixed "
                    "boundary exactly; use fem or hybrid for waves."));
      integration.initialize(triangulation, space, settings.integration, n_q);
      assemble();
    }



    template <int dim>
    std::string
    WaveProblem<dim>::name() const
    {
      return space.name() +
             (settings.mass == MassMatrix::lumped ? "-lumped" : "");
    }



    template <int dim>
    unsigned int
    WaveProblem<dim>::size() const
    {
      return space.n_dofs();
    }



    template <int dim>
    void
    WaveProblem<dim>::assemble()
    {
      LinearAlgebra::prepare_constraints(
        triangulation, space, partition, 1, constraints);
      if (!data.fixed_ids.empty())
        space.make_dirichlet_constraints(data.fixed_ids,
                                         dealii::Functions::ZeroFunction<dim>(),
                                         constraints);
      constraints.close();

      PointCouplings<dim>    couplings(space, integration, 1, true);
      dealii::Table<2, bool> mask;
      const auto cell_system = [&](const auto &cell, auto &d, const auto &add) {
        if (couplings(cell, d, mask))
          add(d, mask);
        else
          add(d);
      };
      dof_distribution.reinit(triangulation, space, partition);
      const dealii::IndexSet &owned = dof_distribution.owned();
      for (auto *matrix : {&mass, &stiffness})
        dof_distribution.make_matrix(triangulation,
                                     constraints,
                                     cell_system,
                                     *matrix);
      IO::release_freed_memory(); // the patterns' rows, before the factors

      fixed_positions.clear();
      unsigned int position = 0;
      for (const auto i : owned)
        {
          if (constraints.is_constrained(i))
            fixed_positions.push_back(position);
          ++position;
        }
      // Every state and work vector copies the layout of one: vectors of
      // one map copy into each other locally, where vectors of equal but
      // separately made maps go through a (collective) import.
      layout.reinit(owned, partition.comm());
      rhs.reinit(layout);
      product.reinit(layout);
      Time::StateVector row_sums(layout);
      assemble_matrices(row_sums);
      if (settings.mass == MassMatrix::lumped)
        make_lumped_mass(row_sums);
      // The consistent mass is needed for projections in any case. It is
      // factored once and reused in every step, which beats an iterative
      // solve per step at the sizes a wave scene runs. KLU gathers the
      // matrix and factors it on one rank: on a distributed mesh, whose
      // ranks hold their own part of the problem only, MUMPS factors it
      // over the ranks instead (mpi.distributed.wave_membrane, 3 ranks:
      // 13.8 s against KLU's 5.5 s, the solves' fixed cost per step on a
      // small membrane). On a shared mesh every rank holds the whole mesh
      // anyway, and KLU's shorter steps win.
      mass_solver = std::make_unique<dealii::TrilinosWrappers::SolverDirect>(
        direct_control,
        dealii::TrilinosWrappers::SolverDirect::AdditionalData(
          false,
          distributed() && Base::is_distributed(triangulation) ? "Amesos_Mumps"
                                                               : "Amesos_Klu"));
      mass_solver->initialize(mass);
    }



    template <int dim>
    void
    WaveProblem<dim>::assemble_matrices(
      dealii::TrilinosWrappers::MPI::Vector &row_sums)
    {
      IO::Progress progress("  assembly", triangulation.n_active_cells());
      // Part 0 of a cell's local systems is its mass matrix, part 1 its
      // stiffness matrix, on the same DoFs.
      const auto worker = [&](const auto                 &cell,
                              Spaces::CellShapeData<dim> &cd,
                              LocalSystems               &systems) {
        systems.n_parts = 0;
        if (!partition.is_mine(cell->active_cell_index()))
          return;
        integration.reinit(cell, cd);
        const unsigned int m = cd.n_dofs();
        systems.next(m);
        systems.next(m); // (may reallocate: take the references after)
        auto &Mc = systems.parts[0].A;
        auto &Kc = systems.parts[1].A;
        for (unsigned int q = 0; q < cd.n_points(); ++q)
          {
            const double c = data.speed ? data.speed->value(cd.points[q]) : 1.0;
            const double c2 = c * c * cd.JxW[q];
            for (unsigned int i = 0; i < m; ++i)
              {
                const double phi_i  = cd.value(i, q) * cd.JxW[q];
                const auto   grad_i = cd.gradient(i, q) * c2;
                for (unsigned int j = 0; j < m; ++j)
                  {
                    Mc(i, j) += phi_i * cd.value(j, q);
                    Kc(i, j) += grad_i * cd.gradient(j, q);
                  }
              }
          }
        if (!cd.hessians.empty())
          add_least_squares(cd, Kc);
        systems.parts[0].dofs = cd.dofs;
      };
      unsigned int                 done = 0;
      dealii::Vector<double>       sums;
      LinearAlgebra::LocalToGlobal adder;
      const auto                   copier = [&](const LocalSystems &systems) {
        progress.update(++done);
        if (systems.n_parts == 0)
          return;
        const auto &Mc   = systems.parts[0].A;
        const auto &Kc   = systems.parts[1].A;
        const auto &dofs = systems.parts[0].dofs;
        adder.add(constraints, Mc, dofs, mass);
        // Row sums before the fixed DoFs are eliminated: int phi_i. The
        // rows of ghost DoFs travel to their owners in compress().
        sums.reinit(dofs.size());
        for (unsigned int i = 0; i < dofs.size(); ++i)
          for (unsigned int j = 0; j < dofs.size(); ++j)
            sums[i] += Mc(i, j);
        row_sums.add(dofs, sums);
        adder.add(constraints, Kc, dofs, stiffness);
      };
      // One thread: the products of the time loop dominate a wave run.
      Base::run_cell_loop(triangulation,
                          1,
                          worker,
                          copier,
                          Spaces::CellShapeData<dim>(),
                          LocalSystems());
      mass.compress(dealii::VectorOperation::add);
      stiffness.compress(dealii::VectorOperation::add);
      row_sums.compress(dealii::VectorOperation::add);
    }



    template <int dim>
    void
    WaveProblem<dim>::add_least_squares(const Spaces::CellShapeData<dim> &cd,
                                        dealii::FullMatrix<double> &K) const
    {
      // alpha h^2 / c^2 (c^2 lap u, c^2 lap v) at each particle: the
      // stiffness part of the static residual's least-squares term. The
      // acceleration is not in it, so in time it is a consistent term only
      // to O(alpha h^2 |u_tt|): the price of keeping the mass matrix as
      // it is (and explicit steps possible).
      const double       alpha = integration.least_squares_factor();
      const unsigned int n     = cd.n_dofs();
      for (unsigned int q = 0; q < cd.n_points(); ++q)
        {
          const double c = data.speed ? data.speed->value(cd.points[q]) : 1.0;
          const double V = cd.JxW[q];
          const double w = alpha * std::pow(V, 2. / dim) * c * c * V;
          const auto  *H = &cd.hessians[q * n];
          for (unsigned int i = 0; i < n; ++i)
            {
              const double w_lap_i = w * dealii::trace(H[i]);
              for (unsigned int j = 0; j < n; ++j)
                K(i, j) += w_lap_i * dealii::trace(H[j]);
            }
        }
    }



    template <int dim>
    void
    WaveProblem<dim>::make_lumped_mass(
      const dealii::TrilinosWrappers::MPI::Vector &row_sums)
    {
      lumped_mass    = row_sums;
      lumped_inverse = row_sums;
      zero_fixed(lumped_mass);
      // The first DoF whose row sum is not positive, over the ranks, so
      // that every rank refuses it together.
      const auto   none  = dealii::numbers::invalid_dof_index;
      auto         first = none;
      double      *m     = lumped_mass.begin();
      double      *m_inv = lumped_inverse.begin();
      unsigned int k     = 0;
      for (const auto i : dof_distribution.owned())
        {
          if (!constraints.is_constrained(i) &&
              !(m[k] > 0 && std::isfinite(m[k])) && first == none)
            first = i;
          m_inv[k] = m[k] != 0 ? 1. / m[k] : 0.;
          ++k;
        }
      first = dealii::Utilities::MPI::min(first, partition.comm());
      if (first == none)
        return;
      const double row_sum =
        dealii::Utilities::MPI::sum(dof_distribution.owned().is_element(first)
                                      ? double(row_sums[first])
                                      : 0.,
                                    partition.comm());
      std::ostringstream message;
      message << "The lumped mass of DoF " << first << " of the space '"
              << space.name() << "' is " << row_sum
              << ": row-sum lumping needs positive row sums (shape "
                 "functions with a positive integral). Use Wave/Mass "
                 "= consistent, or a degree-1 space.";
      AssertThrow(false, dealii::ExcMessage(message.str()));
    }



    template <int dim>
    void
    WaveProblem<dim>::zero_fixed(Time::StateVector &y) const
    {
      double *entries = y.begin();
      for (const unsigned int k : fixed_positions)
        entries[k] = 0;
    }



    template <int dim>
    void
    WaveProblem<dim>::initialize_vector(Time::StateVector &x) const
    {
      x.reinit(layout);
    }



    template <int dim>
    std::vector<std::uint64_t>
    WaveProblem<dim>::dof_names() const
    {
      const auto                &owned     = layout.locally_owned_elements();
      const auto                 positions = space.positions_of(owned);
      std::vector<std::uint64_t> names;
      names.reserve(positions.size());
      unsigned int k = 0;
      for (const auto i : owned)
        {
          names.push_back(
            Base::name_of_point(positions[k], space.is_fe_dof(i) ? 1 : 2));
          ++k;
        }
      return names;
    }



    template <int dim>
    void
    WaveProblem<dim>::apply(const Time::StateVector &x,
                            Time::StateVector       &y) const
    {
      // zero_fixed() writes the owned entries by position.
      if (y.size() != x.size() ||
          y.locally_owned_size() != x.locally_owned_size() ||
          y.has_ghost_elements())
        y.reinit(x, true);
      if (settings.mass == MassMatrix::lumped)
        {
          stiffness.vmult(y, x);
          y.scale(lumped_inverse);
        }
      else
        {
          stiffness.vmult(rhs, x);
          mass_solver->solve(y, rhs);
        }
      zero_fixed(y);
    }



    template <int dim>
    double
    WaveProblem<dim>::mass_product(const Time::StateVector &v,
                                   const Time::StateVector &w) const
    {
      if (settings.mass == MassMatrix::lumped)
        {
          product = w;
          product.scale(lumped_mass);
        }
      else
        mass.vmult(product, w);
      return v * product;
    }



    template <int dim>
    double
    WaveProblem<dim>::stiffness_product(const Time::StateVector &u,
                                        const Time::StateVector &w) const
    {
      stiffness.vmult(product, w);
      return u * product;
    }



    template <int dim>
    void
    WaveProblem<dim>::smooth(const double       alpha,
                             Time::StateVector &velocity) const
    {
      // v_i += alpha sum_j w_ij (v_j - v_i) / sum_j w_ij over the free j,
      // that is alpha ((W v)_i - s_i v_i) / s_i with s = W f, f the free
      // DoFs' indicator: the fixed DoFs' velocity is zero, so W v has no
      // share of them.
      if (alpha == 0)
        return;
      if (!smoothing_weights)
        {
          smoothing_weights =
            std::make_unique<dealii::TrilinosWrappers::SparseMatrix>();
          smoothing_weights->copy_from(mass);
          auto &w = const_cast<Epetra_CrsMatrix &>(
            smoothing_weights->trilinos_matrix());
          for (int row = 0; row < w.NumMyRows(); ++row)
            {
              int     n = 0;
              double *values;
              int    *columns;
              w.ExtractMyRowView(row, n, values, columns);
              for (int k = 0; k < n; ++k)
                values[k] =
                  w.GCID(columns[k]) == w.GRID(row) ? 0. : std::abs(values[k]);
            }
          Time::StateVector free(layout);
          free = 1.;
          zero_fixed(free);
          smoothing_sums.reinit(layout);
          smoothing_weights->vmult(smoothing_sums, free);
          // A zero sum marks a DoF the smoothing leaves: the fixed ones.
          zero_fixed(smoothing_sums);
        }
      if (product.size() != velocity.size())
        product.reinit(layout);
      smoothing_weights->vmult(product, velocity);
      double       *v = velocity.begin();
      const double *y = product.begin();
      const double *s = smoothing_sums.begin();
      for (unsigned int k = 0; k < velocity.locally_owned_size(); ++k)
        if (s[k] > 0)
          v[k] += alpha * (y[k] - s[k] * v[k]) / s[k];
    }



    template <int dim>
    void
    WaveProblem<dim>::project(const dealii::Function<dim> &f,
                              Time::StateVector           &coefficients) const
    {
      // The points of the mass matrix, so that the projection is the
      // L2 projection of the discrete mass. The ghost DoFs' shares of the
      // right-hand side travel to their owners in compress().
      Spaces::CellShapeData<dim> cd;
      dealii::Vector<double>     local;
      rhs = 0;
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          if (!partition.is_mine(cell->active_cell_index()))
            continue;
          integration.reinit(cell, cd);
          local.reinit(cd.n_dofs());
          for (unsigned int q = 0; q < cd.n_points(); ++q)
            {
              const double fx = f.value(cd.points[q]) * cd.JxW[q];
              for (unsigned int i = 0; i < cd.n_dofs(); ++i)
                local[i] += fx * cd.value(i, q);
            }
          constraints.distribute_local_to_global(local, cd.dofs, rhs);
        }
      rhs.compress(dealii::VectorOperation::add);
      initialize_vector(coefficients);
      mass_solver->solve(coefficients, rhs);
      zero_fixed(coefficients);
    }



    template <int dim>
    Time::StateVector
    WaveProblem<dim>::ghosted(const Time::StateVector &x) const
    {
      const dealii::IndexSet &owned = dof_distribution.owned();
      Time::StateVector       y(owned,
                          Base::is_distributed(triangulation)
                                  ? dof_distribution.relevant()
                                  : dealii::complete_index_set(owned.size()),
                          partition.comm());
      y = x;
      return y;
    }



    template <int dim>
    double
    WaveProblem<dim>::l2_error(const Time::StateVector     &coefficients,
                               const dealii::Function<dim> &exact) const
    {
      ErrorIntegrand<dim> integrand;
      integrand.exact          = &exact;
      integrand.with_gradients = false;
      return integrate_errors(triangulation,
                              space,
                              partition,
                              1,
                              1,
                              ghosted(coefficients),
                              dealii::QGauss<dim>(n_q + 1),
                              dealii::QGauss<dim - 1>(1),
                              integrand)
        .l2;
    }



    template class WaveProblem<1>;
    template class WaveProblem<2>;
    template class WaveProblem<3>;
  } // namespace Physics
} // namespace meshblend
