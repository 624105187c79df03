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

    /**
     * Gives the memory freed inside the heap back to the system (glibc's
     * malloc_trim; nothing elsewhere). A DynamicSparsityPattern frees its
     * rows, small blocks, once the matrix is made, and glibc keeps them
     * resident; the AMG then allocates large blocks beside them. Trimming
     * between the two took the 2D degree-1 hybrid's peak at 1.05e6 DoFs
     * from 2380 to 2179 bytes per DoF (examples/benchmarks, AMG scaling).
     */
    void
    release_freed_memory();
  } // namespace IO
} // namespace meshblend

#endif
