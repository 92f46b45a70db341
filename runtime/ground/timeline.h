// The timeline player: at each command's time, encodes it as the CRTP packets a
// cflib script would send and hands them to the radio, one unicast per target drone
// (or one broadcast when the command says so).
#pragma once

#include <cstddef>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "runtime/radio/radio.h"

namespace crazysim::rt {

class Timeline {
 public:
  explicit Timeline(const dsl::Scenario& scenario);

  // Commands this runtime cannot fly yet, as located errors (empty = all supported).
  const std::vector<dsl::Diagnostic>& unsupported() const { return unsupported_; }

  // Sends every command due by `now` (time <= now) that was not sent yet.
  void fire_due(dsl::SimTime now, Radio& radio);

 private:
  const dsl::Scenario& scenario_;
  std::size_t next_ = 0;
  std::vector<dsl::Diagnostic> unsupported_;
};

}  // namespace crazysim::rt
