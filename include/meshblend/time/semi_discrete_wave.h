#ifndef meshblend_time_semi_discrete_wave_h
#define meshblend_time_semi_discrete_wave_h

#include <deal.II/base/config.h>

#include <deal.II/lac/vector.h>

#include <string>
#include <vector>

namespace meshblend
{
  namespace Time
  {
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
      /// y = L x.
      virtual void
      apply(const dealii::Vector<double> &x,
            dealii::Vector<double>       &y) const = 0;
      /// v.(M w): the kinetic-energy product.
      virtual double
      mass_product(const dealii::Vector<double> &v,
                   const dealii::Vector<double> &w) const = 0;
      /// u.(K w): the strain-energy product.
      virtual double
      stiffness_product(const dealii::Vector<double> &u,
                        const dealii::Vector<double> &w) const = 0;
      /// The Euclidean norm of @p x over every DoF (on a distributed mesh
      /// a rank's vector holds only the entries near its cells).
      virtual double
      norm(const dealii::Vector<double> &x) const
      {
        return x.l2_norm();
      }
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
      neighbours() const = 0;
      /// Fixed DoFs (velocity stays zero; smoothing leaves them alone).
      virtual const std::vector<bool> &
      fixed() const = 0;
    };

    /**
     * Conservative smoothing of a velocity field (Wen, Hicks & Swegle 1994;
     * seed §6): v_i += alpha sum_j w_ij (v_j - v_i) / sum_j w_ij. With
     * symmetric weights sum_i s_i v_i, s_i = sum_j w_ij, is unchanged, so
     * the smoothing damps node-to-node modes without a net force. alpha in
     * [0, 1/2]: 0 is off, and 1/2 removes a pure +-1 mode in one step on a
     * uniform 1D chain.
     */
    void
    conservative_smoothing(const SemiDiscreteWave &system,
                           double                  alpha,
                           dealii::Vector<double> &velocity);
  } // namespace Time
} // namespace meshblend

#endif
