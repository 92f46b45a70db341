// The simulated radio between the ground station and every drone: latency per
// packet and direction, acknowledged unicast with retries, lossy broadcast, order
// kept per direction, shared-radio bandwidth, outages, counters.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"

namespace crazysim::rt {

struct LinkCounters {
  std::uint64_t sent = 0, delivered = 0, retried = 0, lost = 0;
  std::vector<std::uint64_t> latency_histogram_ms;  // bucket i = [i, i+1) ms
};

class Radio {
 public:
  // profile_of_drone[i] indexes `profiles` (profiles[0] = default).
  Radio(const std::vector<dsl::RadioProfile>& profiles, const std::vector<int>& profile_of_drone,
        std::uint64_t seed);
  ~Radio();

  // Ground station -> drone. Returns false if the sender learns the packet was lost
  // (known at once in this model: the retries are drawn when it is sent).
  bool send_uplink(dsl::SimTime now, int drone, const fw::CrtpPacket& packet, bool broadcast = false);
  // Drone -> ground station.
  bool send_downlink(dsl::SimTime now, int drone, const fw::CrtpPacket& packet);

  using Sink = std::function<void(int drone, const fw::CrtpPacket&)>;
  // Delivers, in (arrival time, drone, order) order, every packet due by `now`.
  void deliver_uplink(dsl::SimTime now, const Sink& sink);
  void deliver_downlink(dsl::SimTime now, const Sink& sink);

  void add_outage(int drone, dsl::SimTime from, dsl::SimTime to);
  const LinkCounters& uplink_counters(int drone) const;
  const LinkCounters& downlink_counters(int drone) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crazysim::rt
