#ifndef meshblend_boundary_weak_dirichlet_settings_h
#define meshblend_boundary_weak_dirichlet_settings_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>


namespace meshblend
{
  namespace Boundary
  {
    /// The parameters of the weak Dirichlet terms (Method/Dirichlet penalty,
    /// Method/Nitsche parameter), used by every equation.
    struct WeakDirichletSettings
    {
      /// beta of the penalty term beta s / h (u - g) v, with s the stiffness
      /// (kappa, or E): large, since the consistency error is O(h / beta).
      double penalty = 1e4;
      /// beta of symmetric Nitsche; must exceed the inverse-estimate constant
      /// of the space, which for meshfree supports several cells wide is larger
      /// than for FE. 100 is safe for dilations up to 3.5.
      double nitsche = 100;

      /// Declares the entries of this struct (with defaults, patterns and
      /// documentation) in their subsections of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads the entries of @p prm (declared and parsed) into this struct.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Boundary
} // namespace meshblend

#endif
