#ifndef meshblend_spaces_coupling_h
#define meshblend_spaces_coupling_h

#include <string>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * How the hybrid joins its FE band and its particles (DESIGN §2).
     *
     * - blended (Huerta & Fernandez-Mendez 2000): particles outside the
     *   band only; on transition cells their functions are corrected so
     *   that FE part plus particles reproduce the polynomials of the degree.
     * - bridging (Wagner & Liu 2001, hierarchical enrichment): particles
     *   everywhere, also inside the band; on every cell that holds FE
     *   nodes each particle function loses its FE interpolant,
     *   Phi_J - sum_I N_I Phi_J(x_I), so the enrichment vanishes at every
     *   FE node and Dirichlet data set on the nodes stay exact there.
     */
    enum class Coupling
    {
      blended,
      bridging
    };

    inline std::string
    to_string(const Coupling coupling)
    {
      return coupling == Coupling::blended ? "blended" : "bridging";
    }
  } // namespace Spaces
} // namespace meshblend

#endif
