#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <meshblend/linear_algebra/local_to_global.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace meshblend;

namespace
{
  using dofs_type = std::vector<dealii::types::global_dof_index>;

  /// Random local systems on 60 DoFs: cells of 5 to 20 DoFs in random
  /// order, some with a DoF twice, some entries exactly zero or -0.
  struct RandomSystems
  {
    std::vector<dofs_type>                  dofs;
    std::vector<dealii::FullMatrix<double>> A;
    std::vector<dealii::Vector<double>>     b;

    RandomSystems(const unsigned int n, const unsigned int n_cells)
    {
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> uniform(-1., 1.);
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          dofs_type cell(n);
          for (unsigned int i = 0; i < n; ++i)
            cell[i] = i;
          std::shuffle(cell.begin(), cell.end(), random);
          cell.resize(5 + random() % 16);
          if (c % 7 == 3)
            cell.back() = cell.front();
          dealii::FullMatrix<double> a(cell.size(), cell.size());
          dealii::Vector<double>     v(cell.size());
          for (unsigned int i = 0; i < cell.size(); ++i)
            {
              v(i) = random() % 5 == 0 ? 0. : uniform(random);
              for (unsigned int j = 0; j < cell.size(); ++j)
                a(i, j) = random() % 9 == 0 ? (random() % 2 ? 0. : -0.)
                                            : uniform(random) * 1e3;
            }
          dofs.push_back(cell);
          A.push_back(a);
          b.push_back(v);
        }
    }
  };

  /// A matrix whose pattern holds every pair of each cell's DoFs.
  void
  make_matrix(const RandomSystems                     &systems,
              const dealii::AffineConstraints<double> &constraints,
              const unsigned int                       n,
              dealii::TrilinosWrappers::SparseMatrix  &matrix,
              dealii::TrilinosWrappers::MPI::Vector   &rhs)
  {
    dealii::DynamicSparsityPattern pattern(n, n);
    for (const auto &cell : systems.dofs)
      constraints.add_entries_local_to_global(cell, pattern, false);
    const dealii::IndexSet all = dealii::complete_index_set(n);
    matrix.reinit(all, all, pattern, MPI_COMM_SELF);
    rhs.reinit(all, MPI_COMM_SELF);
  }
} // namespace



TEST(LocalToGlobal, AddsWhatDealIIAddsBitForBit)
{
  const unsigned int n = 60;
  RandomSystems      systems(n, 200);
  // Constrained DoFs (Dirichlet values and one that follows two others)
  // make some local systems go through deal.II; the rest are merged.
  dealii::AffineConstraints<double> constraints;
  constraints.add_line(4);
  constraints.set_inhomogeneity(4, 0.5);
  constraints.add_line(17);
  constraints.add_entry(17, 3, 0.25);
  constraints.add_entry(17, 30, 0.75);
  constraints.close();

  dealii::TrilinosWrappers::SparseMatrix expected, merged;
  dealii::TrilinosWrappers::MPI::Vector  expected_rhs, merged_rhs;
  make_matrix(systems, constraints, n, expected, expected_rhs);
  make_matrix(systems, constraints, n, merged, merged_rhs);
  LinearAlgebra::LocalToGlobal adder;
  for (unsigned int c = 0; c < systems.dofs.size(); ++c)
    {
      constraints.distribute_local_to_global(
        systems.A[c], systems.b[c], systems.dofs[c], expected, expected_rhs);
      adder.add(constraints,
                systems.A[c],
                systems.b[c],
                systems.dofs[c],
                merged,
                merged_rhs);
    }
  expected.compress(dealii::VectorOperation::add);
  merged.compress(dealii::VectorOperation::add);
  expected_rhs.compress(dealii::VectorOperation::add);
  merged_rhs.compress(dealii::VectorOperation::add);
  // Both paths were taken.
  EXPECT_GT(adder.n_merged, 50u);
  EXPECT_GT(adder.n_delegated, 50u);
  unsigned int compared = 0;
  for (auto e = expected.begin(); e != expected.end(); ++e, ++compared)
    EXPECT_EQ(e->value(), merged.el(e->row(), e->column()))
      << "entry (" << e->row() << ", " << e->column() << ")";
  EXPECT_EQ(compared, merged.n_nonzero_elements());
  for (unsigned int i = 0; i < n; ++i)
    EXPECT_EQ(expected_rhs(i), merged_rhs(i)) << "row " << i;
}



TEST(LocalToGlobal, MatrixOnlyAddsWhatDealIIAdds)
{
  const unsigned int                n = 60;
  RandomSystems                     systems(n, 100);
  dealii::AffineConstraints<double> constraints;
  constraints.add_line(9);
  constraints.close();
  dealii::TrilinosWrappers::SparseMatrix expected, merged;
  dealii::TrilinosWrappers::MPI::Vector  rhs;
  make_matrix(systems, constraints, n, expected, rhs);
  make_matrix(systems, constraints, n, merged, rhs);
  LinearAlgebra::LocalToGlobal adder;
  for (unsigned int c = 0; c < systems.dofs.size(); ++c)
    {
      constraints.distribute_local_to_global(systems.A[c],
                                             systems.dofs[c],
                                             expected);
      adder.add(constraints, systems.A[c], systems.dofs[c], merged);
    }
  expected.compress(dealii::VectorOperation::add);
  merged.compress(dealii::VectorOperation::add);
  EXPECT_GT(adder.n_merged, 0u);
  for (auto e = expected.begin(); e != expected.end(); ++e)
    EXPECT_EQ(e->value(), merged.el(e->row(), e->column()));
}



TEST(LocalToGlobal, RefusesANonZeroEntryOutsideThePattern)
{
  dealii::DynamicSparsityPattern pattern(4, 4);
  for (unsigned int i = 0; i < 4; ++i)
    pattern.add(i, i);
  const dealii::IndexSet                 all = dealii::complete_index_set(4);
  dealii::TrilinosWrappers::SparseMatrix matrix;
  matrix.reinit(all, all, pattern, MPI_COMM_SELF);
  dealii::AffineConstraints<double> constraints;
  constraints.close();
  dealii::FullMatrix<double> A(2, 2);
  A.fill(std::vector<double>{1., 2., 3., 4.}.data());
  LinearAlgebra::LocalToGlobal adder;
  EXPECT_THROW(adder.add(constraints, A, dofs_type{0, 1}, matrix),
               dealii::ExceptionBase);
  // Zeros may lie outside it: the pattern leaves out pairs of functions
  // that share no integration point.
  A(0, 1) = A(1, 0) = 0.;
  adder.add(constraints, A, dofs_type{2, 3}, matrix);
  matrix.compress(dealii::VectorOperation::add);
  EXPECT_EQ(matrix.el(2, 2), 1.);
  EXPECT_EQ(matrix.el(3, 3), 4.);
}
