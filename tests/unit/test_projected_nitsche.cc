#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <meshblend/physics/projected_nitsche.h>

#include <Eigen/Dense>

#include "test_helpers.h"

using namespace meshblend;

// Nitsche's projected terms as a completed square
// (physics/projected_nitsche.h): Y^T X = G^T D - D^T E - E^T D + E^T M^{-1} E
// (the bulk, both consistency terms and exactly the penalty share that
// coercivity needs), symmetric and positive semi-definite without VCI, and Y^T
// x_g = -(D^T - E^T M^{-1}) e_g, Nitsche's data terms. A sign or a transpose
// wrong in E fails the comparison; a penalty share below E^T M^{-1} E fails the
// eigenvalues.
TEST(ProjectedNitsche, CompletesTheSquare)
{
  const unsigned int         n_b = 3, n_projected = 8, n = 10, n_w = 4;
  dealii::FullMatrix<double> M(n_b, n_b), M_inverse(n_b, n_b),
    D(n_b, n_projected), G(n_b, n_projected);
  unsigned int seed   = 1;
  const auto   random = [&seed]() {
    seed = seed * 1103515245u + 12345u;
    return double(seed % 10007) / 10007. - 0.5;
  };
  for (unsigned int k = 0; k < n_b; ++k)
    for (unsigned int l = 0; l <= k; ++l)
      M(k, l) = M(l, k) = (k == l ? 2. : 0.) + 0.3 * random();
  M_inverse.invert(M);
  for (unsigned int k = 0; k < n_b; ++k)
    for (unsigned int j = 0; j < n_projected; ++j)
      G(k, j) = random();
  M_inverse.mmult(D, G);
  Physics::DirichletFaceMoments faces;
  faces.w.assign(n_w, std::vector<double>(n));
  faces.T.assign(n_w, std::vector<double>(n_b));
  faces.w_g.resize(n_w);
  for (unsigned int a = 0; a < n_w; ++a)
    {
      for (auto &v : faces.w[a])
        v = random();
      for (auto &v : faces.T[a])
        v = random();
      faces.w_g[a] = random();
    }
  const auto c = Physics::corrected_divergence(D, G, M_inverse, faces);
  // E, e_g and the expected matrix and data, written out.
  dealii::FullMatrix<double> E(n_b, n), expected(n, n);
  std::vector<double>        e_g(n_b, 0.), data(n, 0.);
  for (unsigned int k = 0; k < n_b; ++k)
    for (unsigned int a = 0; a < n_w; ++a)
      {
        e_g[k] += faces.T[a][k] * faces.w_g[a];
        for (unsigned int j = 0; j < n; ++j)
          E(k, j) += faces.T[a][k] * faces.w[a][j];
      }
  const auto Dx = [&](unsigned int k, unsigned int j) {
    return j < n_projected ? D(k, j) : 0.;
  };
  for (unsigned int i = 0; i < n; ++i)
    {
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int k = 0; k < n_b; ++k)
          {
            expected(i, j) += (i < n_projected ? G(k, i) : 0.) * Dx(k, j) -
                              Dx(k, i) * E(k, j) - E(k, i) * Dx(k, j);
            for (unsigned int l = 0; l < n_b; ++l)
              expected(i, j) += E(k, i) * M_inverse(k, l) * E(l, j);
          }
      for (unsigned int k = 0; k < n_b; ++k)
        {
          data[i] -= Dx(k, i) * e_g[k];
          for (unsigned int l = 0; l < n_b; ++l)
            data[i] += E(k, i) * M_inverse(k, l) * e_g[l];
        }
    }
  dealii::FullMatrix<double> A(n, n);
  dealii::Vector<double>     b(n);
  Physics::add_corrected_volumetric(1., c, A, b);
  Eigen::MatrixXd symmetric(n, n);
  for (unsigned int i = 0; i < n; ++i)
    {
      EXPECT_NEAR(b(i), data[i], 1e-12) << i;
      for (unsigned int j = 0; j < n; ++j)
        {
          EXPECT_NEAR(A(i, j), expected(i, j), 1e-12) << i << ", " << j;
          EXPECT_NEAR(A(i, j), A(j, i), 1e-12) << i << ", " << j;
          symmetric(i, j) = 0.5 * (A(i, j) + A(j, i));
        }
    }
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric)
              .eigenvalues()
              .minCoeff(),
            -1e-12);
}
