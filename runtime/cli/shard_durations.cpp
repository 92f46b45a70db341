#include "runtime/cli/shard_durations.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace crazysim::cli {

using Json = nlohmann::ordered_json;

std::string durations_json(const Durations& d) {
  Json root;
  root["schema"] = 1;
  root["crazysim"] = CRAZYSIM_VERSION;
  Json times = Json::object();
  for (const auto& [key, s] : d) times[key] = std::round(std::max(0.0, s) * 1000.0) / 1000.0;
  root["durations_s"] = std::move(times);
  return root.dump(2) + "\n";
}

std::optional<Durations> parse_durations(const std::string& text, std::string* error) {
  Json root = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded() || !root.is_object() || !root.contains("durations_s") ||
      !root["durations_s"].is_object()) {
    *error = "not a timing file (no \"durations_s\" object; write one with check --durations)";
    return std::nullopt;
  }
  Durations d;
  for (const auto& [key, v] : root["durations_s"].items()) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0) {
      *error = "\"" + key + "\" is not a duration in seconds";
      return std::nullopt;
    }
    d[key] = v.get<double>();
  }
  return d;
}

double median_duration(const std::vector<std::string>& keys, const Durations& d) {
  std::vector<double> known;
  for (const auto& k : keys)
    if (auto it = d.find(k); it != d.end()) known.push_back(it->second);
  if (known.empty())
    for (const auto& [k, s] : d) known.push_back(s);
  if (known.empty()) return 1.0;
  std::sort(known.begin(), known.end());
  const std::size_t n = known.size();
  return n % 2 ? known[n / 2] : 0.5 * (known[n / 2 - 1] + known[n / 2]);
}

double duration_of(const std::string& key, const Durations& d, double median) {
  auto it = d.find(key);
  return it == d.end() ? median : it->second;
}

std::map<std::string, int> balanced_shards(const std::vector<std::string>& keys, const Durations& d,
                                           int count) {
  const double median = median_duration(keys, d);
  std::vector<std::pair<double, std::string>> order;
  for (const auto& k : keys) order.emplace_back(duration_of(k, d, median), k);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<double> load(static_cast<std::size_t>(std::max(1, count)), 0.0);
  std::map<std::string, int> out;
  for (const auto& [s, k] : order) {
    const auto least = std::min_element(load.begin(), load.end()) - load.begin();  // first min
    load[static_cast<std::size_t>(least)] += s;
    out[k] = static_cast<int>(least) + 1;
  }
  return out;
}

}  // namespace crazysim::cli
