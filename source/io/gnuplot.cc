#include <deal.II/base/exceptions.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/io/gnuplot.h>

#include <cstdlib>
#include <filesystem>

namespace meshblend
{
  namespace IO
  {
    void
    run_gnuplot(const std::string &gnuplot,
                const std::string &directory,
                const std::string &stem,
                const std::string &script)
    {
      // The script is written by the output rank only (see
      // write_file_atomically), so only that rank may plot it.
      if (!is_output_rank())
        return;
      write_file_atomically(directory + "/" + stem + ".gp", script);
      const std::string command = "cd '" + directory + "' && '" + gnuplot +
                                  "' " + stem + ".gp > /dev/null 2>&1";
      AssertThrow(std::system(command.c_str()) == 0,
                  dealii::ExcMessage("gnuplot failed on " + directory + "/" +
                                     stem + ".gp."));
      std::filesystem::rename(directory + "/" + stem + ".png.tmp",
                              directory + "/" + stem + ".png");
    }
  } // namespace IO
} // namespace meshblend
