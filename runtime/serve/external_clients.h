// Joins external clients (cflib over UDP) to the simulated radio: every datagram that
// reaches a drone's port goes into the radio as an uplink packet, and every downlink
// packet the radio delivers to the ground station goes back out to that drone's client.
// A scan's bare 0xFF (a null packet) is answered, as the real radio's acknowledgement
// is, with an empty null packet (0xF3) over the downlink.
#pragma once

#include <cstdint>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/radio/radio.h"
#include "runtime/serve/udp_bridge.h"

namespace crazysim::rt {

struct ExternalCounters {
  std::uint64_t uplink = 0;  // packets handed to the radio
  // Dropped by the radio after its retries, as known when sent: on a radio with a
  // bandwidth a packet's fate is decided when served, and shows in the radio's counters.
  std::uint64_t uplink_lost = 0;
  std::uint64_t polls = 0;     // null packets answered
  std::uint64_t downlink = 0;  // packets sent back to clients
};

class ExternalClients {
 public:
  explicit ExternalClients(UdpBridge& bridge) : bridge_(bridge) {}

  // Start of a tick: reads every waiting datagram (without blocking) into the radio.
  void inject(dsl::SimTime now, Radio& radio);
  // A downlink packet delivered to the ground station at this tick.
  void deliver(int drone, const fw::CrtpPacket& packet);

  const ExternalCounters& counters() const { return counters_; }
  // True when the packet is the scan poll / keep-alive that the radio answers itself.
  static bool is_poll(const fw::CrtpPacket& packet) { return packet.is_null(); }

 private:
  UdpBridge& bridge_;
  ExternalCounters counters_;
};

}  // namespace crazysim::rt
