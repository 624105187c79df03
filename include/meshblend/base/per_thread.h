#ifndef meshblend_base_per_thread_h
#define meshblend_base_per_thread_h

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace meshblend
{
  namespace Base
  {
    /**
     * One object of type T per thread, made on a thread's first get() by a
     * factory. The spaces keep their FEValues and shape-function evaluators
     * here, so that one const space serves every WorkStream worker at once;
     * for_each() visits them all to collect statistics.
     *
     * get() takes a lock, once per call: it is meant to be called once per
     * cell, not per quadrature point.
     */
    template <typename T>
    class PerThread
    {
    public:
      explicit PerThread(std::function<std::unique_ptr<T>()> factory)
          : factory(std::move(factory))
      {}

      PerThread(const PerThread &) = delete;
      PerThread &
      operator=(const PerThread &) = delete;

      /// The calling thread's object.
      T &
      get() const
      {
        const std::lock_guard<std::mutex> lock(mutex);
        auto &item = items[std::this_thread::get_id()];
        if (!item)
          item = factory();
        return *item;
      }

      /// Calls @p f on every thread's object (under the lock).
      template <typename F>
      void
      for_each(const F &f) const
      {
        const std::lock_guard<std::mutex> lock(mutex);
        for (const auto &[id, item] : items)
          f(*item);
      }

    private:
      std::function<std::unique_ptr<T>()>                   factory;
      mutable std::mutex                                    mutex;
      mutable std::map<std::thread::id, std::unique_ptr<T>> items;
    };
  } // namespace Base
} // namespace meshblend

#endif
