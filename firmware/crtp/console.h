// CRTP port 0 (console): firmware text to the client, in packets of up to 30 bytes.
#pragma once

#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

struct Console {
  // Queues `text` as console packets.
  static void print(const char* text, std::vector<CrtpPacket>& out);
};

}  // namespace crazysim::fw
