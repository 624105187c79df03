#ifndef meshblend_time_critical_time_step_h
#define meshblend_time_critical_time_step_h

#include <meshblend/time/semi_discrete_wave.h>

namespace meshblend
{
  namespace Time
  {
    struct CriticalTimeStep
    {
      /// The largest |eigenvalue| of L found.
      double lambda_max = 0;
      /// 2 / sqrt(lambda_max): leap-frog is stable below it.
      double       dt         = 0;
      unsigned int iterations = 0;
      /// Relative change of the estimate over the last iterations.
      double change = 0;
    };

    /**
     * The critical leap-frog step of u'' = -L u, 2 / sqrt(lambda_max(L)),
     * from a fixed pseudo-random start (so that runs repeat): by Lanczos
     * in the mass inner product when M and K are symmetric (L is then
     * self-adjoint in it, and the largest Ritz value approaches
     * lambda_max from below, so the step it gives is an upper bound that
     * tightens with the iterations), by power iteration on the norm ratio
     * otherwise (collocation). The iteration stops when the estimate
     * changes by less than @p tolerance (relative; 0: 1e-10 for Lanczos,
     * 1e-6 for the power iteration) over 10 (Lanczos) or 20 (power)
     * iterations, or after @p max_iterations. A scene's CFL number is the
     * safety margin on top.
     *
     * Lanczos because the power iteration's Rayleigh quotient stalls in a
     * cluster at the top of the spectrum: on the membrane's Q2 + 2 hybrid
     * with the Wendland kernel it stopped 9e-4 below lambda_max, at a
     * point that depended on the start vector (and so on the DoF
     * numbering of a distributed mesh).
     */
    CriticalTimeStep
    critical_time_step(const SemiDiscreteWave &system,
                       double                  tolerance      = 0,
                       unsigned int            max_iterations = 20000);
  } // namespace Time
} // namespace meshblend

#endif
