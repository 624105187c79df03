#ifndef meshblend_physics_solve_results_h
#define meshblend_physics_solve_results_h

#include <deal.II/base/config.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/types.h>

#include <meshblend/linear_algebra/linear_solver.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// Errors, sizes and costs of one solve of any problem.
    struct SolveResults
    {
      std::string                     method;
      unsigned int                    n_cells = 0;
      dealii::types::global_dof_index n_dofs  = 0;
      /// Lagrange multipliers (included in n_dofs).
      dealii::types::global_dof_index n_multipliers = 0;
      double                          h = 0; ///< largest cell diameter
      /// Against the exact solution: L2 norm, H1 seminorm, energy norm.
      double l2 = 0, h1 = 0, energy = 0;
      /// The L2 norm and H1 seminorm of u_h (where there is an exact
      /// solution): the scale of the errors. Two runs whose discrete
      /// systems differ by round-off (another summation order, another
      /// number of ranks) have errors that differ by about cond(A) 1e-16
      /// of these, however small the errors themselves are.
      double solution_l2 = 0, solution_h1 = 0;
      /// The L2 and H1 errors restricted to the cells of each zone (FE,
      /// transition, meshfree; Spaces::Zone order): where the error lives.
      std::array<double, 3> l2_by_zone{{0, 0, 0}}, h1_by_zone{{0, 0, 0}};
      double                boundary_max = 0; ///< max |u_h - g| on Gamma_D
      /// How far u_h, at the error quadrature points, leaves the range
      /// [min u, max u] of the exact solution there and of the Dirichlet
      /// data on the boundary (0 when it stays inside): the over- and
      /// undershoot at a boundary or interior layer.
      double                      overshoot = 0;
      LinearAlgebra::SolverReport solver;
      double                      max_condition_number = 0;
      /// The fewest particles covering a point with a moment matrix.
      unsigned int min_covering = 0;
      /// Wall time per phase and "total".
      std::map<std::string, double> seconds;
      /// On several ranks: the DoFs each rank owns and the ghost DoFs it
      /// holds besides (LinearAlgebra::DofDistribution); empty on one.
      std::vector<dealii::types::global_dof_index> owned_dofs_per_rank,
        ghost_dofs_per_rank;
      /// On several ranks: the summed cost of each rank's own cells
      /// (LinearAlgebra::cost_per_rank), which the partition balances.
      std::vector<unsigned long long> cost_per_rank;
      /// Whether the mesh of these ranks was distributed (p4est) rather
      /// than shared.
      bool distributed_mesh = false;
      /// Problem-specific outputs (e.g. a tip deflection), by name.
      std::map<std::string, double> quantities;
    };

    /**
     * Fills results.seconds from the problem's phase @p timer: every phase,
     * their "total", and the finer splits inside them (the linear solver's
     * preconditioner and iterations from results.solver, and the space's
     * own @p space_phases such as neighbour search and shape functions).
     */
    void
    record_seconds(const dealii::TimerOutput           &timer,
                   const std::map<std::string, double> &space_phases,
                   SolveResults                        &results);

    /**
     * Sets results.max_condition_number and results.min_covering from
     * this rank's @p condition_number and @p covering (the space's, after
     * assembly), reduced over the ranks of @p communicator. A rank with no
     * meshfree point reports covering 0, which is not a minimum.
     */
    void
    record_space_quality(double        condition_number,
                         unsigned int  covering,
                         MPI_Comm      communicator,
                         SolveResults &results);
  } // namespace Physics
} // namespace meshblend

#endif
