#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <meshblend/linear_algebra/checkerboard_quotient.h>
#include <meshblend/spaces/checkerboard.h>
#include <meshblend/spaces/efg_space.h>

#include <cmath>
#include <functional>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// The n x n periodic lattice's matrix with entry w(dx, dy) between
  /// nodes dx, dy apart (|dx|, |dy| <= reach), and the checkerboard on it.
  void
  lattice_matrix(const int                               n,
                 const int                               reach,
                 const std::function<double(int, int)>  &w,
                 dealii::TrilinosWrappers::SparseMatrix &A,
                 dealii::TrilinosWrappers::MPI::Vector  &pattern)
  {
    const auto index = [n](int i, int j) {
      return ((i % n + n) % n) * n + (j % n + n) % n;
    };
    dealii::DynamicSparsityPattern dsp(n * n, n * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int a = -reach; a <= reach; ++a)
          for (int b = -reach; b <= reach; ++b)
            dsp.add(index(i, j), index(i + a, j + b));
    A.reinit(dsp);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int a = -reach; a <= reach; ++a)
          for (int b = -reach; b <= reach; ++b)
            A.add(index(i, j), index(i + a, j + b), w(a, b));
    A.compress(dealii::VectorOperation::add);
    pattern.reinit(dealii::complete_index_set(n * n), MPI_COMM_WORLD);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        pattern(index(i, j)) = (i + j) % 2 == 0 ? 1. : -1.;
    pattern.compress(dealii::VectorOperation::insert);
  }
} // namespace

// On a periodic lattice the quotient is a ratio of the matrix's symbol:
// s(pi, pi) / max s. Q1's Laplacian (8/3 and -1/3) has s(pi, pi) = 8/3 and
// its largest value 4 at (pi, 0), so q = 2/3; a Gaussian exp(-r^2 / 2)
// kernel matrix, a stand-in for wide smooth supports, has
// q = (sum (-1)^k e^(-k^2/2) / sum e^(-k^2/2))^2 = 2.07e-4.
TEST(CheckerboardQuotient, IsTheSymbolRatioOnALattice)
{
  dealii::TrilinosWrappers::SparseMatrix A;
  dealii::TrilinosWrappers::MPI::Vector  c;
  lattice_matrix(
    32,
    1,
    [](int a, int b) { return a == 0 && b == 0 ? 8. / 3 : -1. / 3; },
    A,
    c);
  EXPECT_NEAR(LinearAlgebra::checkerboard_quotient(A, c), 2. / 3, 0.02);

  double alternating = 0, sum = 0;
  for (int k = -6; k <= 6; ++k)
    {
      alternating += (k % 2 == 0 ? 1 : -1) * std::exp(-0.5 * k * k);
      sum += std::exp(-0.5 * k * k);
    }
  const double expected = std::pow(alternating / sum, 2);
  lattice_matrix(
    32, 6, [](int a, int b) { return std::exp(-0.5 * (a * a + b * b)); }, A, c);
  EXPECT_NEAR(LinearAlgebra::checkerboard_quotient(A, c) / expected, 1, 0.02);
  EXPECT_NEAR(expected, 2.07e-4, 0.01e-4);
}

// The signs alternate along every edge of the mesh, for particles at the
// vertices of a distorted mesh, and the two colours are equally many.
TEST(CheckerboardSigns, AlternateAlongEveryEdge)
{
  dealii::Triangulation<2> tria;
  dealii::GridGenerator::subdivided_hyper_cube(tria, 6);
  dealii::GridTools::distort_random(0.2, tria, false, 3);
  tria.refine_global(1);
  const Spaces::EFGSpace<2> space(tria, Spaces::EFGSettings());
  const auto                all = dealii::complete_index_set(space.n_dofs());
  const auto signs              = Spaces::checkerboard_signs(tria, space, all);
  const auto positions          = space.positions_of(all);
  ASSERT_EQ(signs.size(), space.n_dofs());
  const auto sign_at = [&](const dealii::Point<2> &x) {
    for (unsigned int i = 0; i < positions.size(); ++i)
      if (positions[i].distance(x) < 1e-12)
        return signs[i];
    ADD_FAILURE() << "no particle at vertex " << x;
    return 0.;
  };
  unsigned int edges = 0;
  for (const auto &cell : tria.active_cell_iterators())
    for (const unsigned int l : cell->line_indices())
      {
        const double a = sign_at(cell->line(l)->vertex(0)),
                     b = sign_at(cell->line(l)->vertex(1));
        EXPECT_EQ(a * b, -1.);
        ++edges;
      }
  EXPECT_GT(edges, 500u);
  double total = 0;
  for (const double s : signs)
    total += s;
  EXPECT_EQ(total, 1.); // 13 x 13 vertices: one more of the corner colour
}
