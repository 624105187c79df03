#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/thread_local_storage.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <meshblend/boundary/face_terms.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/linear_algebra/local_constraints.h>
#include <meshblend/physics/cell_product.h>
#include <meshblend/physics/dilatation_patches.h>
#include <meshblend/physics/elastic_least_squares.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/physics/incompatible_modes.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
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
    } // namespace



    template <int dim>
    ElasticityProblem<dim>::ElasticityProblem(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const ElasticityData<dim>             &data,
      const ElasticitySettings              &settings)
        : SteadyProblem<dim>(triangulation, space, settings, dim)
        , data(data)
        , patches(space)
        , augmented(data.augmented_lagrangian)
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
      AssertThrow(!data.incompatible_modes || data.projected_dilatation,
                  dealii::ExcMessage("The incompatible modes come with "
                                     "B-bar: Elasticity/Locking remedy = "
                                     "B-bar + incompatible modes."));
      AssertThrow(!data.augmented_lagrangian.enabled ||
                    data.projected_dilatation,
                  dealii::ExcMessage(
                    "Elasticity/Incompressibility solve = augmented "
                    "Lagrangian iterates on B-bar's pressure: set "
                    "Elasticity/Locking remedy = B-bar (or B-bar + "
                    "incompatible modes)."));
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
    ElasticityData<dim>::lame(const dealii::types::material_id m) const
    {
      const auto   it  = per_material.find(m);
      const auto  &mat = it == per_material.end() ? material : it->second;
      const double E = mat.youngs_modulus, nu = mat.poisson_ratio;
      const double mu     = E / (2 * (1 + nu));
      double       lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
      if (plane_stress)
        lambda = 2 * lambda * mu / (lambda + 2 * mu);
      return {lambda, mu};
    }



    template <int dim>
    dealii::SymmetricTensor<2, dim>
    ElasticityData<dim>::stress(const dealii::Tensor<2, dim>    &grad_u,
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
      LinearAlgebra::prepare_constraints(
        triangulation, space, this->partition, dim, constraints);
      // The scalar space's boundary constraints of each component, lifted
      // to it; their lines (the own cells' DoFs) are found once.
      dealii::AffineConstraints<double> scalar;
      if (settings.method == DirichletMethod::constraints)
        LinearAlgebra::prepare_constraints(
          triangulation, space, this->partition, 1, scalar);
      const dealii::IndexSet scalar_lines = scalar.get_local_lines();
      if (settings.method == DirichletMethod::constraints)
        for (unsigned int c = 0; c < dim; ++c)
          {
            std::set<dealii::types::boundary_id> ids;
            for (const auto &[id, mask] : data.dirichlet_parts)
              if (mask[c])
                ids.insert(id);
            if (ids.empty())
              continue;
            scalar.reinit(scalar_lines);
            space.make_dirichlet_constraints(
              ids, ComponentOf<dim>(*data.dirichlet, c), scalar);
            for (const auto &line : scalar.get_lines())
              {
                const auto row = dim * line.index + c;
                if (!constraints.can_store_line(row))
                  continue;
                constraints.add_line(row);
                for (const auto &[column, weight] : line.entries)
                  constraints.add_entry(row, dim * column + c, weight);
                constraints.set_inhomogeneity(row, line.inhomogeneity);
              }
          }
      constraints.close();

      if (data.projected_dilatation)
        check_patches_on_one_rank();
      std::vector<dealii::types::global_dof_index> vector_dofs;
      dealii::Table<2, bool>                       mask;
      // B-bar projects div u over a whole cell: every pair couples.
      this->couplings_by_points = !data.projected_dilatation;
      auto      &couplings      = this->point_couplings();
      const auto cell_system =
        [&](const cell_iterator &cell, auto &scalar_dofs, const auto &add) {
          const bool by_points = couplings(cell, scalar_dofs, mask);
          LinearAlgebra::interleaved_dofs(scalar_dofs, dim, vector_dofs);
          if (by_points)
            add(vector_dofs, mask);
          else
            add(vector_dofs);
          if (data.projected_dilatation && patches.patched(cell) &&
              patches.designated(cell))
            add_patch_couplings(cell, scalar_dofs, vector_dofs, add);
        };
      this->distribute_dofs(n, {}, cell_system);
      results.method = space.name();
      augmented.reinit(triangulation.n_active_cells());
    }



    namespace
    {
      /// What one WorkStream worker reuses from cell to cell.
      template <int dim>
      struct ElasticityScratch
      {
        Spaces::CellShapeData<dim>          cd, fd;
        std::vector<dealii::Tensor<1, dim>> test_gradients;
        CellProduct                         product;
        dealii::Vector<double>              force{dim};
        DilatationProjection<dim>           projection;
        PatchShapeData<dim>                 patch;
        /// The parent whose patch @p projection holds (siblings follow one
        /// another in the cell loop), invalid after a cell's own.
        typename dealii::Triangulation<dim>::cell_iterator patch_parent;
        bool                                               has_patch = false;
        IncompatibleModes<dim>                             modes;
      };

      /// The patch of @p cell into the scratch's projection (unless it
      /// holds it already), and the cell's shape data and test gradients
      /// from it.
      template <int dim>
      void
      take_from_patch(
        const DilatationPatches<dim>                  &patches,
        const CellIntegration<dim>                    &integration,
        const VariationallyConsistentIntegration<dim> &vci,
        const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
        ElasticityScratch<dim> &scratch)
      {
        using cell_iterator =
          typename dealii::Triangulation<dim>::active_cell_iterator;
        if (!(scratch.has_patch && scratch.patch_parent == cell->parent()))
          {
            project_over_patch<dim>(
              patches,
              cell,
              [&](const cell_iterator                 &c,
                  Spaces::CellShapeData<dim>          &d,
                  std::vector<dealii::Tensor<1, dim>> &tests) {
                integration.reinit(c, d);
                vci.corrected_gradients(d, tests);
              },
              scratch.patch,
              scratch.projection);
            scratch.patch_parent = cell->parent();
            scratch.has_patch    = true;
          }
        const auto &cells = scratch.patch.cells;
        const auto  k =
          std::find(cells.begin(), cells.end(), cell) - cells.begin();
        scratch.cd             = scratch.patch.data[k];
        scratch.test_gradients = scratch.patch.tests[k];
      }


      /**
       * The cell matrix sum_q JxW (lambda div v div u + 2 mu eps(v) : eps(u))
       * from the dim x dim blocks M_ef(i, j) = sum_q JxW (grad v_i)_e (grad
       * u_j)_f, all of them one product in the vectorized unit
       * (BatchedProducts::combine) as the diffusion cell matrix is:
       * A((i, c), (j, d)) = lambda M_cd + mu M_dc + [c = d] mu sum_e M_ee,
       * with (i, c) test function i in direction c. Without VCI the lower
       * triangle is mirrored: the matrix stays exactly symmetric.
       */
      template <int dim>
      void
      elastic_cell_matrix(const Spaces::CellShapeData<dim>          &cd,
                          const std::vector<dealii::Tensor<1, dim>> &test,
                          const double                               lambda,
                          const double                               mu,
                          const bool                                 symmetric,
                          ElasticityScratch<dim>                    &scratch,
                          dealii::FullMatrix<double>                &A)
      {
        const unsigned int n = cd.n_dofs(), n_q = cd.n_points(), rows = dim * n;
        auto              &product = scratch.product;
        product.reinit(rows, n_q, rows);
        auto              &T = product.T, &G = product.G;
        const auto        &M     = product.out;
        const unsigned int n_pad = product.n_pad;
        // T((e, i), q) = JxW (grad v_i)_e, G(q, (f, j)) = (grad u_j)_f.
        for (unsigned int q = 0; q < n_q; ++q)
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int e = 0; e < dim; ++e)
              {
                T[(e * n + i) * n_q + q] = cd.JxW[q] * test[q * n + i][e];
                G[q * n_pad + e * n + i] = cd.gradients[q * n + i][e];
              }
        product.multiply();
        const auto block_of = [&](unsigned int e, unsigned int f) {
          return &M[e * n * n_pad + f * n];
        };
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double *M_cd = block_of(c, d), *M_dc = block_of(d, c);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  {
                    double a =
                      lambda * M_cd[i * n_pad + j] + mu * M_dc[i * n_pad + j];
                    if (c == d)
                      for (unsigned int e = 0; e < dim; ++e)
                        a += mu * block_of(e, e)[i * n_pad + j];
                    A(dim * i + c, dim * j + d) = a;
                  }
            }
        if (symmetric)
          for (unsigned int a = 0; a < rows; ++a)
            for (unsigned int b = 0; b < a; ++b)
              A(b, a) = A(a, b);
      }
    } // namespace



    template <int dim>
    void
    ElasticityProblem<dim>::check_patches_on_one_rank() const
    {
      // A patch is assembled where its first cell is: a partition that
      // splits it would leave the other cells' functions unknown there.
      std::vector<cell_iterator> cells;
      std::string                split;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (split.empty() && partition.is_mine(cell->active_cell_index()) &&
            patches.patched(cell))
          {
            patches.cells(cell, cells);
            for (const auto &c : cells)
              if (!partition.is_mine(c->active_cell_index()))
                split = cell->id().to_string();
          }
      const bool any_split = dealii::Utilities::MPI::max(split.empty() ? 0 : 1,
                                                         partition.comm()) > 0;
      AssertThrow(!any_split,
                  dealii::ExcMessage(
                    "Elasticity/Locking remedy = B-bar of degree " +
                    std::to_string(space.degree()) +
                    " projects div u over each family of sibling cells where "
                    "particles live, and the partition of the mesh among the "
                    "MPI ranks splits such a family" +
                    (split.empty() ? std::string()
                                   : " (of cell " + split + ")") +
                    ". Run on one rank, or on a mesh whose partition keeps "
                    "sibling cells together."));
    }



    template <int dim>
    template <typename Add>
    void
    ElasticityProblem<dim>::add_patch_couplings(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &scalar_dofs,
      std::vector<dealii::types::global_dof_index> &vector_dofs,
      const Add                                    &add) const
    {
      std::vector<cell_iterator> cells;
      patches.cells(cell, cells);
      std::vector<dealii::types::global_dof_index> all;
      for (const auto &c : cells)
        {
          Assert(partition.is_mine(c->active_cell_index()),
                 dealii::ExcInternalError());
          space.get_dof_indices(c, scalar_dofs);
          all.insert(all.end(), scalar_dofs.begin(), scalar_dofs.end());
        }
      std::sort(all.begin(), all.end());
      all.erase(std::unique(all.begin(), all.end()), all.end());
      LinearAlgebra::interleaved_dofs(all, dim, vector_dofs);
      add(vector_dofs);
    }



    template <int dim>
    void
    ElasticityProblem<dim>::assemble_system()
    {
      const auto worker = [&](const cell_iterator    &cell,
                              ElasticityScratch<dim> &scratch,
                              LocalSystems           &systems) {
        auto &cd                = scratch.cd;
        const auto [lambda, mu] = lame(cell->material_id());
        // The (possibly VCI-corrected) test gradients.
        auto &test_gradients = scratch.test_gradients;
        // B-bar over a family of siblings evaluates the family's cells
        // together; each of them then takes its own data from the patch
        // (siblings follow one another in the cell loop).
        const bool patched = data.projected_dilatation && patches.patched(cell);
        if (patched)
          take_from_patch(patches, integration, vci, cell, scratch);
        else
          {
            integration.reinit(cell, cd);
            vci.corrected_gradients(cd, test_gradients);
          }
        const unsigned int n    = cd.n_dofs();
        auto              &part = systems.next(dim * n);
        auto              &A    = part.A;
        auto              &b    = part.b;
        // With B-bar lambda meets the projected divergence below instead.
        // Q1 cells with incompatible modes take the full lambda div div:
        // mean dilatation would leave the modes' volumetric strain free.
        const bool modes = data.incompatible_modes &&
                           IncompatibleModes<dim>::applies(
                             space, cell, cd, integration.gauss_rule());
        const bool   projected        = data.projected_dilatation && !modes;
        const double lambda_pointwise = projected ? 0. : lambda;
        // r in place of lambda under the augmented Lagrangian (its blocks).
        const double lambda_projected = augmented.penalty(lambda, mu);
        elastic_cell_matrix(
          cd, test_gradients, lambda_pointwise, mu, !vci.active(), scratch, A);
        if (data.body_force)
          for (unsigned int q = 0; q < cd.n_points(); ++q)
            {
              data.body_force->vector_value(cd.points[q], scratch.force);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int c = 0; c < dim; ++c)
                  b(dim * i + c) +=
                    scratch.force[c] * cd.value(i, q) * cd.JxW[q];
            }
        if (!cd.hessians.empty())
          add_elastic_least_squares(cd,
                                    integration.least_squares_factor(),
                                    lambda,
                                    mu,
                                    data.body_force,
                                    scratch.force,
                                    part);
        // B-bar on one cell, or (patched) over the family of siblings,
        // whose first cell adds the patch's volumetric term below.
        Assert(!patched || projected, dealii::ExcInternalError());
        if (projected && !patched)
          {
            scratch.projection.reinit(patches.degree(),
                                      cell->center(),
                                      cell->diameter(),
                                      cd,
                                      test_gradients);
            scratch.has_patch = false;
          }
        if (modes)
          scratch.modes.condense(cell,
                                 integration.gauss_rule(),
                                 cd,
                                 test_gradients,
                                 mu,
                                 lambda_pointwise,
                                 A);
        LinearAlgebra::interleaved_dofs(cd.dofs, dim, part.dofs);
        // The volumetric term after the cell's part is complete (a block
        // of its own at a Nitsche face or on a patch: next() may move the
        // parts).
        if (projected && (!patched || patches.designated(cell)))
          add_volumetric_block(cell,
                               cd.dofs,
                               patched ? &scratch.patch : nullptr,
                               part,
                               scratch.projection,
                               scratch.fd,
                               lambda,
                               lambda_projected,
                               systems);
        if (cell->at_boundary())
          assemble_faces(cell,
                         patched ? scratch.patch.dofs : cd.dofs,
                         projected ? &scratch.projection : nullptr,
                         scratch.fd,
                         systems);
      };
      this->assemble_cells(worker, ElasticityScratch<dim>());
    }



    template <int dim>
    LinearAlgebra::NextRightHandSide
    ElasticityProblem<dim>::outer_iteration()
    {
      return augmented.outer_iteration(constraints,
                                       system_rhs,
                                       owned_dofs,
                                       this->read_dofs(),
                                       partition.comm());
    }



    template <int dim>
    void
    ElasticityProblem<dim>::compute_errors()
    {
      ErrorIntegrand<dim> integrand;
      integrand.exact = data.exact;
      // Under B-bar the energy is that of the projected operator, with the
      // pressure error: 2 mu |eps(e)|^2 + lambda (div u - Pi div u_h)^2 (the
      // full lambda (div e)^2 grows like sqrt(lambda) although the method
      // converges: div u_h is small only in projection). Each thread keeps
      // its own projection cache.
      using Projected  = ProjectedDivergence<dim>;
      auto projections = std::make_shared<
        dealii::Threads::ThreadLocalStorage<std::shared_ptr<Projected>>>();
      integrand.energy_density =
        [this,
         projections](const cell_iterator      &cell,
                      const dealii::Point<dim> &x,
                      dealii::ArrayView<const double>,
                      dealii::ArrayView<const dealii::Tensor<1, dim>> grad_e) {
          dealii::Tensor<2, dim> grad;
          for (unsigned int c = 0; c < dim; ++c)
            grad[c] = grad_e[c];
          if (!data.projected_dilatation)
            return dealii::scalar_product(stress(grad, cell->material_id()),
                                          dealii::symmetrize(grad));
          auto &projection = projections->get();
          if (!projection)
            {
              projection = std::make_shared<Projected>(space, solution_vector);
              if (settings.method == DirichletMethod::nitsche)
                projection->set_correction(nitsche_pressure_correction(
                  space, solution_vector, dirichlet_faces()));
            }
          const auto [lambda, mu] = lame(cell->material_id());
          double div_u            = 0;
          for (unsigned int c = 0; c < dim; ++c)
            div_u += data.exact->gradient(x, c)[c];
          const double pressure_error = projection->value(cell, x) - div_u;
          const auto   eps            = dealii::symmetrize(grad);
          return 2 * mu * (eps * eps) +
                 lambda * pressure_error * pressure_error;
        };
      integrand.dirichlet       = data.dirichlet;
      integrand.dirichlet_parts = data.dirichlet_parts;
      this->integrate_errors(integrand);
    }



    template struct ElasticityData<1>;
    template struct ElasticityData<2>;
    template struct ElasticityData<3>;
    template class ElasticityProblem<1>;
    template class ElasticityProblem<2>;
    template class ElasticityProblem<3>;
  } // namespace Physics
} // namespace meshblend
