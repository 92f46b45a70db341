#include "runtime/cli/validators.h"

#include <cmath>
#include <exception>
#include <string>

namespace crazysim::cli {

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && std::isfinite(v) && v > 0) return "";
        } catch (const std::exception&) {
        }
        return "must be a number above 0, got '" + text + "'";
      },
      "POSITIVE");
}

}  // namespace crazysim::cli
