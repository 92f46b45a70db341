// The simulated radio between the ground station and every drone: latency per
// packet and direction, acknowledged unicast with retries, lossy broadcast, order
// kept per direction, shared-radio bandwidth, outages, counters.
//
// The model, per packet (all of it decided when the packet is sent, from the random
// stream of (seed, drone, direction), so the sender learns at once what happened):
// - Attempt j (0-based) of a unicast packet starts at s + j * (airtime + retry interval),
//   where s is when the radio is free; it fails with probability `loss` or when the
//   drone is in an outage at that moment. After 1 + retries failed attempts the packet
//   is dropped and send_* returns false. Broadcast packets get one attempt, no ack.
// - Arrival = end of the successful attempt + a latency drawn from the profile, then
//   held back, if need be, until the previous packet of that drone and direction has
//   arrived (order is kept per direction, as on the real link).
// - Airtime: without `bandwidth_pps` every drone has a link of its own and no airtime.
//   With it, the drones of a profile are grouped into radios (place_on_radios); each
//   radio moves one
//   packet (either direction) per 1 / bandwidth_pps seconds, first come first served,
//   packets sent at the same instant in call order; the radio is also busy while it
//   waits to retry. A broadcast sent to several drones of one radio at the same
//   instant is one transmission.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"

namespace crazysim::rt {

// Which physical radio serves a drone and its place on it. A radio addresses its drones
// by the last byte of the radio address, the id in packed localization packets, so one
// radio serves at most kMaxDronesPerRadio drones and a drone's id is its place (0..255):
// ids are unique per radio, however large the fleet. The drones of each profile are
// placed in drone order: `drones_per_radio` N > 0 fills radios of N (at most 256); 0
// ("all of its users") puts them on one radio, or, past 256 drones, on the fewest radios
// that can address them, as evenly as possible (300 drones: two radios of 150), as a lab
// would split a fleet across Crazyradios.
constexpr int kMaxDronesPerRadio = 256;
struct RadioPlace {
  int radio = 0;           // 0-based, over every profile
  int index_on_radio = 0;  // 0..kMaxDronesPerRadio-1: the drone's packed-localization id
};
std::vector<RadioPlace> place_on_radios(const std::vector<dsl::RadioProfile>& profiles,
                                        const std::vector<int>& profile_of_drone);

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
  Radio(const Radio&) = delete;
  Radio& operator=(const Radio&) = delete;

  // Ground station -> drone. Returns false if the sender learns the packet was lost
  // (known at once in this model: the retries are drawn when it is sent). A broadcast
  // packet is never acknowledged: it returns true even when lost (counted as lost).
  bool send_uplink(dsl::SimTime now, int drone, const fw::CrtpPacket& packet,
                   bool broadcast = false);
  // Drone -> ground station (always acknowledged unicast).
  bool send_downlink(dsl::SimTime now, int drone, const fw::CrtpPacket& packet);
  // One broadcast to several drones (one transmission per radio). Each drone may lose it.
  void send_broadcast(dsl::SimTime now, const std::vector<int>& drones,
                      const fw::CrtpPacket& packet);

  using Sink = std::function<void(int drone, const fw::CrtpPacket&)>;
  // Delivers, in (arrival time, drone, order) order, every packet due by `now`.
  // A packet sent with zero latency at `now` is delivered by a call with the same `now`.
  void deliver_uplink(dsl::SimTime now, const Sink& sink);
  void deliver_downlink(dsl::SimTime now, const Sink& sink);

  // No attempt in [from, to) reaches or leaves the drone.
  void add_outage(int drone, dsl::SimTime from, dsl::SimTime to);
  bool in_outage(int drone, dsl::SimTime t) const;

  const LinkCounters& uplink_counters(int drone) const;
  const LinkCounters& downlink_counters(int drone) const;

  int drone_count() const;
  // Which radio serves the drone and its place on it (place_on_radios).
  int radio_of(int drone) const;
  int index_on_radio(int drone) const;
  // Packets sent but not yet delivered, both directions.
  std::size_t in_flight() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crazysim::rt
