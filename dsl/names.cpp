#include "dsl/names.h"

#include <algorithm>
#include <cctype>

namespace crazysim::dsl {

namespace {

// Optimal-string-alignment distance, case-insensitive, on short strings only (at most
// 64 characters each): three rows on the stack, no allocation.
int edit_distance(std::string_view a, std::string_view b) {
  constexpr std::size_t kMax = 64;
  const std::size_t n = std::min(a.size(), kMax), m = std::min(b.size(), kMax);
  int rows[3][kMax + 1];
  int* before = rows[0];  // row i - 2
  int* prev = rows[1];    // row i - 1
  int* cur = rows[2];
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  for (std::size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= m; ++j) {
      int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    int* t = before;
    before = prev;
    prev = cur;
    cur = t;
  }
  return prev[m];
}

}  // namespace

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  if (name.size() > 64) return "";
  int limit = name.size() <= 2 ? 1 : std::max<int>(2, static_cast<int>(name.size()) / 3);
  std::string best;
  int best_distance = limit + 1;
  for (const auto& c : candidates) {
    if (c.size() > 64 || c == name) continue;
    int diff = static_cast<int>(c.size()) - static_cast<int>(name.size());
    if (std::abs(diff) > limit) continue;
    int dist = edit_distance(name, c);
    if (dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  return best;
}

std::string list_names(const std::vector<std::string>& names, std::size_t max) {
  std::string out;
  std::size_t shown = std::min(names.size(), max);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += (i + 1 == shown && shown == names.size()) ? " and " : ", ";
    out += "`" + names[i] + "`";
  }
  if (shown < names.size()) out += ", ...";
  return out;
}

}  // namespace crazysim::dsl
