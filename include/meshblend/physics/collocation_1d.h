#ifndef meshblend_physics_collocation_1d_h
#define meshblend_physics_collocation_1d_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>

#include <meshblend/linear_algebra/linear_solver.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>

#include <memory>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /// A boundary condition at one end of a 1D collocation problem.
    struct EndCondition
    {
      enum Type
      {
        /// u = value.
        dirichlet,
        /// u' = value.
        neumann,
        /// No condition: the equation itself is collocated at the end
        /// (first-order problems need a condition at one end only).
        none
      };
      Type   type  = none;
      double value = 0;
    };

    /**
     * Strong-form (point) collocation in 1D (seed §4.1): the equation
     * a u'' + b u' + c u = f is enforced at every particle, with MLS second
     * derivatives (seed eq. 45), and end conditions replace the equation at
     * the end particles. MLS functions do not interpolate, so every
     * condition is written on u_h(x_i) = sum_j psi_j(x_i) u_j.
     */
    class Collocation1D
    {
    public:
      struct Coefficients
      {
        double a = 0, b = 0, c = 0;
      };

      /// @p cloud must be sorted by position, ends first and last.
      Collocation1D(const Meshfree::ParticleCloud<1> &cloud,
                    const Meshfree::Kernel<1>        &kernel,
                    unsigned int                      degree);

      /// Solves for the particle parameters u_j (one Trilinos system).
      LinearAlgebra::SolverReport
      solve(const Coefficients                  &coefficients,
            const dealii::Function<1>           &f,
            const EndCondition                  &left,
            const EndCondition                  &right,
            const LinearAlgebra::SolverSettings &solver = {});

      /// u_h and u_h' at @p x.
      double
      value(double x) const;
      double
      derivative(double x) const;

    private:
      const Meshfree::ParticleCloud<1>           &cloud;
      Meshfree::NeighbourSearch<1>                search;
      mutable Meshfree::ShapeFunctionEvaluator<1> evaluator;
      std::vector<double>                         coefficients;
    };
  } // namespace Physics
} // namespace meshblend

#endif
