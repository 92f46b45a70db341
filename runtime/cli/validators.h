// Option checks shared by the subcommands, with messages a newcomer can act on (CLI11's
// PositiveNumber printed the largest double in full).
#pragma once

#include <CLI/CLI.hpp>

namespace crazysim::cli {

// A finite number above 0: "must be a number above 0, got '0'".
CLI::Validator positive_number();

// A finite number in [lo, hi]: "must be a number from 0.001 to 10000, got '1e-300'".
CLI::Validator number_between(double lo, double hi);

}  // namespace crazysim::cli
