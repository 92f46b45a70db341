// Tests pick their UDP ports here: a run of `count` consecutive ports on 127.0.0.1 that
// were free a moment ago (so parallel tests and a running server do not collide).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <vector>

namespace crazysim::testing {

inline int free_udp_base_port(int count) {
  // Start from a port the kernel hands out, so separate processes spread apart.
  for (int attempt = 0; attempt < 200; ++attempt) {
    int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(probe, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    socklen_t len = sizeof sa;
    ::getsockname(probe, reinterpret_cast<sockaddr*>(&sa), &len);
    ::close(probe);
    const int base = ntohs(sa.sin_port);
    if (base + count > 65535) continue;
    std::vector<int> fds;
    bool ok = true;
    for (int k = 0; k < count && ok; ++k) {
      const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
      sockaddr_in p{};
      p.sin_family = AF_INET;
      p.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      p.sin_port = htons(static_cast<std::uint16_t>(base + k));
      ok = ::bind(fd, reinterpret_cast<sockaddr*>(&p), sizeof p) == 0;
      fds.push_back(fd);
    }
    for (int fd : fds) ::close(fd);
    if (ok) return base;
  }
  return 0;
}

}  // namespace crazysim::testing
