#ifndef meshblend_linear_algebra_linear_solver_h
#define meshblend_linear_algebra_linear_solver_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /// Which solver to use and when to stop.
    struct SolverSettings
    {
      /// "auto" (direct up to max_direct_size DoFs, else cg-amg), "direct",
      /// "cg-amg" (CG + ML AMG, SPD systems) or "gmres-amg".
      std::string type = "auto";
      /// The Amesos direct solver: "mumps" (multifrontal, the default: the
      /// meshfree matrices, with their wide stencils, factorise faster than
      /// with KLU, examples/results/direct_solvers_kirsch.csv) or "klu".
      std::string direct = "mumps";
      /// MUMPS's fill-reducing ordering (ICNTL(7)): "auto" takes QAMD (AMD
      /// with quasi-dense row detection) on meshes of dimension 1 and 2 and
      /// MUMPS's own choice (METIS nested dissection here) in 3D. On the 2D
      /// error-against-run-time scene QAMD factorises FEM and the hybrid up
      /// to 2.6 times faster than MUMPS's choice at up to 2e4 DoFs, the
      /// meshfree methods on their finest level about as fast; on the 3D
      /// cube it is 1.5 to 1.8 times slower (examples/results/
      /// direct_ordering.csv, direct_ordering_cube.csv). Or "amd", "qamd",
      /// "amf", "metis", "scotch", "pord", "mumps" (MUMPS's choice). KLU
      /// orders by itself.
      std::string direct_ordering = "auto";
      /// The mesh's dimension, which "auto" orders by (set by the problem).
      unsigned int dimension = 2;
      /// Iterative refinement of a direct solve, with compensated
      /// residuals (compensated_residual): at most this many steps, ended
      /// when a correction reaches the round-off of x. Then x is the
      /// solution of the assembled system to about its last digit,
      /// whatever the pivot order (the number of ranks); the assembled
      /// systems of different rank counts still differ by round-off.
      /// Cost: examples/results/direct_refinement_kirsch.csv.
      unsigned int refinement_steps = 5;
      double       tolerance        = 1e-12; ///< relative to |b|
      unsigned int max_iterations   = 5000;
      unsigned int max_direct_size  = 40000;

      /// ML AMG smoother sweeps (the Chebyshev degree). More sweeps cut the
      /// hybrid's CG iterations but not its run time
      /// (examples/results/amg_smoother_sweeps_hybrid1.csv), so 2 it is.
      unsigned int amg_sweeps = 2;
      /// ML AMG aggregation threshold (drop tolerance of the strength of
      /// connection).
      double amg_aggregation_threshold = 1e-4;
      /// Unknowns per node of an interleaved vector field (elasticity:
      /// dim, DoF i is component i % components). ML then aggregates nodes,
      /// not scalar DoFs, and keeps one constant mode per component.
      unsigned int components = 1;
      /// Let ML print its hierarchy (levels, aggregates, smoother, set-up
      /// times) to stdout, to see what the AMG made of a matrix.
      bool amg_details = false;

      /// Declares Solver/* (but Assembly threads, which the assembly
      /// declares) with these members' initialisers as defaults.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads Solver/* of @p prm into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// What a solve did, for tables and summary files.
    struct SolverReport
    {
      std::string  solver;
      unsigned int iterations = 0;
      /// The refinement steps after a direct solve that improved x.
      unsigned int refinement_steps = 0;
      double       residual         = 0; ///< final |b - A x| / |b|
      /**
       * The condition number of the preconditioned matrix as the Krylov
       * solver estimates it when it stops (CG: the extreme eigenvalues of
       * its Lanczos matrix; GMRES: the singular values of the Hessenberg
       * matrix of its last restart cycle); NaN for a direct solve. A kernel
       * or particle layout whose modes escape the AMG smoother shows here
       * long before the iteration limit.
       */
      double condition_estimate = std::numeric_limits<double>::quiet_NaN();
      /// The checkerboard's energy against the largest a smoother sees
      /// (checkerboard_quotient(), on the particles' rows where there are
      /// particles; of order 1 for FE_Q, far below for supports that hide
      /// it); NaN where not measured (a distributed mesh).
      double checkerboard_quotient = std::numeric_limits<double>::quiet_NaN();
      /// The entries the matrix stores, on all ranks: what every product,
      /// the AMG set-up and a factorisation pay for (a pattern that keeps
      /// pairs of functions sharing no integration point stores zeros).
      std::uint64_t stored_entries = 0;
      /// The solves with this matrix: 1, or the outer iterations of a
      /// NextRightHandSide (the augmented Lagrangian's pressure updates),
      /// each reusing the factors or the AMG hierarchy of the first.
      unsigned int solves = 0;
      /// The outer iteration's last relative change (its pressure, for
      /// the augmented Lagrangian); NaN without one.
      double outer_change = std::numeric_limits<double>::quiet_NaN();
      /// Wall time to set up the preconditioner (AMG) or factorise (MUMPS or
      /// KLU), and of the iterations or the triangular solves.
      double setup_seconds = 0, solve_seconds = 0;
    };

    /**
     * An outer iteration around the solves of one matrix: called with the
     * solution x of each solve, it writes the next right-hand side into b,
     * its relative change into the last argument, and returns whether to
     * solve again. The matrix is factorised (or its
     * AMG set up) once, so that each further solve costs a triangular
     * solve (or a warm-started CG).
     */
    using NextRightHandSide =
      std::function<bool(const dealii::TrilinosWrappers::MPI::Vector &x,
                         dealii::TrilinosWrappers::MPI::Vector       &b,
                         double                                      &change)>;

    /**
     * Solves A x = b with the configured Trilinos solver, and again with
     * each right-hand side that @p next gives (none if empty). A solver that
     * does not converge within its iteration limit throws with the
     * iteration count, the residual reached and what to change. The
     * residual reported is that of the last solve.
     */
    SolverReport
    solve(const dealii::TrilinosWrappers::SparseMatrix &A,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b,
          const SolverSettings                         &settings,
          const NextRightHandSide                      &next = {});
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
