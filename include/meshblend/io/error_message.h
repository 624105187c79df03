#ifndef meshblend_io_error_message_h
#define meshblend_io_error_message_h

#include <exception>
#include <string>

namespace meshblend
{
  namespace IO
  {
    /**
     * The part of an exception a user needs: for deal.II exceptions only the
     * "Additional information" text (what was wrong and what to change),
     * without the source location and stack trace that what() adds; for
     * others what().
     */
    std::string
    error_message(const std::exception &e);
  } // namespace IO
} // namespace meshblend

#endif
