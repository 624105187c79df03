#include <meshblend/physics/steady_settings.h>

namespace meshblend
{
  namespace Physics
  {
    LinearAlgebra::SolverSettings
    SteadySettings::solver_for(
      const dealii::types::global_dof_index n_rows) const
    {
      auto s = solver;
      // Multipliers make the system indefinite: CG and AMG do not apply.
      if (method == DirichletMethod::lagrange && s.type == "auto")
        s.type = "direct";
      // VCI makes the system non-symmetric: GMRES where CG would be chosen.
      if (vci && (s.type == "cg-amg" ||
                  (s.type == "auto" && n_rows > s.max_direct_size)))
        s.type = "gmres-amg";
      return s;
    }
  } // namespace Physics
} // namespace meshblend
