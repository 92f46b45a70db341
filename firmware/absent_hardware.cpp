#include "firmware/absent_hardware.h"

#include <string>

namespace crazysim::fw {

const std::vector<AbsentName>& absent_names() {
  static const std::vector<AbsentName> table = {
#include "firmware/absent_hardware.inc"
  };
  return table;
}

void AbsentHardware::register_params(Registry& r) {
  const auto& table = absent_names();
  cells_.assign(table.size(), 0);
  for (std::size_t i = 0; i < table.size(); ++i) {
    const AbsentName& a = table[i];
    write_var(a.type, &cells_[i], a.default_value);
    const std::string full = a.name;
    const std::size_t dot = full.find('.');
    const std::string group = full.substr(0, dot), name = full.substr(dot + 1);
    if (a.param)
      r.add_param(group.c_str(), name.c_str(), a.type, &cells_[i], a.flags)
          .describe(a.unit, a.description);
    else
      r.add_log(group.c_str(), name.c_str(), a.type, &cells_[i]).describe(a.unit, a.description);
  }
}

}  // namespace crazysim::fw
