// Closest-name hints for unknown names ("help: the closest known name is `cf1`").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace crazysim::dsl {

// The candidate closest to `name` by edit distance (transpositions count 1), or ""
// when none is close enough to be a likely typo.
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

// "`a`, `b` and `c`" (at most `max` names, then ", ...").
std::string list_names(const std::vector<std::string>& names, std::size_t max = 12);

}  // namespace crazysim::dsl
