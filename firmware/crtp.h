// A CRTP packet as it crosses the radio: a header byte and up to 30 payload bytes.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <initializer_list>

namespace crazysim::fw {

constexpr int kCrtpMaxPayload = 30;

enum class CrtpPort : std::uint8_t {
  Console = 0,
  Param = 2,
  Setpoint = 3,  // legacy RPYT
  Mem = 4,
  Log = 5,
  Localization = 6,
  GenericSetpoint = 7,
  HighLevelCommander = 8,
  Supervisor = 9,
  Platform = 13,
  Link = 15,
};

struct CrtpPacket {
  std::uint8_t header = 0;  // port << 4 | link bits (3:2) | channel (1:0)
  std::uint8_t size = 0;    // payload bytes, 0..30
  std::array<std::uint8_t, kCrtpMaxPayload> data{};

  std::uint8_t port() const { return header >> 4; }
  std::uint8_t channel() const { return header & 0x03; }
  bool is_null() const { return (header & 0xF3) == 0xF3; }

  static CrtpPacket make(CrtpPort port, std::uint8_t channel, const void* payload, std::size_t n) {
    CrtpPacket p;
    p.header =
        static_cast<std::uint8_t>((static_cast<std::uint8_t>(port) << 4) | 0x0C | (channel & 0x03));
    p.size = static_cast<std::uint8_t>(n > kCrtpMaxPayload ? kCrtpMaxPayload : n);
    if (p.size) std::memcpy(p.data.data(), payload, p.size);
    return p;
  }
  static CrtpPacket make(CrtpPort port, std::uint8_t channel,
                         std::initializer_list<std::uint8_t> bytes) {
    std::array<std::uint8_t, kCrtpMaxPayload> tmp{};
    std::size_t n = 0;
    for (auto b : bytes)
      if (n < tmp.size()) tmp[n++] = b;
    return make(port, channel, tmp.data(), n);
  }
};

}  // namespace crazysim::fw
