#ifndef meshblend_parallel_cell_loop_h
#define meshblend_parallel_cell_loop_h

#include <deal.II/base/config.h>

#include <deal.II/base/work_stream.h>

#include <deal.II/grid/tria.h>

namespace meshblend
{
  namespace Parallel
  {
    /**
     * The assembly loop over the active cells of @p triangulation:
     * @p worker(cell, scratch, copy) fills a cell's local systems and
     * @p copier(copy) adds them to the global ones. With @p threads == 1 a
     * plain serial loop; otherwise deal.II's WorkStream on its thread pool,
     * whose copier runs on one thread at a time and in cell order, so the
     * result does not depend on the number of threads.
     */
    template <int dim,
              typename Worker,
              typename Copier,
              typename Scratch,
              typename Copy>
    void
    run_cell_loop(const dealii::Triangulation<dim> &triangulation,
                  const unsigned int                threads,
                  const Worker                     &worker,
                  const Copier                     &copier,
                  const Scratch                    &scratch,
                  const Copy                       &copy)
    {
      if (threads == 1)
        {
          Scratch s(scratch);
          Copy    c(copy);
          for (const auto &cell : triangulation.active_cell_iterators())
            {
              worker(cell, s, c);
              copier(c);
            }
        }
      else
        dealii::WorkStream::run(triangulation.begin_active(),
                                triangulation.end(),
                                worker,
                                copier,
                                scratch,
                                copy);
    }
  } // namespace Parallel
} // namespace meshblend

#endif
