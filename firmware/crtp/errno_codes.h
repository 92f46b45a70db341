// The newlib errno values the firmware's CRTP replies carry.
#pragma once

#include <cstdint>

namespace crazysim::fw {

constexpr std::uint8_t kENOENT = 2, kEIO = 5, kE2BIG = 7, kENOEXEC = 8, kENOMEM = 12, kEACCES = 13,
                       kEBUSY = 16, kEEXIST = 17, kEINVAL = 22;

}  // namespace crazysim::fw
