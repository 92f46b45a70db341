// The simulated radio between the ground station and every drone: latency per
// packet and direction, acknowledged unicast with retries, lossy broadcast, order
// kept per direction, shared-radio bandwidth, outages, counters.
//
// The model, per packet (from the random stream of (seed, drone, direction)):
// - Attempt j (0-based) of a unicast packet starts at s + j * (airtime + retry interval),
//   where s is when the radio serves it; it fails with probability `loss` or when the
//   drone is in an outage at that moment. After 1 + retries failed attempts the packet
//   is dropped and counted as lost. Broadcast packets get one attempt, no ack.
// - Arrival = end of the successful attempt + a latency drawn from the profile, then
//   held back, if need be, until the previous packet of that drone and direction has
//   arrived (order is kept per direction, as on the real link).
// - Airtime: without `bandwidth_pps` every drone has a link of its own and no airtime:
//   a packet is served when sent, and send_* returns false at once when it is dropped.
//   With it, the drones of a profile are grouped into radios (place_on_radios), and each
//   radio serves its drones in turn, as a Crazyradio polls the drones on its channel:
//   every drone has one queue (both directions, in sending order) and the radio's
//   broadcasts another; whenever the radio is free it serves the head of the next queue,
//   in cyclic order after the last one served, that holds a packet sent by then. One
//   packet takes 1 / bandwidth_pps of airtime, and the radio stays busy while it waits to
//   retry. So a drone that floods the link delays the others by at most one packet each
//   turn, and latency grows with fleet size once the offered load passes the bandwidth.
//   A packet waiting for its turn is decided when served (during deliver_*, for every
//   transmission that starts before `now`): send_* returns true, and a drop shows in the
//   counters. A broadcast sent to several drones of one radio at the same instant is one
//   transmission.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/radio/link_stats.h"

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

// The signal strength a drone's nRF reports for a packet from the ground station's radio
// (radio.rssi, in -dBm, 0..127): a log-distance model in free space (exponent 2), -40 dBm at
// 1 m, with the radio at the world origin; 0.1 m is the closest distance it resolves. The
// simulated link's losses do not depend on it.
std::uint8_t link_rssi_minus_dbm(double distance_m);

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

  const LinkStats& uplink_counters(int drone) const;
  const LinkStats& downlink_counters(int drone) const;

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
