#ifndef meshblend_boundary_dirichlet_method_h
#define meshblend_boundary_dirichlet_method_h

#include <string>

namespace meshblend
{
  namespace Boundary
  {
    /// How u = g is imposed on the essential boundary.
    enum class DirichletMethod
    {
      /// Exactly, on boundary DoFs through AffineConstraints (FE, hybrid).
      constraints,
      /// beta kappa / h integral of (u - g) v on Gamma_D.
      penalty,
      /// Symmetric Nitsche with penalty beta kappa / h.
      nitsche,
      /// Lagrange multipliers, one constant per Dirichlet boundary face
      /// (the face mean of u - g vanishes); a symmetric indefinite system,
      /// solved directly.
      lagrange
    };

    /// "constraints", "penalty", "nitsche" or "lagrange"; throws otherwise.
    DirichletMethod
    dirichlet_method_from_string(const std::string &name);

    std::string
    to_string(DirichletMethod m);
  } // namespace Boundary
} // namespace meshblend

#endif
