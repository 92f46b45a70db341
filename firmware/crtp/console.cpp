#include "firmware/crtp/console.h"

#include <cstring>

namespace crazysim::fw {

void Console::print(const char* text, std::vector<CrtpPacket>& out) {
  std::size_t n = std::strlen(text);
  while (n > 0) {
    const std::size_t chunk = n > static_cast<std::size_t>(kCrtpMaxPayload) ? kCrtpMaxPayload : n;
    out.push_back(CrtpPacket::make(CrtpPort::Console, 0, text, chunk));
    text += chunk;
    n -= chunk;
  }
}

}  // namespace crazysim::fw
