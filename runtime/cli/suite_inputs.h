// Which scenario files and runs a `crazysim check` covers: inputs as files, directories
// (every .scn below, recursively, in sorted order; files whose name starts with "_" are
// left out, they are for `import`) and globs (shell patterns, quoted so that the shell
// leaves them alone; they too keep only .scn files not starting with "_"); a shard K/N keeps the
// runs whose hash of (shard key, variant) is K-1 modulo N, so it does not depend on the order
// of the inputs, their spelling or where the checkout is.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace crazysim::cli {

struct ExpandedInputs {
  std::vector<std::string> files;  // in the order given, each once
  // Per file, its shard key (shard_keys below).
  std::vector<std::string> keys;
  std::vector<std::string> errors;  // "nothing matches 'x*.scn'", ...
};

// Expands the command line's inputs into scenario files.
ExpandedInputs expand_inputs(const std::vector<std::string>& inputs);

// A file's content hash for the reports' manifests: "fnv1a64:" and 16 hex digits of the
// FNV-1a hash of its bytes; "" when it cannot be read.
std::string content_hash(const std::string& file);

// Each file's shard key: its path relative to the suite's root, the deepest folder that holds
// every file (`scenarios/`, `./scenarios`, `/builds/x/scenarios` and the list of its folders
// alike give `paper/circle.scn`): the same for any spelling of the inputs and any checkout
// location, so every runner of a sharded suite splits it alike.
std::vector<std::string> shard_keys(const std::vector<std::string>& files);

// One shard of a suite: index 1..count.
struct Shard {
  int index = 1;
  int count = 1;
};

// Parses "K/N" (1 <= K <= N); none when malformed.
std::optional<Shard> parse_shard(const std::string& text);

// A stable 64-bit hash (FNV-1a, then a mixing step) of a run's shard key and variant.
std::uint64_t run_hash(const std::string& file, const std::string& variant);

// True when the run (file, variant) belongs to `shard`.
bool in_shard(const Shard& shard, const std::string& file, const std::string& variant);

}  // namespace crazysim::cli
