#include <deal.II/base/function.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <memory>
#include <set>
#include <string>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// The rows of the DoFs of cells at the boundary, where the pattern
  /// still couples every pair (face terms), @p components per DoF.
  std::set<dealii::types::global_dof_index>
  boundary_cell_rows(const dealii::Triangulation<2>      &tria,
                     const Spaces::ApproximationSpace<2> &space,
                     const unsigned int                   components)
  {
    std::set<dealii::types::global_dof_index>    rows;
    std::vector<dealii::types::global_dof_index> dofs;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->at_boundary())
        {
          space.get_dof_indices(cell, dofs);
          for (const auto dof : dofs)
            for (unsigned int c = 0; c < components; ++c)
              rows.insert(components * dof + c);
        }
    return rows;
  }

  /// The stored entries of @p matrix, and those that are exactly zero
  /// with a row or a column away from the boundary cells.
  std::pair<std::size_t, std::size_t>
  interior_stored_zeros(
    const dealii::TrilinosWrappers::SparseMatrix    &matrix,
    const std::set<dealii::types::global_dof_index> &boundary_rows)
  {
    std::size_t stored = 0, zeros = 0;
    for (auto entry = matrix.begin(); entry != matrix.end(); ++entry)
      {
        ++stored;
        if (entry->value() == 0. && (boundary_rows.count(entry->row()) == 0 ||
                                     boundary_rows.count(entry->column()) == 0))
          ++zeros;
      }
    return {stored, zeros};
  }

  /// The unit square in 12 x 12 randomly distorted cells.
  void
  distorted_square(dealii::Triangulation<2> &tria)
  {
    dealii::GridGenerator::subdivided_hyper_cube(tria, 12);
    dealii::GridTools::distort_random(0.2, tria, false, 3);
  }

  /// -Laplace u = 1, u = 0 on boundary id 0, imposed as @p space takes it.
  struct UnitSource
  {
    explicit UnitSource(const Spaces::ApproximationSpace<2> &space)
    {
      data.source        = &source;
      data.dirichlet     = &zero;
      data.dirichlet_ids = {0};
      settings.method    = space.has_boundary_dofs()
                             ? Physics::DirichletMethod::constraints
                             : Physics::DirichletMethod::nitsche;
    }
    UnitSource(const UnitSource &) = delete;

    const dealii::Functions::ConstantFunction<2> source{1.};
    const dealii::Functions::ZeroFunction<2>     zero{1};
    Physics::DiffusionData<2>                    data;
    Physics::DiffusionSettings                   settings;
  };
} // namespace



// The sparsity pattern couples two of a cell's functions only where they
// share a point of the assembly rule (SteadyProblem::point_couplings):
// with the cell clique, 36 % of the 2D degree-1 hybrid's entries were
// stored zeros. Away from the boundary cells (which keep the clique for their
// face terms) no stored entry may be zero, for EFG and the hybrid, degree
// 1 and 2, particles off the lattice, ball and box supports, MLS and
// RKPM, diffusion and elasticity; that the
// pattern misses no nonzero entry is checked by the assembly itself
// (Trilinos refuses an entry outside the pattern).
TEST(Sparsity, StoresNoEntryThatNoAssemblyPointFills)
{
  dealii::Triangulation<2> tria;
  distorted_square(tria);
  std::vector<std::unique_ptr<Spaces::ApproximationSpace<2>>> spaces;
  for (const unsigned int degree : {1u, 2u})
    {
      Spaces::EFGSettings es;
      es.degree       = degree;
      es.perturbation = 0.3;
      spaces.push_back(std::make_unique<Spaces::EFGSpace<2>>(tria, es));
      Spaces::HybridSettings hs;
      hs.degree       = degree;
      hs.perturbation = 0.3;
      spaces.push_back(std::make_unique<Spaces::HybridSpace<2>>(
        tria, std::set<dealii::types::boundary_id>{0}, hs));
    }
  // Box supports with the (truncated) Gaussian, and RKPM.
  Spaces::EFGSettings box;
  box.perturbation = 0.3;
  box.shape        = Meshfree::SupportShape::box;
  box.kernel       = Meshfree::KernelType::gaussian;
  spaces.push_back(std::make_unique<Spaces::EFGSpace<2>>(tria, box));
  Spaces::HybridSettings rkpm;
  rkpm.perturbation = 0.3;
  rkpm.correction   = Meshfree::Correction::rkpm;
  spaces.push_back(std::make_unique<Spaces::HybridSpace<2>>(
    tria, std::set<dealii::types::boundary_id>{0}, rkpm));
  for (const auto &space : spaces)
    {
      UnitSource                   source(*space);
      Physics::DiffusionProblem<2> problem(tria,
                                           *space,
                                           source.data,
                                           source.settings);
      problem.assemble_only();
      const auto [stored, zeros] =
        interior_stored_zeros(problem.matrix(),
                              boundary_cell_rows(tria, *space, 1));
      EXPECT_GT(stored, space->n_dofs()) << space->name();
      EXPECT_EQ(zeros, 0u) << space->name() << ": " << zeros << " of " << stored
                           << " stored entries are zero";
    }

  const dealii::Functions::ConstantFunction<2> force(1., 2);
  const dealii::Functions::ZeroFunction<2>     fixed(2);
  Physics::ElasticityData<2>                   data;
  data.body_force         = &force;
  data.dirichlet          = &fixed;
  data.dirichlet_parts[0] = {true, true};
  Physics::ElasticitySettings   settings;
  Physics::ElasticityProblem<2> problem(tria, *spaces[1], data, settings);
  problem.assemble_only();
  const auto [stored, zeros] =
    interior_stored_zeros(problem.matrix(),
                          boundary_cell_rows(tria, *spaces[1], 2));
  EXPECT_GT(stored, 2 * spaces[1]->n_dofs());
  EXPECT_EQ(zeros, 0u) << "elasticity: " << zeros << " of " << stored
                       << " stored entries are zero";
}



namespace
{
  /// A diffusion problem whose pattern can be switched to the cell clique.
  struct CouplingsSwitch : Physics::DiffusionProblem<2>
  {
    using Physics::DiffusionProblem<2>::DiffusionProblem;
    void
    couple_by_points(const bool by_points)
    {
      couplings_by_points = by_points;
    }
  };
} // namespace



// The other integration schemes: SCNI sums each entry over the face
// midpoints of one sub-cell (CellIntegration::coupling_points), so the
// pattern couples two functions only where both reach a midpoint of a
// common sub-cell (with the cell clique 29 % of the entries of SCNI's EFG
// matrix on the error-against-run-time scene were stored zeros); with the
// stabilisation (beta < 1) the sub-cells of a cell mix and its midpoints
// form one group. Nodal and stress points couple at each cell's own points
// (CellIntegration::cell_points), with least squares too. The negative
// control: the clique (point couplings off) stores zeros here.
TEST(Sparsity, StoresNoEntryThatNoSmoothingDomainOrNodeFills)
{
  dealii::Triangulation<2> tria;
  distorted_square(tria);
  std::vector<std::unique_ptr<Spaces::ApproximationSpace<2>>> spaces;
  Spaces::EFGSettings                                         es;
  es.perturbation = 0.3;
  spaces.push_back(std::make_unique<Spaces::EFGSpace<2>>(tria, es));
  Spaces::HybridSettings hs;
  hs.perturbation = 0.3;
  spaces.push_back(std::make_unique<Spaces::HybridSpace<2>>(
    tria, std::set<dealii::types::boundary_id>{0}, hs));
  using Scheme = Physics::IntegrationScheme;
  const std::vector<std::pair<Scheme, double>> schemes = {
    {Scheme::scni, 1.},
    {Scheme::scni, 0.5},
    {Scheme::nodal, 1.},
    {Scheme::stress_points, 1.},
    {Scheme::nodal_least_squares, 1.}};
  for (const auto &space : spaces)
    for (const auto &[scheme, beta] : schemes)
      for (const bool by_points : {true, false})
        {
          UnitSource source(*space);
          source.settings.integration.scheme             = scheme;
          source.settings.integration.scni_stabilisation = beta;
          CouplingsSwitch problem(tria, *space, source.data, source.settings);
          problem.couple_by_points(by_points);
          problem.assemble_only();
          const auto [stored, zeros] =
            interior_stored_zeros(problem.matrix(),
                                  boundary_cell_rows(tria, *space, 1));
          const std::string what =
            space->name() + ", " + Physics::to_string(scheme) + ", beta " +
            std::to_string(beta) + (by_points ? "" : ", clique");
          EXPECT_GT(stored, space->n_dofs()) << what;
          if (by_points)
            EXPECT_EQ(zeros, 0u) << what << ": " << zeros << " of " << stored
                                 << " stored entries are zero";
          else
            EXPECT_GT(zeros, 0u) << what;
        }
}
