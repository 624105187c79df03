#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/unused_entries.h>

#include <map>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      /// The names of the entries of every top-level subsection of @p prm.
      std::map<std::string, std::vector<std::string>>
      section_entries(const dealii::ParameterHandler &prm)
      {
        std::ostringstream listing;
        prm.print_parameters(listing, dealii::ParameterHandler::ShortPRM);
        std::istringstream                              in(listing.str());
        std::vector<std::string>                        path;
        std::map<std::string, std::vector<std::string>> names;
        for (std::string line; std::getline(in, line);)
          {
            line = dealii::Utilities::trim(line);
            if (line.rfind("subsection ", 0) == 0)
              path.push_back(dealii::Utilities::trim(line.substr(11)));
            else if (line == "end" && !path.empty())
              path.pop_back();
            else if (line.rfind("set ", 0) == 0 && path.size() == 1)
              names[path[0]].push_back(
                dealii::Utilities::trim(line.substr(4, line.find(" = ") - 4)));
          }
        return names;
      }
    } // namespace



    void
    refuse_unused_entries(dealii::ParameterHandler     &prm,
                          dealii::ParameterHandler     &defaults,
                          const std::vector<EntryRule> &rules)
    {
      const auto  all_entries = section_entries(defaults);
      std::string unused;
      for (const auto &rule : rules)
        {
          if (rule.used)
            continue;
          std::vector<std::string> entries = rule.entries;
          if (entries.empty())
            entries = all_entries.at(rule.section);
          prm.enter_subsection(rule.section);
          defaults.enter_subsection(rule.section);
          for (const auto &entry : entries)
            if (prm.get(entry) != defaults.get(entry))
              unused += "\n  " + rule.section + "/" + entry + " = " +
                        prm.get(entry) + rule.reason;
          prm.leave_subsection();
          defaults.leave_subsection();
        }
      AssertThrow(unused.empty(),
                  dealii::ExcMessage(
                    "The scene sets entries that it does not use:" + unused +
                    "\nRemove them, or change Problem/Equation or "
                    "Method/Compare so that they apply."));
    }
  } // namespace App
} // namespace meshblend
