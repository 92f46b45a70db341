// A readable, unambiguous rendering of dsl::Formula trees for the STL tests' failure
// messages (fully parenthesised; times in ms; thresholds with every digit).
#pragma once

#include <string>
#include <vector>

#include "dsl/scenario.h"

namespace crazysim::rt::stl_ref {

std::string print_formula(const dsl::Formula& f, const dsl::Expectation& e,
                          const std::vector<std::string>& drone_names);
std::string print_window(const dsl::Window& w);

}  // namespace crazysim::rt::stl_ref
