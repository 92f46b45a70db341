// `check -k EXPRESSION`: which runs to fly, chosen as pytest's -k chooses tests. A word
// matches a run when it is a substring, ignoring case, of the run's file path (as given, or
// relative to the suite's root), its variant or its title; words combine with `not`,
// `and`, `or` (that precedence) and parentheses: `-k "latency and not 100ms"`,
// `-k "formation or (paper and circle)"`. A word is any run of characters other than
// spaces and parentheses, so `latency=20ms` and `paper/circle.scn` are words.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace crazysim::cli {

// What a run offers to match against.
struct RunNames {
  std::vector<std::string> texts;  // file as given, shard key, variant, title
};

class RunFilter {
 public:
  // Parses the expression; none with a message in `error` ("-k: ')' expected after 'a'").
  static std::optional<RunFilter> parse(const std::string& expression, std::string* error);

  bool matches(const RunNames& run) const;

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
};

}  // namespace crazysim::cli
