// Helpers for the CRTP service tests: packets packed as cflib's struct.pack does.
#pragma once

#include <cstring>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/crtp.h"

namespace crazysim::fw::testing {

class Pack {
 public:
  Pack& u8(std::uint8_t v) {
    b.push_back(v);
    return *this;
  }
  Pack& u16(std::uint16_t v) { return u8(v & 0xFF).u8(v >> 8); }
  Pack& i16(std::int16_t v) { return u16(static_cast<std::uint16_t>(v)); }
  Pack& u32(std::uint32_t v) { return u16(v & 0xFFFF).u16(v >> 16); }
  Pack& f(float v) {
    std::uint32_t t;
    std::memcpy(&t, &v, 4);
    return u32(t);
  }
  Pack& str(const char* s) {
    while (*s) u8(static_cast<std::uint8_t>(*s++));
    return u8(0);
  }
  CrtpPacket to(CrtpPort port, std::uint8_t ch) const {
    return CrtpPacket::make(port, ch, b.data(), b.size());
  }
  std::vector<std::uint8_t> b;
};

inline std::vector<std::uint8_t> payload(const CrtpPacket& p) {
  return std::vector<std::uint8_t>(p.data.begin(), p.data.begin() + p.size);
}

inline float f32_at(const CrtpPacket& p, int off) {
  float v;
  std::memcpy(&v, p.data.data() + off, 4);
  return v;
}

inline std::uint32_t u32_at(const CrtpPacket& p, int off) {
  std::uint32_t v;
  std::memcpy(&v, p.data.data() + off, 4);
  return v;
}

inline std::uint16_t u16_at(const CrtpPacket& p, int off) {
  return static_cast<std::uint16_t>(p.data[off] | (p.data[off + 1] << 8));
}

// Sends one packet and returns what came back (the outbox is cleared first).
inline std::vector<CrtpPacket> exchange(Crazyflie& cf, const CrtpPacket& p) {
  cf.outbox().clear();
  cf.receive(p);
  std::vector<CrtpPacket> r = cf.outbox();
  cf.outbox().clear();
  return r;
}

}  // namespace crazysim::fw::testing
