#include "runtime/client/udp_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace crazysim::client {

namespace {

sockaddr_in resolve(const std::string& host, int port) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<std::uint16_t>(port));
  const std::string h = host == "localhost" ? "127.0.0.1" : host;
  if (::inet_pton(AF_INET, h.c_str(), &sa.sin_addr) != 1)
    throw std::invalid_argument("'" + host + "' is not an IPv4 address");
  return sa;
}

sockaddr_in parse_uri(const std::string& uri) {
  const std::string scheme = "udp://";
  if (uri.compare(0, scheme.size(), scheme) != 0)
    throw std::invalid_argument("'" + uri + "' is not a udp://HOST:PORT URI");
  const std::string rest = uri.substr(scheme.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
    throw std::invalid_argument("'" + uri + "' has no HOST:PORT");
  int port = 0;
  for (std::size_t i = colon + 1; i < rest.size(); ++i) {
    if (rest[i] < '0' || rest[i] > '9' || port > 65535)
      throw std::invalid_argument("'" + uri + "' has a bad port");
    port = port * 10 + (rest[i] - '0');
  }
  if (port <= 0 || port > 65535) throw std::invalid_argument("'" + uri + "' has a bad port");
  return resolve(rest.substr(0, colon), port);
}

int open_socket() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error(std::string("cannot open a UDP socket: ") + strerror(errno));
  return fd;
}

}  // namespace

UdpLink::UdpLink(const std::string& uri) {
  const sockaddr_in sa = parse_uri(uri);
  fd_ = open_socket();
  // connect(): send() goes there, and only that address's datagrams are received.
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&sa), sizeof sa) != 0) {
    const std::string why = strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot reach " + uri + ": " + why);
  }
}

UdpLink::~UdpLink() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpLink::send(const fw::CrtpPacket& packet) {
  std::uint8_t bytes[1 + fw::kCrtpMaxPayload];
  const std::size_t n = packet.size > fw::kCrtpMaxPayload ? fw::kCrtpMaxPayload : packet.size;
  bytes[0] = packet.header;
  std::memcpy(bytes + 1, packet.data.data(), n);
  send_raw(bytes, n + 1);
}

void UdpLink::send_raw(const void* bytes, std::size_t n) {
  // ECONNREFUSED (nobody listening yet) is a lost packet, as on a radio.
  (void)::send(fd_, bytes, n, 0);
}

bool UdpLink::receive(fw::CrtpPacket& out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (::poll(&p, 1, left > 0 ? static_cast<int>(left) : 0) > 0) {
      std::uint8_t buffer[64];
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n >= 1 && n <= 1 + fw::kCrtpMaxPayload) {
        out = fw::CrtpPacket{};
        out.header = buffer[0];
        out.size = static_cast<std::uint8_t>(n - 1);
        std::memcpy(out.data.data(), buffer + 1, static_cast<std::size_t>(n - 1));
        return true;
      }
      // A refused send shows up here as an error, a malformed reply is ignored.
    }
    if (left <= 0) return false;
  }
}

std::vector<std::string> scan_udp(const std::string& host, int first_port, int count,
                                  int timeout_ms) {
  std::vector<std::string> found;
  const int fd = open_socket();
  // The scanning socket's own port (the kernel's pick) may lie in the range: polling it
  // would read its own poll back as an answer.
  sockaddr_in self{};
  self.sin_family = AF_INET;
  self.sin_addr.s_addr = htonl(INADDR_ANY);
  socklen_t self_len = sizeof self;
  ::bind(fd, reinterpret_cast<sockaddr*>(&self), sizeof self);  // port 0: the kernel's pick
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&self), &self_len);
  const std::uint8_t poll_byte = 0xFF;
  for (int port = first_port; port < first_port + count; ++port) {
    sockaddr_in sa = resolve(host, port);
    const bool local = (ntohl(sa.sin_addr.s_addr) >> 24) == 127;
    if (local && sa.sin_port == self.sin_port) continue;
    ::sendto(fd, &poll_byte, 1, 0, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) break;
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) break;
      std::uint8_t buffer[64];
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n =
          ::recvfrom(fd, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n > 0 && from.sin_port == sa.sin_port) {
        found.push_back("udp://" + host + ":" + std::to_string(port));
        break;
      }
    }
  }
  ::close(fd);
  return found;
}

}  // namespace crazysim::client
