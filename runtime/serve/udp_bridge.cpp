#include "runtime/serve/udp_bridge.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace crazysim::rt {

bool datagram_to_packet(const std::uint8_t* bytes, std::size_t n, fw::CrtpPacket& out) {
  if (n == 0 || n > 1 + static_cast<std::size_t>(fw::kCrtpMaxPayload)) return false;
  out = fw::CrtpPacket{};
  out.header = bytes[0];
  out.size = static_cast<std::uint8_t>(n - 1);
  std::memcpy(out.data.data(), bytes + 1, n - 1);
  return true;
}

namespace {

// A non-blocking UDP socket bound to address:port (0: a port the kernel picks); -1 with
// errno set when it cannot be.
int bound_socket(const in_addr& address, int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return -1;
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr = address;
  sa.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    return -1;
  }
  return fd;
}

int bound_port(int fd) {
  sockaddr_in sa{};
  socklen_t len = sizeof sa;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len) != 0) return 0;
  return ntohs(sa.sin_port);
}

}  // namespace

struct UdpBridge::Impl {
  struct Socket {
    int fd = -1;
    bool has_peer = false;
    sockaddr_in peer{};
    BridgeCounters counters;
  };
  std::string bind_address;
  int base_port = 0;
  std::vector<Socket> sockets;
  std::vector<pollfd> pollfds;

  ~Impl() {
    for (auto& s : sockets)
      if (s.fd >= 0) ::close(s.fd);
  }
};

UdpBridge::UdpBridge(const std::string& bind_address, int base_port, int drones)
    : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  impl.bind_address = bind_address;
  impl.base_port = base_port;
  in_addr address{};
  if (::inet_pton(AF_INET, bind_address.c_str(), &address) != 1)
    throw std::runtime_error("cannot bind to '" + bind_address + "': not an IPv4 address");
  if (base_port < 0 || drones < 1 || base_port + drones - 1 > 65535)
    throw std::runtime_error("ports " + std::to_string(base_port) + ".." +
                             std::to_string(base_port + drones - 1) + " are not valid UDP ports");
  impl.sockets.resize(drones);
  if (base_port == 0) {
    // The kernel picks the first port; the next ones must be free too. The sockets are
    // held from the first bind on, so no other process can take a port in between.
    for (int attempt = 0; attempt < kMaxPortAttempts && impl.base_port == 0; ++attempt) {
      const int first = bound_socket(address, 0);
      if (first < 0) break;
      std::vector<int> fds{first};
      const int base = bound_port(first);
      bool ok = base > 0 && base + drones - 1 <= 65535;
      for (int k = 1; k < drones && ok; ++k) {
        const int fd = bound_socket(address, base + k);
        ok = fd >= 0;
        if (ok) fds.push_back(fd);
      }
      if (!ok) {
        for (int fd : fds) ::close(fd);
        continue;
      }
      impl.base_port = base;
      for (int k = 0; k < drones; ++k) impl.sockets[k].fd = fds[k];
    }
    if (impl.base_port == 0)
      throw std::runtime_error("cannot find " + std::to_string(drones) +
                               " consecutive free UDP ports on " + bind_address);
  } else {
    for (int k = 0; k < drones; ++k) {
      const int fd = bound_socket(address, base_port + k);
      if (fd < 0)
        throw std::runtime_error("cannot bind udp://" + bind_address + ":" +
                                 std::to_string(base_port + k) + ": " + strerror(errno));
      impl.sockets[k].fd = fd;
    }
  }
  for (const auto& s : impl.sockets) impl.pollfds.push_back(pollfd{s.fd, POLLIN, 0});
}

UdpBridge::~UdpBridge() = default;

void UdpBridge::poll(const Sink& sink) {
  std::uint8_t buffer[2048];
  // One system call asks which sockets have datagrams waiting; only those are read (most
  // ticks none has: a read of each would be a failed call per drone and tick).
  const timespec now{0, 0};
  if (::ppoll(impl_->pollfds.data(), impl_->pollfds.size(), &now, nullptr) <= 0) return;
  for (int k = 0; k < static_cast<int>(impl_->sockets.size()); ++k) {
    if (!(impl_->pollfds[static_cast<std::size_t>(k)].revents & POLLIN)) continue;
    auto& s = impl_->sockets[k];
    for (int read = 0; read < kMaxDatagramsPerPoll; ++read) {
      sockaddr_in from{};
      socklen_t from_len = sizeof from;
      // MSG_TRUNC: the real length even when it exceeds the buffer.
      const ssize_t n = ::recvfrom(s.fd, buffer, sizeof buffer, MSG_TRUNC,
                                   reinterpret_cast<sockaddr*>(&from), &from_len);
      if (n < 0) break;  // EAGAIN: nothing more (other errors: try again next tick)
      fw::CrtpPacket packet;
      if (!datagram_to_packet(buffer, static_cast<std::size_t>(n), packet)) {
        ++s.counters.malformed;  // not a packet: it changes nothing, not even the peer
        continue;
      }
      s.peer = from;
      s.has_peer = true;
      ++s.counters.received;
      if (sink) sink(k, packet);
    }
  }
}

void UdpBridge::send(int drone, const fw::CrtpPacket& packet) {
  auto& s = impl_->sockets.at(drone);
  if (!s.has_peer) {
    ++s.counters.unsent;
    return;
  }
  std::uint8_t bytes[1 + fw::kCrtpMaxPayload];
  const std::size_t size = packet.size > fw::kCrtpMaxPayload ? fw::kCrtpMaxPayload : packet.size;
  bytes[0] = packet.header;
  std::memcpy(bytes + 1, packet.data.data(), size);
  const ssize_t n =
      ::sendto(s.fd, bytes, 1 + size, 0, reinterpret_cast<sockaddr*>(&s.peer), sizeof s.peer);
  if (n == static_cast<ssize_t>(1 + size))
    ++s.counters.sent;
  else
    ++s.counters.unsent;
}

void UdpBridge::wait(std::int64_t timeout_us) {
  if (timeout_us <= 0) return;
  timespec ts{static_cast<time_t>(timeout_us / 1000000),
              static_cast<long>(timeout_us % 1000000) * 1000};
  ::ppoll(impl_->pollfds.data(), impl_->pollfds.size(), &ts, nullptr);
}

int UdpBridge::drones() const { return static_cast<int>(impl_->sockets.size()); }
int UdpBridge::port(int drone) const { return impl_->base_port + drone; }
std::string UdpBridge::uri(int drone) const {
  // A wildcard bind is reachable on the loopback address.
  const std::string host = impl_->bind_address == "0.0.0.0" ? "127.0.0.1" : impl_->bind_address;
  return "udp://" + host + ":" + std::to_string(port(drone));
}
const BridgeCounters& UdpBridge::counters(int drone) const {
  return impl_->sockets.at(drone).counters;
}

}  // namespace crazysim::rt
