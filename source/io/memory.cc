#include <meshblend/io/memory.h>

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
  } // namespace IO
} // namespace meshblend
