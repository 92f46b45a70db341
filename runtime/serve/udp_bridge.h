// The UDP side of `crazysim serve`: one socket per drone on consecutive ports, in the
// wire format of the stock cflib UDP driver (one CRTP packet per datagram: the header
// byte, then 0..30 payload bytes; no handshake, no length, no checksum). Replies go to
// whichever address sent the drone's latest packet (cflib scans from one socket and
// connects from another).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::rt {

struct BridgeCounters {
  std::uint64_t received = 0;   // well-formed datagrams
  std::uint64_t malformed = 0;  // empty or longer than 31 bytes: dropped
  std::uint64_t sent = 0;       // datagrams sent back
  std::uint64_t unsent = 0;     // replies with no client to go to, or a failed send
};

class UdpBridge {
 public:
  // Binds `drones` sockets on bind_address:base_port + k. Throws std::runtime_error
  // with a message naming the address and port when one cannot be bound. A base port of 0
  // asks the kernel for one with `drones` free ports from it (port(0) says which).
  UdpBridge(const std::string& bind_address, int base_port, int drones);
  static constexpr int kMaxPortAttempts = 100;
  ~UdpBridge();
  UdpBridge(const UdpBridge&) = delete;
  UdpBridge& operator=(const UdpBridge&) = delete;

  using Sink = std::function<void(int drone, const fw::CrtpPacket&)>;
  // Reads the datagrams waiting on every socket (one ppoll says which have any), without
  // blocking, at most
  // kMaxDatagramsPerPoll per socket (a flood on one port leaves the others' ticks alone;
  // the rest wait in the kernel's buffer); hands the well-formed ones to `sink` in
  // (drone, arrival) order and counts the others.
  void poll(const Sink& sink);
  static constexpr int kMaxDatagramsPerPoll = 64;
  // Sends a packet to the drone's latest client; counted as unsent if there is none.
  void send(int drone, const fw::CrtpPacket& packet);
  // Blocks until a datagram is waiting on some socket or `timeout_us` has passed.
  void wait(std::int64_t timeout_us);

  int drones() const;
  int port(int drone) const;
  std::string uri(int drone) const;  // "udp://127.0.0.1:19850"
  const BridgeCounters& counters(int drone) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Turns one datagram into a packet; false when it is empty or longer than 31 bytes.
bool datagram_to_packet(const std::uint8_t* bytes, std::size_t n, fw::CrtpPacket& out);

}  // namespace crazysim::rt
