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

    /**
     * While it lives, blocks of 32 MiB and more are mapped from the system
     * and unmapped when freed, where the process had turned that off.
     *
     * In meshblend runs large blocks are not mapped (which library turns
     * glibc's M_MMAP_MAX to 0 is not settled: UCX, which OpenMPI loads,
     * carries such settings, but a minimal MPI program here still maps
     * after MPI_Init; if it is UCX, its hooks also see munmap, so its
     * registration cache stays correct). Every block then comes from the heap,
     * and what ML's AMG set-up forms and frees (its matrix products' work
     * space) stays resident. Around that set-up, the 2D degree-1 hybrid's peak
     * at 1.05e6 DoFs fell from 2179 to 1972 bytes per DoF. Only there: mapped
     * blocks come back as fresh pages, which made FEM Q1 at the same size
     * 7 % slower to its solution when it held for the whole run. Where
     * large blocks were mapped already, nothing is changed.
     */
    class LargeBlocksFromTheSystem
    {
    public:
      LargeBlocksFromTheSystem();
      ~LargeBlocksFromTheSystem();
      LargeBlocksFromTheSystem(const LargeBlocksFromTheSystem &) = delete;
      LargeBlocksFromTheSystem &
      operator=(const LargeBlocksFromTheSystem &) = delete;

    private:
      bool switched_on = false;
    };
  } // namespace IO
} // namespace meshblend

#endif
