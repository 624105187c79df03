#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>

#include <meshblend/linear_algebra/local_constraints.h>

#include <gtest/gtest.h>

using namespace meshblend;

// A rank of a distributed mesh whose DoFs are 0..99 and whose boundary
// DoF carries the number 999999 of a million: without local lines the
// constraints keep an array of a million entries; after localizing they
// hold the rank's 101 lines, with the same entries and inhomogeneities.
TEST(LocalConstraints, StoreTheRanksLinesOnlyAndKeepThem)
{
  const dealii::types::global_dof_index n = 1000000, far = n - 1;
  dealii::IndexSet                      relevant(n);
  relevant.add_range(0, 100);
  dealii::AffineConstraints<double> constraints;
  constraints.add_line(far);
  constraints.add_entry(far, 5, 0.5);
  constraints.set_inhomogeneity(far, 2.);
  constraints.add_line(7);
  constraints.set_inhomogeneity(7, -1.);
  constraints.close();
  const auto before = constraints.memory_consumption();
  EXPECT_GT(before, n * sizeof(dealii::types::global_dof_index));

  LinearAlgebra::localize_constraints(relevant, constraints);
  EXPECT_LT(constraints.memory_consumption(), before / 100);
  dealii::IndexSet expected = relevant;
  expected.add_index(far);
  EXPECT_EQ(constraints.get_local_lines(), expected);
  EXPECT_EQ(constraints.n_constraints(), 2u);
  EXPECT_TRUE(constraints.is_constrained(far));
  EXPECT_TRUE(constraints.is_constrained(7));
  EXPECT_FALSE(constraints.is_constrained(5));
  EXPECT_EQ(constraints.get_inhomogeneity(far), 2.);
  EXPECT_EQ(constraints.get_inhomogeneity(7), -1.);
  const auto *entries = constraints.get_constraint_entries(far);
  ASSERT_NE(entries, nullptr);
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_EQ((*entries)[0].first, 5u);
  EXPECT_EQ((*entries)[0].second, 0.5);
}
