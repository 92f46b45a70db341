// Option checks shared by the subcommands, with messages a newcomer can act on (CLI11's
// PositiveNumber printed the largest double in full).
#pragma once

#include <CLI/CLI.hpp>

namespace crazysim::cli {

// A finite number above 0: "must be a number above 0, got '0'".
CLI::Validator positive_number();

}  // namespace crazysim::cli
