// CRC-32 (IEEE 802.3, reflected, as zlib), used as the TOC's cache key.
#pragma once

#include <cstddef>
#include <cstdint>

namespace crazysim::fw {

inline std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

}  // namespace crazysim::fw
