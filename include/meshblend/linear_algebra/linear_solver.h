#ifndef meshblend_linear_algebra_linear_solver_h
#define meshblend_linear_algebra_linear_solver_h

#include <deal.II/base/config.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /// Which solver to use and when to stop.
    struct SolverSettings
    {
      /// "auto" (direct up to max_direct_size DoFs, else cg-amg), "direct"
      /// (Amesos KLU), "cg-amg" (CG + ML AMG, SPD systems) or "gmres-amg".
      std::string  type            = "auto";
      double       tolerance       = 1e-12; ///< relative to |b|
      unsigned int max_iterations  = 5000;
      unsigned int max_direct_size = 40000;
    };

    /// What a solve did, for tables and summary files.
    struct SolverReport
    {
      std::string  solver;
      unsigned int iterations = 0;
      double       residual   = 0; ///< final |b - A x| / |b|
      /// Wall time to set up the preconditioner (AMG) or factorise (KLU),
      /// and of the iterations or the triangular solves.
      double setup_seconds = 0, solve_seconds = 0;
    };

    /**
     * Solves A x = b with the configured Trilinos solver. A solver that does
     * not converge within its iteration limit throws with the iteration
     * count, the residual reached and what to change.
     */
    SolverReport
    solve(const dealii::TrilinosWrappers::SparseMatrix &A,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b,
          const SolverSettings                         &settings);
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
