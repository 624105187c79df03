#ifndef meshblend_app_unused_entries_h
#define meshblend_app_unused_entries_h

#include <deal.II/base/config.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /**
     * Entries that a scene sets but does not use: a rule names a section,
     * its entries ({} for all of it), whether the scene uses them and, when
     * it does not, why (printed after the entry). Scene::check_entries_apply()
     * holds the rules; a new entry that applies only sometimes is one rule.
     */
    struct EntryRule
    {
      std::string              section;
      std::vector<std::string> entries;
      bool                     used;
      std::string              reason;
    };

    /// Refuses, in one message, every entry of @p prm that differs from
    /// @p defaults under a rule that is not used.
    void
    refuse_unused_entries(dealii::ParameterHandler     &prm,
                          dealii::ParameterHandler     &defaults,
                          const std::vector<EntryRule> &rules);
  } // namespace App
} // namespace meshblend

#endif
