#ifndef meshblend_time_semi_discrete_wave_h
#define meshblend_time_semi_discrete_wave_h

#include <deal.II/base/config.h>

#include <deal.II/base/types.h>

#include <deal.II/lac/trilinos_vector.h>

#include <cstdint>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Time
  {
    /**
     * The state of a semi-discrete wave: displacement or velocity
     * coefficients. A rank holds the entries of the DoFs it owns only (the
     * system lays it out, SemiDiscreteWave::initialize_vector), so that
     * the time loop and the critical step's Lanczos vectors never hold a
     * vector of global length; readers take a ghosted copy.
     */
    using StateVector = dealii::TrilinosWrappers::MPI::Vector;

    /**
     * A wave equation after discretization in space, u'' = -L u, seen only
     * through what an explicit integrator needs. Galerkin methods have
     * L = M^{-1} K (mass and stiffness); collocation has L = -c^2 B A^{-1}
     * on nodal values. Fixed DoFs are rows of L that are zero, so that
     * u'' = 0 keeps them where they started.
     *
     * The energy is E = 1/2 v.(M v) + 1/2 u.(K u) in the products below;
     * for a symmetric pair (M, K) leap-frog conserves a discrete form of it
     * exactly (see LeapFrog), which is what makes a drift a symptom.
     */
    class SemiDiscreteWave
    {
    public:
      virtual ~SemiDiscreteWave() = default;

      /// A short name for tables and messages ("fem-q1", "collocation-2").
      virtual std::string
      name() const = 0;
      virtual unsigned int
      size() const = 0;
      /// @p x laid out as the system's states (the rank's own DoFs), zero.
      virtual void
      initialize_vector(StateVector &x) const = 0;
      /// y = L x (@p y is laid out like @p x when it is not already).
      virtual void
      apply(const StateVector &x, StateVector &y) const = 0;
      /// v.(M w): the kinetic-energy product.
      virtual double
      mass_product(const StateVector &v, const StateVector &w) const = 0;
      /// u.(K w): the strain-energy product.
      virtual double
      stiffness_product(const StateVector &u, const StateVector &w) const = 0;
      /// Whether M and K are symmetric (then leap-frog has an invariant).
      virtual bool
      is_symmetric() const = 0;

      /**
       * The neighbours j of each DoF i with symmetric weights w_ij > 0,
       * for conservative smoothing. Empty when the space has none.
       */
      struct Neighbours
      {
        std::vector<std::vector<unsigned int>> indices;
        std::vector<std::vector<double>>       weights;
      };
      virtual const Neighbours &
      neighbours() const;
      /**
       * Conservative smoothing of @p velocity with parameter @p alpha
       * (conservative_smoothing() below). The default smooths over
       * neighbours() on one process; a system whose states are split over
       * ranks does it with its own distributed operator.
       */
      virtual void
      smooth(double alpha, StateVector &velocity) const;
      /// Whether DoF @p i is fixed (velocity stays zero; smoothing leaves it
      /// alone). Asked for the DoFs a rank owns only.
      virtual bool
      is_fixed(dealii::types::global_dof_index i) const = 0;
      /**
       * A name for each owned DoF (in the order of a state's owned
       * entries) that does not depend on how the DoFs are numbered, such as
       * a hash of where the DoF sits. The critical step's start vector is
       * drawn from these names, so that the same problem numbered
       * otherwise (on a distributed mesh) starts from the same function and
       * its Lanczos iteration stops at the same estimate. By default the
       * DoF indices themselves.
       */
      virtual std::vector<std::uint64_t>
      dof_names() const;
    };

    /**
     * Conservative smoothing of a velocity field (Wen, Hicks & Swegle 1994;
     * seed §6): v_i += alpha sum_j w_ij (v_j - v_i) / sum_j w_ij. With
     * symmetric weights sum_i s_i v_i, s_i = sum_j w_ij, is unchanged, so
     * the smoothing damps node-to-node modes without a net force. alpha in
     * [0, 1/2]: 0 is off, and 1/2 removes a pure +-1 mode in one step on a
     * uniform 1D chain. It reads every DoF's neighbours, so it runs where
     * a rank owns every DoF (SemiDiscreteWave::smooth() by default;
     * Physics::WaveProblem smooths with a distributed matrix instead).
     */
    void
    conservative_smoothing(const SemiDiscreteWave &system,
                           double                  alpha,
                           StateVector            &velocity);
  } // namespace Time
} // namespace meshblend

#endif
