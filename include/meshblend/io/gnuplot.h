#ifndef meshblend_io_gnuplot_h
#define meshblend_io_gnuplot_h

#include <string>

namespace meshblend
{
  namespace IO
  {
    /**
     * Draws a PNG with gnuplot: writes @p script to DIRECTORY/STEM.gp
     * (atomically), runs @p gnuplot on it inside @p directory, and renames
     * the STEM.png.tmp the script must write to STEM.png, so that a failed
     * plot never leaves half a picture. Throws when gnuplot fails.
     */
    void
    run_gnuplot(const std::string &gnuplot,
                const std::string &directory,
                const std::string &stem,
                const std::string &script);
  } // namespace IO
} // namespace meshblend

#endif
