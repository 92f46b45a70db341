// `crazysim serve FILE`: the scenario's world, fleet, radio and positioning flown by the
// same lock-step loop as `check`, paced to wall time, with every drone reachable over
// UDP by cflib and friends (docs/clients.md). Runs until the scenario's duration or
// Ctrl-C, then prints the verdict as check does.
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
};

// Returns the exit code: 0 every expectation holds, 1 one fails, 2 the scenario has
// errors (or the ports cannot be bound), 3 an internal error.
int serve(const ServeOptions& options);

}  // namespace crazysim::rt
