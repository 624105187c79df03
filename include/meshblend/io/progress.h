#ifndef meshblend_io_progress_h
#define meshblend_io_progress_h

#include <chrono>
#include <string>

namespace meshblend
{
  namespace IO
  {
    /**
     * Progress of long work (cells of an assembly, levels of a sweep, time
     * steps) on stderr, rewritten in place. Silent when stderr is not a
     * terminal (ctest, pipes, files) or after set_enabled(false) (--quiet),
     * so that logs stay clean.
     */
    class Progress
    {
    public:
      Progress(const std::string &label, unsigned long total);
      ~Progress();

      /// Marks @p done of the total as finished; prints at most 10 times a
      /// second.
      void
      update(unsigned long done);

      /// A one-line message on stderr under the same rule (level starts).
      static void
      message(const std::string &text);

      static void
      set_enabled(bool enabled);
      static bool
      enabled();

    private:
      std::string                           label;
      unsigned long                         total;
      bool                                  printed = false;
      std::chrono::steady_clock::time_point last;
    };
  } // namespace IO
} // namespace meshblend

#endif
