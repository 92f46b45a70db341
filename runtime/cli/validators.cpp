#include "runtime/cli/validators.h"

#include <cmath>
#include <cstdio>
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

CLI::Validator number_between(double lo, double hi) {
  auto text_of = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  const std::string range = "from " + text_of(lo) + " to " + text_of(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && std::isfinite(v) && v >= lo && v <= hi) return "";
        } catch (const std::exception&) {
        }
        return "must be a number " + range + ", got '" + text + "'";
      },
      "NUMBER");
}

}  // namespace crazysim::cli
