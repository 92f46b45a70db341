// Duration-balanced shards, as pytest-split makes them: `check --durations FILE` (without
// --shard) writes how long each file's runs took, and `check --shard K/N --durations FILE`
// splits the suite by those times instead of by hash. The split is by file (all of a file's
// runs on one shard), greedy, longest first: each file, from the slowest (ties by shard
// key), goes to the shard with the least time so far (ties: the lowest K). Files the timing
// file lacks count as its median (1 s when it has none). The same inputs and timing file
// give the same split on every runner; the reports record the timing file's content hash,
// and merge refuses shards split by different ones (a file could fall between them).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crazysim::cli {

// Per shard key (a file's path relative to the suite's root), the wall time of its runs, s.
using Durations = std::map<std::string, double>;

// The timing file: {"schema": 1, "crazysim": version, "durations_s": {key: seconds}},
// keys sorted, seconds to 1e-3.
std::string durations_json(const Durations& d);

// Parses a timing file; none with a message in `error`.
std::optional<Durations> parse_durations(const std::string& text, std::string* error);

// The shard (1..count) of every key (`keys` sorted, each once), balanced as above.
std::map<std::string, int> balanced_shards(const std::vector<std::string>& keys, const Durations& d,
                                           int count);

// The time each key is counted with: its own, else the median of the known ones.
double duration_of(const std::string& key, const Durations& d, double median);
double median_duration(const std::vector<std::string>& keys, const Durations& d);

}  // namespace crazysim::cli
