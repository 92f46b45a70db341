#include "firmware/crtp/link_service.h"

#include <cstring>

namespace crazysim::fw {

void LinkService::handle(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  switch (p.channel()) {
    case kEcho:
      out.push_back(p);
      break;
    case kSource: {
      CrtpPacket r;
      r.header = p.header;
      r.size = kCrtpMaxPayload;
      r.data.fill(0);
      const char* text = "Bitcraze Crazyflie";
      std::memcpy(r.data.data(), text, std::strlen(text));
      out.push_back(r);
      break;
    }
    default:
      break;  // sink and null: no answer
  }
}

}  // namespace crazysim::fw
