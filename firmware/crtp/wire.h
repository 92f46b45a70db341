// Little-endian field access for CRTP payloads, bounds-checked against the packet size.
#pragma once

#include <cstdint>
#include <cstring>

#include "firmware/crtp.h"

namespace crazysim::fw {

// Reads fields from a packet's payload; a read past the payload's end marks it bad.
class WireReader {
 public:
  explicit WireReader(const CrtpPacket& p, int offset = 0) : p_(p), pos_(offset) {}
  bool ok() const { return ok_; }
  int pos() const { return pos_; }
  int remaining() const { return p_.size - pos_; }
  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(take(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(take(4)); }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  float f32() {
    const std::uint32_t b = u32();
    float f;
    std::memcpy(&f, &b, 4);
    return f;
  }
  const std::uint8_t* bytes(int n) {
    if (n < 0 || pos_ + n > p_.size) {
      ok_ = false;
      return nullptr;
    }
    const std::uint8_t* r = p_.data.data() + pos_;
    pos_ += n;
    return r;
  }

 private:
  std::uint32_t take(int n) {
    if (pos_ + n > p_.size) {
      ok_ = false;
      pos_ = p_.size;
      return 0;
    }
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint32_t>(p_.data[pos_ + i]) << (8 * i);
    pos_ += n;
    return v;
  }
  const CrtpPacket& p_;
  int pos_;
  bool ok_ = true;
};

// Builds a reply payload; writes past 30 bytes are dropped and mark it bad.
class WireWriter {
 public:
  WireWriter(CrtpPort port, std::uint8_t channel) {
    p_.header =
        static_cast<std::uint8_t>((static_cast<std::uint8_t>(port) << 4) | 0x0C | (channel & 0x03));
  }
  explicit WireWriter(std::uint8_t header) { p_.header = header; }
  WireWriter& u8(std::uint8_t v) { return put(v, 1); }
  WireWriter& u16(std::uint16_t v) { return put(v, 2); }
  WireWriter& u32(std::uint32_t v) { return put(v, 4); }
  WireWriter& f32(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    return put(b, 4);
  }
  WireWriter& bytes(const void* src, int n) {
    if (p_.size + n > kCrtpMaxPayload) {
      ok_ = false;
      n = kCrtpMaxPayload - p_.size;
    }
    if (n > 0) std::memcpy(p_.data.data() + p_.size, src, static_cast<std::size_t>(n));
    p_.size = static_cast<std::uint8_t>(p_.size + (n > 0 ? n : 0));
    return *this;
  }
  WireWriter& str(const char* s) { return bytes(s, static_cast<int>(std::strlen(s)) + 1); }
  int size() const { return p_.size; }
  bool ok() const { return ok_; }
  const CrtpPacket& packet() const { return p_; }

 private:
  WireWriter& put(std::uint32_t v, int n) {
    if (p_.size + n > kCrtpMaxPayload) {
      ok_ = false;
      return *this;
    }
    for (int i = 0; i < n; ++i) p_.data[p_.size++] = static_cast<std::uint8_t>(v >> (8 * i));
    return *this;
  }
  CrtpPacket p_;
  bool ok_ = true;
};

}  // namespace crazysim::fw
