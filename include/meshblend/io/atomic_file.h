#ifndef meshblend_io_atomic_file_h
#define meshblend_io_atomic_file_h

#include <string>

namespace meshblend
{
  namespace IO
  {
    /**
     * Writes @p content to @p path through a temporary file in the same
     * directory that is renamed into place, so that a failing run never
     * leaves half a file and never destroys the previous result. Creates
     * the directory if needed; throws with the path and the reason when
     * the directory cannot be created or written.
     */
    void
    write_file_atomically(const std::string &path, const std::string &content);

    /// The same from whichever rank calls it: for the pieces of output
    /// that every rank writes for its own cells.
    void
    write_file_atomically_on_this_rank(const std::string &path,
                                       const std::string &content);

    /// Whether this process writes files: rank 0 of MPI_COMM_WORLD (or the
    /// only process). write_file_atomically() does nothing elsewhere.
    bool
    is_output_rank();

    /// Creates @p directory (and parents) or throws saying why it cannot.
    void
    ensure_directory(const std::string &directory);
  } // namespace IO
} // namespace meshblend

#endif
