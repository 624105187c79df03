#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/error_message.h>

#include <sstream>

namespace meshblend
{
  namespace IO
  {
    std::string
    error_message(const std::exception &e)
    {
      if (const auto *d = dynamic_cast<const dealii::ExceptionBase *>(&e))
        {
          std::ostringstream info;
          d->print_info(info);
          const std::string text = dealii::Utilities::trim(info.str());
          if (!text.empty())
            return text;
        }
      return e.what();
    }
  } // namespace IO
} // namespace meshblend
