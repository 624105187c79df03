#include <meshblend/io/memory.h>

#include <cstdlib>
#include <fstream>
#if defined(__GLIBC__)
#  include <malloc.h>
#endif
#include <sstream>
#include <string>

namespace meshblend
{
  namespace IO
  {
    double
    peak_resident_memory_mb()
    {
      std::ifstream in("/proc/self/status");
      for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0)
          {
            std::istringstream words(line.substr(6));
            double             kib = 0;
            words >> kib;
            return kib / 1024.;
          }
      return 0;
    }



    void
    release_freed_memory()
    {
#if defined(__GLIBC__)
      malloc_trim(0);
#endif
    }



    LargeBlocksFromTheSystem::LargeBlocksFromTheSystem()
    {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33)
      // No getter for M_MMAP_MAX: a block above any threshold, never
      // touched (so never resident), says whether it was mapped.
      constexpr std::size_t probe_bytes   = std::size_t(64) << 20;
      const std::size_t     mapped_before = mallinfo2().hblkhd;
      void *volatile probe                = std::malloc(probe_bytes);
      const bool mapped = mallinfo2().hblkhd >= mapped_before + probe_bytes;
      std::free(probe);
      if (!mapped)
        {
          mallopt(M_MMAP_MAX, 1 << 16);
          mallopt(M_MMAP_THRESHOLD, 32 << 20);
          switched_on = true;
        }
#endif
    }



    LargeBlocksFromTheSystem::~LargeBlocksFromTheSystem()
    {
#if defined(__GLIBC__)
      if (switched_on)
        mallopt(M_MMAP_MAX, 0);
#endif
    }
  } // namespace IO
} // namespace meshblend
