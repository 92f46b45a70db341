#include "runtime/serve/external_clients.h"

namespace crazysim::rt {

void ExternalClients::inject(dsl::SimTime now, Radio& radio) {
  bridge_.poll([&](int drone, const fw::CrtpPacket& packet) {
    if (drone >= radio.drone_count()) return;
    ++counters_.uplink;
    const bool acked = radio.send_uplink(now, drone, packet);
    if (!acked) {
      ++counters_.uplink_lost;
      return;
    }
    if (is_poll(packet)) {
      // The acknowledgement carries an empty packet back: what the scan waits for.
      ++counters_.polls;
      fw::CrtpPacket empty;
      empty.header = 0xF3;
      radio.send_downlink(now, drone, empty);
    }
  });
}

void ExternalClients::deliver(int drone, const fw::CrtpPacket& packet) {
  if (drone < 0 || drone >= bridge_.drones()) return;
  ++counters_.downlink;
  bridge_.send(drone, packet);
}

}  // namespace crazysim::rt
