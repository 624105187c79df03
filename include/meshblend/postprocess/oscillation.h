#ifndef meshblend_postprocess_oscillation_h
#define meshblend_postprocess_oscillation_h

#include <vector>

namespace meshblend
{
  namespace Postprocess
  {
    /**
     * The node-to-node oscillation of a string sampled at N + 1 equidistant
     * points with fixed ends (u_0 = u_N = 0): the fraction of the energy of
     * the sine series of the interior samples in its upper third. Zero for
     * a smooth string, large when neighbouring nodes swing against each
     * other, the spurious mode of the seed's string cases.
     */
    double
    high_frequency_fraction(const std::vector<double> &u);

    /// sum |u_k - u_{k-1}|: grows with every spurious wiggle.
    double
    total_variation(const std::vector<double> &u);
  } // namespace Postprocess
} // namespace meshblend

#endif
