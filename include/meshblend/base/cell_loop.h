#ifndef meshblend_base_cell_loop_h
#define meshblend_base_cell_loop_h

#include <deal.II/base/config.h>

#include <deal.II/base/work_stream.h>

#include <deal.II/grid/tria.h>

#include <atomic>
#include <exception>
#include <mutex>

namespace meshblend
{
  namespace Base
  {
    /**
     * The assembly loop over the active cells of @p triangulation:
     * @p worker(cell, scratch, copy) fills a cell's local systems and
     * @p copier(copy) adds them to the global ones. With @p threads == 1 a
     * plain serial loop; otherwise deal.II's WorkStream on its thread pool,
     * whose copier runs on one thread at a time and in cell order, so the
     * result does not depend on the number of threads. An exception thrown
     * by the worker on any thread reaches the caller.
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
        {
          // An exception in a worker thread would end the program through
          // deal.II's handler for uncaught exceptions, without the caller's
          // message or clean exit. Keep the first one, skip the remaining
          // cells, and rethrow it on the calling thread.
          std::exception_ptr first_failure;
          std::atomic<bool>  failed(false);
          std::mutex         failure_mutex;
          const auto         guarded_worker =
            [&](const auto &cell, Scratch &s, Copy &c) {
              if (failed.load())
                return;
              try
                {
                  worker(cell, s, c);
                }
              catch (...)
                {
                  std::lock_guard<std::mutex> lock(failure_mutex);
                  if (!failed.exchange(true))
                    first_failure = std::current_exception();
                }
            };
          const auto guarded_copier = [&](const Copy &c) {
            if (!failed.load())
              copier(c);
          };
          dealii::WorkStream::run(triangulation.begin_active(),
                                  triangulation.end(),
                                  guarded_worker,
                                  guarded_copier,
                                  scratch,
                                  copy);
          if (first_failure)
            std::rethrow_exception(first_failure);
        }
    }
  } // namespace Base
} // namespace meshblend

#endif
