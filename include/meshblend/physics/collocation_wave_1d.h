#ifndef meshblend_physics_collocation_wave_1d_h
#define meshblend_physics_collocation_wave_1d_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/time/semi_discrete_wave.h>

#include <memory>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The string u_tt = c^2 u_xx by point collocation (seed §7.2): MLS second
     * derivatives (seed eq. 45) at every particle, leap-frog in time. Each
     * end is fixed (u = 0) or free (u' = 0).
     *
     * MLS functions do not interpolate, so the state is not the particle
     * parameters but the collocated quantities d = A~ c: u_h(x_i) at the
     * interior particles and the end condition's value (u_h or u_h') at the
     * ends, which stays zero. Then d'' = -L d with L = -c^2 B A~^{-1},
     * B_ij = psi_j''(x_i) at interior rows and zero at the end rows. L is
     * not symmetric, so leap-frog has no exact invariant; the energy is
     * measured by nodal quadrature: 1/2 sum_i V_i (u_t(x_i)^2 +
     * c^2 u_x(x_i)^2).
     */
    class CollocationWave1D : public Time::SemiDiscreteWave
    {
    public:
      /// @p cloud sorted by position, ends first and last.
      CollocationWave1D(const Meshfree::ParticleCloud<1> &cloud,
                        const Meshfree::Kernel<1>        &kernel,
                        unsigned int                      degree,
                        double                            speed,
                        bool                              left_fixed,
                        bool                              right_fixed);

      std::string
      name() const override;
      unsigned int
      size() const override
      {
        return n;
      }
      /// Every DoF, on this rank alone (each rank runs the whole string).
      void
      initialize_vector(Time::StateVector &x) const override;
      void
      apply(const Time::StateVector &x, Time::StateVector &y) const override;
      double
      mass_product(const Time::StateVector &v,
                   const Time::StateVector &w) const override;
      double
      stiffness_product(const Time::StateVector &u,
                        const Time::StateVector &w) const override;
      bool
      is_symmetric() const override
      {
        return false;
      }
      const Neighbours &
      neighbours() const override
      {
        return graph;
      }
      bool
      is_fixed(const dealii::types::global_dof_index i) const override
      {
        return end_rows[i];
      }

      /// The state of the field @p f (its nodal values; zero end rows).
      void
      interpolate(const dealii::Function<1> &f, Time::StateVector &state) const;
      /// u_h(x) of a state.
      double
      value(const Time::StateVector &state, double x) const;
      /// u_h at every particle (the ends included) of a state.
      dealii::Vector<double>
      nodal_values(const Time::StateVector &state) const;
      const Meshfree::ParticleCloud<1> &
      particles() const
      {
        return cloud;
      }

    private:
      /// c = A~^{-1} d.
      void
      parameters(const Time::StateVector &d, dealii::Vector<double> &c) const;

      const Meshfree::ParticleCloud<1>           &cloud;
      const unsigned int                          n;
      const unsigned int                          degree;
      const double                                speed;
      Meshfree::NeighbourSearch<1>                search;
      mutable Meshfree::ShapeFunctionEvaluator<1> evaluator;
      /// Rows: the collocated functional (A~), u_h (A), u_h' (G), c^2 u_h''
      /// (B~).
      dealii::TrilinosWrappers::SparseMatrix collocated, values, slopes,
        curvatures;
      dealii::SolverControl                                   control;
      std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> solver;
      mutable dealii::TrilinosWrappers::MPI::Vector           rhs, result;
      std::vector<bool>                                       end_rows;
      Neighbours                                              graph;
    };
  } // namespace Physics
} // namespace meshblend

#endif
