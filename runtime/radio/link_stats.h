// What the radio counted on one direction of one drone's link, as runs report it.
#pragma once

#include <cstdint>
#include <vector>

namespace crazysim::rt {

// Every packet sent is delivered, lost (unicast: after its last retry; broadcast:
// outright) or, at the end of the run, still in flight. Retries count the extra attempts
// of unicast packets.
struct LinkStats {
  std::uint64_t sent = 0, delivered = 0, retried = 0, lost = 0;
  std::vector<std::uint64_t> latency_histogram_ms;  // delivered packets, bucket i = [i, i+1) ms
  // The latency of the latest packet delivered (send to arrival), us; -1 before the first.
  // Read every tick by the monitors: kept here so that they need no histogram scan.
  std::int64_t last_latency_us = -1;
};

}  // namespace crazysim::rt
