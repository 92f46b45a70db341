// `crazysim serve FILE`: the scenario's world, fleet, radio and positioning flown by the
// same lock-step loop as `check`, paced to wall time, with every drone reachable over
// UDP by cflib and friends (docs/clients.md). Runs until the scenario's duration or
// Ctrl-C, then judges the scenario's expectations over the flight the clients made and
// prints the verdicts as check does (and writes them to --json / --junit).
#pragma once

#include <string>

namespace crazysim::rt {

struct ServeOptions {
  std::string file;
  double speed = 1;       // simulated seconds per wall second (kMinSpeed..kMaxSpeed)
  bool timeline = false;  // also play the scenario's timeline
  int base_port = 19850;  // drone k on base_port + k
  std::string bind = "127.0.0.1";
  int threads = 1;  // worker threads of the lock-step loop
  // Reports of the session's verdicts, as `check --json` and `--junit` write them for one
  // run (empty: none). The folder is checked by the command line before serving.
  std::string json_path, junit_path;
};

// Returns the exit code: 0 every expectation holds (or there is none: serving is what
// serve is for), 1 one fails, 2 the scenario has errors (or the ports cannot be bound, or
// a report cannot be written), 3 an internal error or an app fault.
int serve(const ServeOptions& options);

}  // namespace crazysim::rt
