#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <meshblend/io/atomic_file.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace meshblend
{
  namespace IO
  {
    void
    ensure_directory(const std::string &directory)
    {
      std::error_code error;
      std::filesystem::create_directories(directory, error);
      AssertThrow(!error && std::filesystem::is_directory(directory),
                  dealii::ExcMessage("Cannot create the output directory '" +
                                     directory + "': " + error.message() +
                                     ". Choose a writable directory."));
    }



    bool
    is_output_rank()
    {
      return !dealii::Utilities::MPI::job_supports_mpi() ||
             dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    }



    void
    write_file_atomically(const std::string &path, const std::string &content)
    {
      // Every rank holds the same results; rank 0 writes them.
      if (is_output_rank())
        write_file_atomically_on_this_rank(path, content);
    }



    void
    write_file_atomically_on_this_rank(const std::string &path,
                                       const std::string &content)
    {
      const std::filesystem::path target(path);
      if (target.has_parent_path())
        ensure_directory(target.parent_path().string());
      const std::string temporary =
        path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
      {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        AssertThrow(out.good(),
                    dealii::ExcMessage(
                      "Cannot write '" + temporary +
                      "': " + std::strerror(errno) +
                      ". Choose a writable output directory."));
        out << content;
        out.flush();
        AssertThrow(out.good(),
                    dealii::ExcMessage("Writing '" + temporary +
                                       "' failed (disk full?)."));
      }
      AssertThrow(std::rename(temporary.c_str(), path.c_str()) == 0,
                  dealii::ExcMessage("Cannot move '" + temporary + "' to '" +
                                     path + "': " + std::strerror(errno)));
    }
  } // namespace IO
} // namespace meshblend
