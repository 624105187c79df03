#ifndef meshblend_linear_algebra_cell_coefficients_h
#define meshblend_linear_algebra_cell_coefficients_h

#include <deal.II/base/config.h>

#include <deal.II/base/types.h>

#include <vector>

namespace meshblend
{
  namespace LinearAlgebra
  {
    /**
     * The coefficients of one cell's functions @p dofs in @p out, component
     * c of DoF i at out[n_components * i + c], from the interleaved
     * @p coefficients ([n_components * dof + c]).
     *
     * Every reader of a solution (error integrals, VTU output, probes, the
     * B-bar projection) takes a cell's coefficients once, before its loops
     * over points: on several ranks @p coefficients is a ghosted Trilinos
     * vector (SteadyProblem::solution()), whose entries are reached through
     * Epetra's map of global to local indices, a lookup too slow to repeat
     * at every point. @p VectorType is dealii::Vector<double> or
     * dealii::TrilinosWrappers::MPI::Vector; a ghosted vector must hold
     * every DoF of the cell (the DoFs of a rank's own cells are relevant,
     * LinearAlgebra::DofDistribution::relevant()).
     */
    template <typename VectorType>
    void
    cell_coefficients(const VectorType &coefficients,
                      const std::vector<dealii::types::global_dof_index> &dofs,
                      const unsigned int   n_components,
                      std::vector<double> &out)
    {
      out.resize(n_components * dofs.size());
      for (unsigned int i = 0; i < dofs.size(); ++i)
        for (unsigned int c = 0; c < n_components; ++c)
          out[n_components * i + c] = coefficients[n_components * dofs[i] + c];
    }

    /// The system DoFs of a vector problem's cell, @p n_components per
    /// scalar DoF of @p dofs, interleaved as the coefficients are.
    inline void
    interleaved_dofs(const std::vector<dealii::types::global_dof_index> &dofs,
                     const unsigned int                            n_components,
                     std::vector<dealii::types::global_dof_index> &out)
    {
      out.resize(n_components * dofs.size());
      for (unsigned int i = 0; i < dofs.size(); ++i)
        for (unsigned int c = 0; c < n_components; ++c)
          out[n_components * i + c] = n_components * dofs[i] + c;
    }
  } // namespace LinearAlgebra
} // namespace meshblend

#endif
