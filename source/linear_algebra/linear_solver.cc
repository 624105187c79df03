#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <meshblend/io/memory.h>
#include <meshblend/io/parameters.h>
#include <meshblend/linear_algebra/compensated_residual.h>
#include <meshblend/linear_algebra/linear_solver.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_Vector.h>
#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <memory>
#include <sstream>
#include <utility>

namespace meshblend
{
  namespace LinearAlgebra
  {
    void
    SolverSettings::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const SolverSettings defaults;
      prm.enter_subsection("Solver");
      declare(prm,
              "Type",
              defaults.type,
              Selection("auto|direct|cg-amg|gmres-amg"),
              "auto: the direct solver up to " +
                std::to_string(defaults.max_direct_size) +
                " DoFs, else CG + ML AMG (GMRES for non-symmetric systems).");
      declare(prm,
              "Direct solver",
              defaults.direct,
              Selection("mumps|klu"),
              "The Amesos direct solver: MUMPS (multifrontal; faster than KLU "
              "on meshfree matrices) or KLU.");
      declare(prm,
              "Direct ordering",
              defaults.direct_ordering,
              Selection("auto|amd|qamd|amf|metis|scotch|pord|mumps"),
              "MUMPS's fill-reducing ordering (ICNTL(7)). auto: QAMD (AMD "
              "with dense-row detection) on 1D and 2D meshes, where it "
              "factorises faster than MUMPS's own choice, and MUMPS's "
              "choice (METIS nested dissection) in 3D; mumps: MUMPS's "
              "choice everywhere. KLU orders by itself: leave auto with "
              "Direct solver = klu.");
      declare(prm,
              "Refinement steps",
              IO::parameter_text(defaults.refinement_steps),
              Integer(0, 20),
              "At most this many steps of iterative refinement after a "
              "direct solve, with residuals as accurate as in twice double "
              "precision, until a correction falls to the round-off of the "
              "solution: its digits then no longer depend on the pivot "
              "order. 0 keeps the factorisation's solution.");
      declare(prm,
              "AMG smoother sweeps",
              IO::parameter_text(defaults.amg_sweeps),
              Integer(1, 20),
              "Chebyshev smoother degree of the ML AMG. More sweeps cut the "
              "iterations on meshfree matrices, not the run time.");
      declare(prm,
              "AMG aggregation threshold",
              IO::parameter_text(defaults.amg_aggregation_threshold),
              Double(0, 1),
              "Strength-of-connection threshold of the ML AMG aggregation.");
      declare(prm,
              "AMG details",
              IO::parameter_text(defaults.amg_details),
              Bool(),
              "Let ML print its hierarchy (levels, aggregates, smoother) to "
              "stdout.");
      declare(prm,
              "Tolerance",
              IO::parameter_text(defaults.tolerance),
              Double(1e-16, 1e-2),
              "Relative residual of the iterative solvers.");
      declare(prm,
              "Max iterations",
              IO::parameter_text(defaults.max_iterations),
              Integer(1),
              "Iteration limit; exceeding it is an error.");
      prm.leave_subsection();
    }



    void
    SolverSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      type                      = prm.get("Type");
      direct                    = prm.get("Direct solver");
      direct_ordering           = prm.get("Direct ordering");
      refinement_steps          = prm.get_integer("Refinement steps");
      amg_sweeps                = prm.get_integer("AMG smoother sweeps");
      amg_aggregation_threshold = prm.get_double("AMG aggregation threshold");
      amg_details               = prm.get_bool("AMG details");
      tolerance                 = prm.get_double("Tolerance");
      max_iterations            = prm.get_integer("Max iterations");
      prm.leave_subsection();
    }



    namespace
    {
      double
      relative_residual(const dealii::TrilinosWrappers::SparseMatrix &A,
                        const dealii::TrilinosWrappers::MPI::Vector  &x,
                        const dealii::TrilinosWrappers::MPI::Vector  &b)
      {
        dealii::TrilinosWrappers::MPI::Vector r(b);
        A.vmult(r, x);
        r -= b;
        const double nb = b.l2_norm();
        return nb > 0 ? r.l2_norm() / nb : r.l2_norm();
      }
    } // namespace



    namespace
    {
      using Clock = std::chrono::steady_clock;

      double
      seconds_since(const Clock::time_point t0)
      {
        return std::chrono::duration<double>(Clock::now() - t0).count();
      }



      /// MUMPS's ICNTL(7) for Solver/Direct ordering.
      int
      mumps_ordering(const SolverSettings &settings)
      {
        const std::string &o = settings.direct_ordering;
        if (o == "auto")
          return settings.dimension <= 2 ? 6 : 7;
        const std::pair<const char *, int> codes[] = {{"amd", 0},
                                                      {"amf", 2},
                                                      {"scotch", 3},
                                                      {"pord", 4},
                                                      {"metis", 5},
                                                      {"qamd", 6},
                                                      {"mumps", 7}};
        for (const auto &[name, code] : codes)
          if (o == name)
            return code;
        AssertThrow(false,
                    dealii::ExcMessage("Unknown Solver/Direct ordering '" + o +
                                       "'; use auto, amd, qamd, amf, metis, "
                                       "scotch, pord or mumps."));
        return 7;
      }



      /// Whether A has a zero on its diagonal on any rank: the multiplier
      /// block of a saddle-point system (Lagrange multipliers).
      bool
      has_zero_diagonal(const dealii::TrilinosWrappers::SparseMatrix &A)
      {
        Epetra_Vector diagonal(A.trilinos_matrix().RowMap());
        A.trilinos_matrix().ExtractDiagonalCopy(diagonal);
        int zero = 0;
        for (int i = 0; i < diagonal.MyLength() && zero == 0; ++i)
          zero = diagonal[i] == 0. ? 1 : 0;
        return dealii::Utilities::MPI::max(zero, A.get_mpi_communicator()) > 0;
      }



      /**
       * Amesos KLU or MUMPS: factor, then solve. MUMPS pivots within each
       * front only where a pivot is at least CNTL(1) times the largest entry
       * of its column there (0.01 by default). A saddle-point matrix has
       * zeros on its multiplier block's diagonal, and at 0.01 MUMPS accepts
       * pivots that leave it numerically singular (INFO(1) = -10 on the
       * coarsest level of efg_lagrange_1_square.prm); 0.5 delays them to
       * where a larger pivot exists. Other matrices keep the default: 0.5
       * costs 20 % more on the Kirsch plate's EFG matrix.
       */
      void
      solve_direct(const dealii::TrilinosWrappers::SparseMatrix &A,
                   dealii::TrilinosWrappers::MPI::Vector        &x,
                   dealii::TrilinosWrappers::MPI::Vector        &b,
                   const SolverSettings                         &settings,
                   const NextRightHandSide                      &next,
                   SolverReport                                 &report)
      {
        auto                 t0 = Clock::now();
        Epetra_LinearProblem problem(
          const_cast<Epetra_CrsMatrix *>(&A.trilinos_matrix()),
          &x.trilinos_vector(),
          const_cast<Epetra_MultiVector *>(
            static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
        const std::string name =
          settings.direct == "klu" ? "Amesos_Klu" : "Amesos_Mumps";
        Amesos                             factory;
        std::unique_ptr<Amesos_BaseSolver> solver(
          factory.Create(name, problem));
        AssertThrow(solver != nullptr,
                    dealii::ExcMessage("This Trilinos has no " + name +
                                       "; set Solver/Direct solver to the "
                                       "other one."));
        Teuchos::ParameterList parameters;
        if (settings.direct == "mumps" && has_zero_diagonal(A))
          parameters.sublist("mumps").set("CNTL(1)", 0.5);
        if (settings.direct == "mumps")
          parameters.sublist("mumps").set("ICNTL(7)", mumps_ordering(settings));
        solver->SetParameters(parameters);
        const auto check = [&](const int error, const char *phase) {
          AssertThrow(error == 0,
                      dealii::ExcMessage(
                        name + " failed in its " + phase + " (error " +
                        std::to_string(error) +
                        "): the system matrix is singular to working "
                        "precision or the factors do not fit in memory. "
                        "Check the boundary conditions and the moment-matrix "
                        "condition numbers in summary.json, or try the "
                        "other Solver/Direct solver."));
        };
        check(solver->SymbolicFactorization(), "symbolic factorisation");
        check(solver->NumericFactorization(), "numeric factorisation");
        report.setup_seconds = seconds_since(t0);
        t0                   = Clock::now();
        report.iterations    = 1;
        dealii::TrilinosWrappers::MPI::Vector r(b), d(x);
        do
          {
            problem.SetLHS(&x.trilinos_vector());
            problem.SetRHS(&b.trilinos_vector());
            check(solver->Solve(), "solve");
            ++report.solves;
            // Iterative refinement: x += A^-1 (b - A x) with the factors,
            // the residual compensated (compensated_residual), while the
            // corrections shrink (the first to below half of x: where
            // cond(A) 1e-16 nears 1 a correction is as large as x and no
            // better) and are above x's own round-off.
            double previous = x.linfty_norm();
            for (unsigned int step = 0; step < settings.refinement_steps;
                 ++step)
              {
                compensated_residual(A, x, b, r);
                d = 0;
                problem.SetLHS(&d.trilinos_vector());
                problem.SetRHS(&r.trilinos_vector());
                check(solver->Solve(), "refinement solve");
                const double size = d.linfty_norm();
                if (!(size < 0.5 * previous))
                  break; // not contracting (singular to working precision)
                x += d;
                ++report.refinement_steps;
                previous = size;
                if (size <=
                    std::numeric_limits<double>::epsilon() * x.linfty_norm())
                  break;
              }
        } while (next && next(x, b, report.outer_change));
        report.solve_seconds = seconds_since(t0);
      }



      /// One CG or GMRES solve of A x = b, from x, preconditioned by @p amg.
      void
      solve_krylov(const std::string                               &type,
                   const dealii::TrilinosWrappers::SparseMatrix    &A,
                   dealii::TrilinosWrappers::MPI::Vector           &x,
                   const dealii::TrilinosWrappers::MPI::Vector     &b,
                   const SolverSettings                            &settings,
                   const dealii::TrilinosWrappers::PreconditionAMG &amg,
                   SolverReport                                    &report)
      {
        const double          target = settings.tolerance * b.l2_norm();
        dealii::SolverControl control(settings.max_iterations,
                                      std::max(target, 1e-300),
                                      false,
                                      false);
        try
          {
            if (type == "cg-amg")
              {
                dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg(
                  control);
                cg.connect_condition_number_slot(
                  [&report](const double c) { report.condition_estimate = c; });
                cg.solve(A, x, b, amg);
              }
            else
              {
                dealii::SolverGMRES<dealii::TrilinosWrappers::MPI::Vector>
                  gmres(
                    control,
                    dealii::SolverGMRES<dealii::TrilinosWrappers::MPI::Vector>::
                      AdditionalData(100));
                gmres.connect_condition_number_slot(
                  [&report](const double c) { report.condition_estimate = c; });
                gmres.solve(A, x, b, amg);
              }
          }
        catch (const dealii::SolverControl::NoConvergence &e)
          {
            std::ostringstream message;
            message << "The " << type << " solver did not converge: after "
                    << e.last_step << " iterations the residual is "
                    << std::scientific << std::setprecision(3)
                    << e.last_residual << " (target " << target
                    << "). Raise the iteration limit, loosen the tolerance, "
                       "or use the direct solver.";
            AssertThrow(false, dealii::ExcMessage(message.str()));
          }
        report.iterations += control.last_step();
      }



      /// CG or GMRES preconditioned by ML's AMG (one constant mode per
      /// component of a vector problem).
      void
      solve_iteratively(const std::string                            &type,
                        const dealii::TrilinosWrappers::SparseMatrix &A,
                        dealii::TrilinosWrappers::MPI::Vector        &x,
                        dealii::TrilinosWrappers::MPI::Vector        &b,
                        const SolverSettings                         &settings,
                        const NextRightHandSide                      &next,
                        SolverReport                                 &report)
      {
        auto                                      t0 = Clock::now();
        dealii::TrilinosWrappers::PreconditionAMG amg;
        dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = true;
        data.smoother_sweeps       = settings.amg_sweeps;
        data.aggregation_threshold = settings.amg_aggregation_threshold;
        data.output_details        = settings.amg_details;
        if (settings.components > 1)
          {
            // One constant mode per component of the interleaved field.
            data.constant_modes.assign(settings.components,
                                       std::vector<bool>(A.m(), false));
            for (unsigned int i = 0; i < A.m(); ++i)
              data.constant_modes[i % settings.components][i] = true;
          }
        {
          const IO::LargeBlocksFromTheSystem unmapped_when_freed;
          amg.initialize(A, data);
        }
        report.setup_seconds = seconds_since(t0);
        t0                   = Clock::now();
        // Each solve of an outer iteration starts from the last solution.
        do
          {
            solve_krylov(type, A, x, b, settings, amg, report);
            ++report.solves;
        } while (next && next(x, b, report.outer_change));
        report.solve_seconds = seconds_since(t0);
      }
    } // namespace



    SolverReport
    solve(const dealii::TrilinosWrappers::SparseMatrix &A,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b,
          const SolverSettings                         &settings,
          const NextRightHandSide                      &next)
    {
      std::string type = settings.type;
      if (type == "auto")
        type = A.m() <= settings.max_direct_size ? "direct" : "cg-amg";
      AssertThrow(type == "direct" || type == "cg-amg" || type == "gmres-amg",
                  dealii::ExcMessage("Unknown solver '" + settings.type +
                                     "'; use auto, direct, cg-amg or "
                                     "gmres-amg."));
      AssertThrow(settings.direct == "mumps" || settings.direct == "klu",
                  dealii::ExcMessage("Unknown direct solver '" +
                                     settings.direct + "'; use mumps or klu."));
      SolverReport report;
      report.solver         = type;
      report.stored_entries = A.n_nonzero_elements();
      dealii::TrilinosWrappers::MPI::Vector rhs(b); // the outer iteration's
      if (type == "direct")
        solve_direct(A, x, rhs, settings, next, report);
      else
        solve_iteratively(type, A, x, rhs, settings, next, report);
      report.residual = relative_residual(A, x, rhs);
      AssertThrow(std::isfinite(report.residual),
                  dealii::ExcMessage("The linear solve produced NaN or Inf; "
                                     "the system matrix is singular or "
                                     "badly scaled."));
      // A backward-stable factorisation leaves a residual near round-off;
      // far above it, the matrix is singular to working precision and x is
      // not a solution, whatever it looks like.
      AssertThrow(report.residual <= std::max(1e-6, 10 * settings.tolerance),
                  dealii::ExcMessage(
                    "The " + report.solver +
                    " solve left a relative residual of " +
                    std::to_string(report.residual) +
                    ": the system is singular to working precision (check "
                    "the boundary conditions, the moment-matrix condition "
                    "numbers in summary.json, and nu close to 0.5)."));
      return report;
    }
  } // namespace LinearAlgebra
} // namespace meshblend
