#include <meshblend/io/progress.h>

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace meshblend
{
  namespace IO
  {
    namespace
    {
      bool &
      enabled_flag()
      {
        static bool flag = ::isatty(::fileno(stderr)) != 0;
        return flag;
      }
    } // namespace



    Progress::Progress(const std::string &label, const unsigned long total)
        : label(label)
        , total(total)
        , last(std::chrono::steady_clock::now())
    {}



    Progress::~Progress()
    {
      if (printed)
        std::cerr << "\r" << label << ": done          \n" << std::flush;
    }



    void
    Progress::update(const unsigned long done)
    {
      if (!enabled() || total == 0)
        return;
      const auto now = std::chrono::steady_clock::now();
      if (printed && now - last < std::chrono::milliseconds(100) &&
          done < total)
        return;
      last    = now;
      printed = true;
      std::cerr << "\r" << label << ": " << (100 * done) / total << " % ("
                << done << "/" << total << ")" << std::flush;
    }



    void
    Progress::message(const std::string &text)
    {
      if (enabled())
        std::cerr << text << '\n';
    }



    void
    Progress::set_enabled(const bool enabled)
    {
      enabled_flag() = enabled;
    }



    bool
    Progress::enabled()
    {
      return enabled_flag();
    }
  } // namespace IO
} // namespace meshblend
