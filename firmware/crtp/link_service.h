// CRTP port 15 (link): echo, source ("Bitcraze Crazyflie", 30 bytes), sink, null.
#pragma once

#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

struct LinkService {
  enum Channel : std::uint8_t { kEcho = 0, kSource = 1, kSink = 2, kNull = 3 };
  static void handle(const CrtpPacket& p, std::vector<CrtpPacket>& out);
};

}  // namespace crazysim::fw
