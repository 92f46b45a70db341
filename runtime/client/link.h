// What the client talks through: a CRTP packet link (UDP to `crazysim serve`, or an
// in-process link in tests). send() may be called from any thread.
#pragma once

#include "firmware/crtp.h"

namespace crazysim::client {

class Link {
 public:
  virtual ~Link() = default;
  // Sends one packet; a failure to send is not reported (the link is lossy anyway).
  virtual void send(const fw::CrtpPacket& packet) = 0;
  // Waits up to timeout_ms for a packet; false on timeout.
  virtual bool receive(fw::CrtpPacket& out, int timeout_ms) = 0;
};

}  // namespace crazysim::client
