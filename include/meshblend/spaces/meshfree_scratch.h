#ifndef meshblend_spaces_meshfree_scratch_h
#define meshblend_spaces_meshfree_scratch_h

#include <deal.II/base/config.h>

#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>

#include <meshblend/base/per_thread.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/spaces/cached_fe_values.h>

#include <algorithm>
#include <limits>
#include <map>
#include <string>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * What a meshfree space changes while it evaluates one cell: its
     * FEValues, a shape-function evaluator (a copy of the space's
     * prototype) and the seconds spent in search and shape functions. The
     * spaces keep one per thread (Base::PerThread), so reinit() may be
     * called from several WorkStream workers at once.
     */
    template <int dim>
    struct MeshfreeScratch
    {
      MeshfreeScratch(const dealii::Mapping<dim>                  &mapping,
                      const dealii::FiniteElement<dim>            &fe,
                      const dealii::UpdateFlags                    flags,
                      const Meshfree::ShapeFunctionEvaluator<dim> &prototype)
          : fe_values(mapping, fe, flags)
          , evaluator(prototype)
      {}

      CachedFEValues<dim>                   fe_values;
      Meshfree::ShapeFunctionEvaluator<dim> evaluator;
      double                                search_seconds         = 0;
      double                                shape_function_seconds = 0;
    };

    /// The worst moment-matrix condition number over all threads.
    template <int dim>
    double
    max_condition_number(const Base::PerThread<MeshfreeScratch<dim>> &scratch)
    {
      double worst = 0;
      scratch.for_each([&worst](const MeshfreeScratch<dim> &s) {
        worst = std::max(worst, s.evaluator.max_condition_number());
      });
      return worst;
    }

    /// The fewest particles covering a point over all threads (0: none
    /// evaluated).
    template <int dim>
    unsigned int
    min_covering_particles(const Base::PerThread<MeshfreeScratch<dim>> &scratch)
    {
      unsigned int fewest = std::numeric_limits<unsigned int>::max();
      scratch.for_each([&fewest](const MeshfreeScratch<dim> &s) {
        fewest = std::min(fewest, s.evaluator.min_covering_count());
      });
      return fewest == std::numeric_limits<unsigned int>::max() ? 0 : fewest;
    }

    /// Search and shape-function seconds, summed over threads (thread
    /// time: with several workers it can exceed the wall time).
    template <int dim>
    std::map<std::string, double>
    phase_seconds(const Base::PerThread<MeshfreeScratch<dim>> &scratch)
    {
      double search = 0, shape = 0;
      scratch.for_each([&](const MeshfreeScratch<dim> &s) {
        search += s.search_seconds;
        shape += s.shape_function_seconds;
      });
      return {{"search", search}, {"shape functions", shape}};
    }
  } // namespace Spaces
} // namespace meshblend

#endif
