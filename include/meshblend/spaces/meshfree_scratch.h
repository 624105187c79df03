#ifndef meshblend_spaces_meshfree_scratch_h
#define meshblend_spaces_meshfree_scratch_h

#include <deal.II/base/config.h>

#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>

#include <meshblend/base/per_thread.h>
#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/spaces/cached_fe_values.h>
#include <meshblend/spaces/cell_shape_data.h>
#include <meshblend/spaces/particle_settings.h>
#include <meshblend/spaces/vertex_particles.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <memory>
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

    /**
     * The search and the shape-function prototype over @p cloud that every
     * meshfree space builds once its particles are placed: the particles'
     * neighbour search (for the supports' shape) and an evaluator of
     * @p kernel with the correction and degree of @p settings.
     */
    template <int dim>
    void
    make_particle_functions(
      const Meshfree::ParticleCloud<dim>                     &cloud,
      const Meshfree::Kernel<dim>                            &kernel,
      const ParticleSettings                                 &settings,
      std::unique_ptr<Meshfree::NeighbourSearch<dim>>        &search,
      std::unique_ptr<Meshfree::ShapeFunctionEvaluator<dim>> &evaluator)
    {
      search =
        std::make_unique<Meshfree::NeighbourSearch<dim>>(cloud, settings.shape);
      evaluator = std::make_unique<Meshfree::ShapeFunctionEvaluator<dim>>(
        cloud,
        kernel,
        typename Meshfree::ShapeFunctionEvaluator<dim>::AdditionalData(
          settings.correction, settings.degree));
    }

    /**
     * Copies the functions that @p evaluator holds into @p data, as the
     * DoFs @p offset + particle index (a cell of particle functions only):
     * values, the gradients (zero unless @p with_gradients) and second
     * derivatives when @p with_hessians (the evaluator must have computed
     * what is asked).
     */
    template <int dim>
    void
    copy_particle_functions(
      const Meshfree::ShapeFunctionEvaluator<dim> &evaluator,
      const std::vector<unsigned int>             &ids,
      const dealii::types::global_dof_index        offset,
      const bool                                   with_gradients,
      const bool                                   with_hessians,
      CellShapeData<dim>                          &data)
    {
      const unsigned int n = ids.size(), nq = data.n_points();
      data.dofs.resize(n);
      for (unsigned int k = 0; k < n; ++k)
        data.dofs[k] = offset + ids[k];
      data.values.resize(n * nq);
      data.hessians.resize(with_hessians ? n * nq : 0);
      if (!with_gradients)
        data.gradients.assign(n * nq, dealii::Tensor<1, dim>());
      else
        data.gradients.resize(n * nq);
      for (unsigned int q = 0; q < nq; ++q)
        for (unsigned int k = 0; k < n; ++k)
          {
            data.values[q * n + k] = evaluator.value(q, k);
            if (with_gradients)
              data.gradients[q * n + k] = evaluator.gradient(q, k);
            if (with_hessians)
              data.hessians[q * n + k] = evaluator.hessian(q, k);
          }
    }

    /**
     * The functions of the particles whose supports meet @p cell, at the
     * points already in @p data (as @p flags asks: values, gradients,
     * second derivatives), into @p data as the DoFs @p offset + particle
     * index, with the search and evaluation seconds added to @p thread.
     * @p context names the cell in a singular-moment-matrix message.
     */
    template <int dim>
    void
    evaluate_particle_functions(
      const Meshfree::NeighbourSearch<dim>                            &search,
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
      const std::string                                               &context,
      const unsigned int                                               flags,
      const dealii::types::global_dof_index                            offset,
      MeshfreeScratch<dim>                                            &thread,
      CellShapeData<dim>                                              &data)
    {
      using Clock    = std::chrono::steady_clock;
      const auto t0  = Clock::now();
      const auto ids = search.particles_meeting(particle_query_box<dim>(cell));
      const auto t1  = Clock::now();
      thread.evaluator.set_context(context);
      thread.evaluator.reinit(data.points, ids, cell->center(), -1, flags);
      thread.search_seconds += std::chrono::duration<double>(t1 - t0).count();
      thread.shape_function_seconds +=
        std::chrono::duration<double>(Clock::now() - t1).count();
      copy_particle_functions(thread.evaluator,
                              ids,
                              offset,
                              (flags &
                               (Meshfree::gradients | Meshfree::hessians)) != 0,
                              (flags & Meshfree::hessians) != 0,
                              data);
    }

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
