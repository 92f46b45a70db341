#include "runtime/ground/setpoint_stream.h"

#include "runtime/client/packets.h"

namespace crazysim::rt {

void SetpointStreams::start(dsl::SimTime now, int drone, dsl::SimTime period, dsl::SimTime until,
                            Maker make, Radio& radio) {
  Stream& s = streams_[drone];
  s.active = true;
  s.next = now;
  s.period = period > 0 ? period : 1000;
  s.until = until;
  s.make = std::move(make);
  fire_due(now, radio);
}

void SetpointStreams::stop(dsl::SimTime now, int drone, Radio& radio) {
  Stream& s = streams_[drone];
  if (!s.active) return;
  s.active = false;
  s.make = nullptr;
  radio.send_uplink(now, drone, client::packets::notify_setpoints_stop());
}

void SetpointStreams::fire_due(dsl::SimTime now, Radio& radio) {
  for (std::size_t d = 0; d < streams_.size(); ++d) {
    Stream& s = streams_[d];
    if (!s.active) continue;
    if (now >= s.until) {
      stop(now, static_cast<int>(d), radio);
      continue;
    }
    if (now >= s.next) {
      radio.send_uplink(now, static_cast<int>(d), s.make(now));
      s.next += s.period;
    }
  }
}

}  // namespace crazysim::rt
