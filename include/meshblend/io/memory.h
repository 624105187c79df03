#ifndef meshblend_io_memory_h
#define meshblend_io_memory_h

namespace meshblend
{
  namespace IO
  {
    /**
     * The peak resident memory of this process so far, in MiB (VmHWM of
     * /proc/self/status; 0 where that file does not exist). It only grows,
     * so after the finest level of a refinement study it is that level's.
     */
    double
    peak_resident_memory_mb();
  } // namespace IO
} // namespace meshblend

#endif
