// The unit and one-line description of every param and log name the firmware serves, in one
// table (firmware/toc_docs.cpp) so that `crazysim firmware params|logs` and docs/firmware-toc.md
// can say what a name means. A module may instead describe an entry where it registers it
// (Registry::add_param(...).describe(unit, text)); Registry::fill_docs() fills the rest.
#pragma once

#include <string>

namespace crazysim::fw {

struct TocDoc {
  const char* name;         // "group.name"
  const char* unit;         // "" when the value has none (flags, counts, modes)
  const char* description;  // one line
};

// The entry for "group.name", or nullptr.
const TocDoc* find_toc_doc(const std::string& full_name);

}  // namespace crazysim::fw
