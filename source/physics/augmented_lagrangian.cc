#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/vector.h>

#include <meshblend/io/parameters.h>
#include <meshblend/physics/augmented_lagrangian.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace meshblend
{
  namespace Physics
  {
    void
    AugmentedLagrangian::Settings::declare_parameters(
      dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const Settings defaults;
      declare(prm,
              "Incompressibility solve",
              defaults.enabled ? "augmented Lagrangian" : "B-bar matrix",
              Selection("B-bar matrix|augmented Lagrangian"),
              "With B-bar: B-bar matrix puts lambda into the matrix (one "
              "solve; near nu = 1/2 its rounding, about lambda / mu times "
              "that at nu = 0.3, limits the accuracy). augmented Lagrangian "
              "solves the mixed (u, p) problem that B-bar condenses: the "
              "matrix takes r = factor mu in place of lambda and the "
              "pressure of each cell or patch is updated until u settles "
              "(Fortin-Glowinski), to the same solution without that "
              "round-off, one factorisation and a solve per update. Weak "
              "displacements are held too: Nitsche's lambda terms in the "
              "pressure of the corrected divergence, the penalty's in "
              "multipliers of the faces' normal-flux moments.");
      declare(prm,
              "Augmented Lagrangian factor",
              IO::parameter_text(defaults.factor),
              Double(1, 1e8),
              "r / mu. Each plain update cuts the pressure error by about mu "
              "/ (mu + r beta^2) (beta: the inf-sup constant); the matrix's "
              "round-off grows with r. Cells with lambda < r take lambda.");
      declare(prm,
              "Augmented Lagrangian tolerance",
              IO::parameter_text(defaults.tolerance),
              Double(1e-15, 1e-2),
              "The updates stop when the pressure update's residual |g(P) - "
              "P| / |g(P)| is at most this.");
      declare(prm,
              "Augmented Lagrangian acceleration",
              IO::parameter_text(defaults.acceleration),
              Integer(0, 100),
              "The last updates that Anderson mixing combines (GMRES on the "
              "pressure, in effect), for pressure modes that the "
              "displacements hardly see and that the plain update settles "
              "slowly (the meshfree patches). 0: the plain update.");
      declare(prm,
              "Augmented Lagrangian max updates",
              IO::parameter_text(defaults.max_updates),
              Integer(1, 100000),
              "More pressure updates than this is an error.");
    }



    void
    AugmentedLagrangian::Settings::parse_parameters(
      dealii::ParameterHandler &prm)
    {
      enabled   = prm.get("Incompressibility solve") == "augmented Lagrangian";
      factor    = prm.get_double("Augmented Lagrangian factor");
      tolerance = prm.get_double("Augmented Lagrangian tolerance");
      acceleration = prm.get_integer("Augmented Lagrangian acceleration");
      max_updates  = prm.get_integer("Augmented Lagrangian max updates");
    }



    AugmentedLagrangian::AugmentedLagrangian(const Settings &settings)
        : parameters(settings)
    {}



    LinearAlgebra::NextRightHandSide
    AugmentedLagrangian::outer_iteration(
      const dealii::AffineConstraints<double>     &constraints,
      const dealii::TrilinosWrappers::MPI::Vector &rhs,
      const dealii::IndexSet                      &owned,
      const dealii::IndexSet                      &relevant,
      const MPI_Comm                               comm)
    {
      if (!parameters.enabled)
        return {};
      // The updates done, the smallest residual so far and the updates
      // since it last halved.
      struct State
      {
        unsigned int updates = 0, since_best = 0;
        double       best = 1;
      };
      auto state = std::make_shared<State>();
      return [this, state, &constraints, &rhs, owned, relevant, comm](
               const dealii::TrilinosWrappers::MPI::Vector &x,
               dealii::TrilinosWrappers::MPI::Vector       &b,
               double                                      &change) {
        // The pressures of the solution with its constraints, read where
        // the rank's blocks need it.
        dealii::TrilinosWrappers::MPI::Vector u(x);
        constraints.distribute(u);
        dealii::TrilinosWrappers::MPI::Vector ghosted(owned, relevant, comm);
        ghosted = u;
        b       = 0;
        // 0 where every block has r = lambda: the first solve was B-bar's.
        change = update(ghosted, constraints, b, comm);
        b.compress(dealii::VectorOperation::add);
        b += rhs;
        const unsigned int updates = ++state->updates;
        // The iteration stops on the residual of the fixed point, |g(P) -
        // P| / |g(P)|, not on the change of P or u: Anderson's mixing can
        // stall with both nearly still away from the fixed point.
        const auto &s = parameters;
        if (change <= s.tolerance)
          return false;
        // A residual that has not halved in 10 updates has met the accuracy
        // of the solves (an iterative solver's tolerance): below 1e-6 that
        // is kept (summary.json's outer_change says where it ended), above
        // it the solves are too inexact for the pressure.
        if (change < 0.5 * state->best)
          {
            state->best       = change;
            state->since_best = 0;
          }
        else if (++state->since_best >= 10)
          {
            std::ostringstream stalled;
            stalled << std::scientific << std::setprecision(3)
                    << "The augmented Lagrangian's pressure residual stalls "
                       "at "
                    << change << " (relative) after " << updates
                    << " updates: the solves are too inexact for the "
                       "pressure to settle. Use Solver/Type = direct or a "
                       "smaller Solver/Tolerance.";
            AssertThrow(change <= 1e-6, dealii::ExcMessage(stalled.str()));
            return false;
          }
        std::ostringstream message;
        message << std::scientific << std::setprecision(3)
                << "The augmented Lagrangian's update " << updates
                << " left a pressure residual of " << change
                << " (relative), above its "
                << "tolerance " << s.tolerance << ", at the limit of "
                << s.max_updates
                << " updates (Elasticity/Augmented Lagrangian max updates). "
                   "Raise Elasticity/Augmented Lagrangian factor (fewer "
                   "updates, a larger round-off), its acceleration (if 0) "
                   "or its update limit, or loosen its tolerance.";
        AssertThrow(updates < s.max_updates, dealii::ExcMessage(message.str()));
        return true;
      };
    }



    double
    AugmentedLagrangian::penalty(const double lambda, const double mu) const
    {
      // Beyond lambda the update would amplify the pressure modes that no
      // displacement sees (its factor 1 - r / lambda below -1); at lambda it
      // is B-bar in one solve.
      return parameters.enabled ? std::min(parameters.factor * mu, lambda)
                                : lambda;
    }



    void
    AugmentedLagrangian::reinit(const unsigned int n_blocks)
    {
      blocks.clear();
      if (parameters.enabled)
        blocks.resize(n_blocks);
      pressure.clear();
      last_f.clear();
      last_g.clear();
      history_f.clear();
      history_g.clear();
    }



    void
    AugmentedLagrangian::set_block(
      const unsigned int                                  i,
      const std::vector<dealii::types::global_dof_index> &dofs,
      const dealii::FullMatrix<double>                   &D,
      const dealii::FullMatrix<double>                   &G_v,
      const double                                        lambda,
      const double                                        r)
    {
      set_block(i, dofs, D, G_v, {}, lambda, r);
    }



    void
    AugmentedLagrangian::set_block(
      const unsigned int                                  i,
      const std::vector<dealii::types::global_dof_index> &dofs,
      const dealii::FullMatrix<double>                   &D,
      const dealii::FullMatrix<double>                   &G_v,
      const std::vector<double>                          &shift,
      const double                                        lambda,
      const double                                        r)
    {
      if (!parameters.enabled)
        return;
      Assert(i < blocks.size(), dealii::ExcIndexRange(i, 0, blocks.size()));
      Assert(D.n() == dofs.size() && G_v.n() == dofs.size() && D.m() == G_v.m(),
             dealii::ExcInternalError());
      Assert(shift.empty() || shift.size() == D.m(),
             dealii::ExcInternalError());
      auto &b  = blocks[i];
      b.dofs   = dofs;
      b.D      = D;
      b.G_v    = G_v;
      b.shift  = shift;
      b.lambda = lambda;
      b.r      = r;
    }



    void
    AugmentedLagrangian::set_block_with_penalty_faces(
      const unsigned int                                  i,
      const std::vector<dealii::types::global_dof_index> &dofs,
      const dealii::FullMatrix<double>                   &D,
      const dealii::FullMatrix<double>                   &G_v,
      const DirichletFaceMoments                         &faces,
      const double                                        lambda,
      const double                                        r)
    {
      if (!parameters.enabled)
        return;
      const unsigned int n = dofs.size(), n_b = D.m(), n_w = faces.w.size(),
                         n_projected = D.n();
      dealii::FullMatrix<double> stacked_D(n_b + n_w, n),
        stacked_G(n_b + n_w, n);
      std::vector<double> shift(n_b + n_w, 0.);
      for (unsigned int k = 0; k < n_b; ++k)
        for (unsigned int j = 0; j < n_projected; ++j)
          {
            stacked_D(k, j) = D(k, j);
            stacked_G(k, j) = G_v(k, j);
          }
      for (unsigned int a = 0; a < n_w; ++a)
        {
          Assert(faces.w[a].size() == n, dealii::ExcInternalError());
          for (unsigned int j = 0; j < n; ++j)
            {
              stacked_D(n_b + a, j) = faces.s[a] * faces.w[a][j];
              stacked_G(n_b + a, j) = faces.w[a][j];
            }
          shift[n_b + a] = faces.s[a] * faces.w_g[a];
        }
      set_block(i, dofs, stacked_D, stacked_G, shift, lambda, r);
    }



    double
    AugmentedLagrangian::update(
      const dealii::TrilinosWrappers::MPI::Vector &u,
      const dealii::AffineConstraints<double>     &constraints,
      dealii::TrilinosWrappers::MPI::Vector       &correction,
      const MPI_Comm                               comm)
    {
      // The pressures start at 0, laid out block after block.
      if (pressure.empty())
        {
          std::size_t n = 0;
          for (auto &b : blocks)
            {
              b.offset = n;
              n += b.dofs.empty() ? 0 : b.D.m();
            }
          pressure.assign(n, 0.);
        }
      // g = (1 - r / lambda) P + r D u, block by block.
      std::vector<double> g(pressure.size());
      std::vector<double> u_local;
      double              kept = 0;
      for (const auto &b : blocks)
        {
          if (b.dofs.empty())
            continue;
          const unsigned int n = b.dofs.size(), m = b.D.m();
          u_local.resize(n);
          for (unsigned int j = 0; j < n; ++j)
            u_local[j] = u(b.dofs[j]);
          const double keep = keep_factor(b);
          kept              = std::max(kept, keep != 0. ? 1. : 0.);
          for (unsigned int k = 0; k < m; ++k)
            {
              double d = b.shift.empty() ? 0. : -b.shift[k];
              for (unsigned int j = 0; j < n; ++j)
                d += b.D(k, j) * u_local[j];
              g[b.offset + k] = keep * pressure[b.offset + k] + b.r * d;
            }
        }
      // Where every block has r = lambda the first solve was B-bar's.
      if (dealii::Utilities::MPI::max(kept, comm) == 0.)
        {
          pressure = g;
          return 0.;
        }
      double              residual = 0;
      std::vector<double> next     = accelerated(g, comm, residual);
      pressure.swap(next);
      // -(1 - r / lambda) G_v^T P into the right-hand side.
      dealii::Vector<double> local;
      for (const auto &b : blocks)
        {
          const double keep = keep_factor(b);
          if (b.dofs.empty() || keep == 0.)
            continue;
          const unsigned int n = b.dofs.size(), m = b.D.m();
          local.reinit(n);
          for (unsigned int k = 0; k < m; ++k)
            for (unsigned int j = 0; j < n; ++j)
              local(j) -= keep * b.G_v(k, j) * pressure[b.offset + k];
          constraints.distribute_local_to_global(local, b.dofs, correction);
        }
      return residual;
    }



    double
    AugmentedLagrangian::keep_factor(const Block &b)
    {
      // 1 - r / lambda, exactly 0 where r = lambda (compressible cells).
      return b.r == b.lambda ? 0. : 1. - b.r / b.lambda;
    }



    std::vector<double>
    AugmentedLagrangian::accelerated(const std::vector<double> &g,
                                     const MPI_Comm             comm,
                                     double                    &residual)
    {
      // Anderson mixing (Walker & Ni 2011, type II): with f = g - P and the
      // differences dF, dG of the last few f and g, the next pressure is
      // g - dG gamma, gamma minimising |f - dF gamma|. For this linear map
      // it is GMRES on the pressure's Schur complement in disguise: the
      // plain update contracts by mu / (mu + r s) per mode, slowly where
      // the displacements hardly see a pressure mode (small s).
      std::vector<double> f(g.size());
      {
        double ff = 0, gg = 0;
        for (std::size_t i = 0; i < g.size(); ++i)
          {
            f[i] = g[i] - pressure[i];
            ff += f[i] * f[i];
            gg += g[i] * g[i];
          }
        ff       = dealii::Utilities::MPI::sum(ff, comm);
        gg       = dealii::Utilities::MPI::sum(gg, comm);
        residual = gg > 0 ? std::sqrt(ff / gg) : 0.;
      }
      if (parameters.acceleration > 0 && !last_f.empty())
        {
          std::vector<double> df(g.size()), dg(g.size());
          for (std::size_t i = 0; i < g.size(); ++i)
            {
              df[i] = f[i] - last_f[i];
              dg[i] = g[i] - last_g[i];
            }
          history_f.push_back(std::move(df));
          history_g.push_back(std::move(dg));
          if (history_f.size() > parameters.acceleration)
            {
              history_f.erase(history_f.begin());
              history_g.erase(history_g.begin());
            }
        }
      last_f               = f;
      last_g               = g;
      const unsigned int m = history_f.size();
      if (m == 0)
        return g;
      // The normal equations, summed over the ranks, scaled to a unit
      // diagonal and solved by a singular value decomposition (columns
      // that have become dependent get no weight).
      std::vector<double> products(m * m + m, 0.);
      for (unsigned int a = 0; a < m; ++a)
        {
          for (unsigned int b = 0; b <= a; ++b)
            {
              double s = 0;
              for (std::size_t i = 0; i < g.size(); ++i)
                s += history_f[a][i] * history_f[b][i];
              products[a * m + b] = s;
            }
          double s = 0;
          for (std::size_t i = 0; i < g.size(); ++i)
            s += history_f[a][i] * f[i];
          products[m * m + a] = s;
        }
      dealii::Utilities::MPI::sum(products, comm, products);
      Eigen::MatrixXd N(m, m);
      Eigen::VectorXd rhs(m), scale(m);
      for (unsigned int a = 0; a < m; ++a)
        scale(a) =
          products[a * m + a] > 0 ? 1. / std::sqrt(products[a * m + a]) : 0.;
      for (unsigned int a = 0; a < m; ++a)
        {
          for (unsigned int b = 0; b <= a; ++b)
            N(a, b) = N(b, a) = products[a * m + b] * scale(a) * scale(b);
          rhs(a) = products[m * m + a] * scale(a);
        }
      // Singular values below 1e-10 of the largest (dependent columns)
      // get no weight.
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(N,
                                            Eigen::ComputeThinU |
                                              Eigen::ComputeThinV);
      svd.setThreshold(1e-10);
      const Eigen::VectorXd gamma = scale.cwiseProduct(svd.solve(rhs));
      if (!gamma.allFinite())
        {
          history_f.clear();
          history_g.clear();
          return g;
        }
      std::vector<double> next = g;
      for (unsigned int a = 0; a < m; ++a)
        for (std::size_t i = 0; i < g.size(); ++i)
          next[i] -= gamma(a) * history_g[a][i];
      return next;
    }



  } // namespace Physics
} // namespace meshblend
