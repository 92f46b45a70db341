// The cflib UDP driver's wire format from the client side: `udp://HOST:PORT`, one CRTP
// packet per datagram, no handshake. Also cflib's scan: a bare 0xFF to each port, and
// every port that answers within the timeout is listed.
#pragma once

#include <string>
#include <vector>

#include "runtime/client/link.h"

namespace crazysim::client {

class UdpLink : public Link {
 public:
  // Throws std::invalid_argument for a URI that is not udp://HOST:PORT (IPv4 or
  // "localhost"), std::runtime_error when the socket cannot be opened.
  explicit UdpLink(const std::string& uri);
  ~UdpLink() override;
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  void send(const fw::CrtpPacket& packet) override;
  bool receive(fw::CrtpPacket& out, int timeout_ms) override;

  // Sends raw bytes as one datagram (tests use it for malformed datagrams).
  void send_raw(const void* bytes, std::size_t n);

 private:
  int fd_ = -1;
};

// cflib's scan_interface: URIs of the ports in [first_port, first_port + count) that
// answer a bare 0xFF within timeout_ms.
std::vector<std::string> scan_udp(const std::string& host, int first_port, int count,
                                  int timeout_ms = 100);

}  // namespace crazysim::client
