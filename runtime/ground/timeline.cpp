#include "runtime/ground/timeline.h"

#include <type_traits>

#include "runtime/client/packets.h"

namespace crazysim::rt {
namespace {

namespace cflib = client::packets;

// The packet for one command, or false if the runtime does not fly it yet.
bool encode(const dsl::CommandBody& body, fw::CrtpPacket& out) {
  return std::visit(
      [&](const auto& c) -> bool {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, dsl::Takeoff>) {
          out = c.velocity_mps ? cflib::hl_takeoff_with_velocity(c.height_m, *c.velocity_mps, false)
                               : cflib::hl_takeoff(c.height_m, c.duration_s);
          return true;
        } else if constexpr (std::is_same_v<T, dsl::Land>) {
          out = c.velocity_mps ? cflib::hl_land_with_velocity(c.height_m, *c.velocity_mps, false)
                               : cflib::hl_land(c.height_m, c.duration_s);
          return true;
        } else if constexpr (std::is_same_v<T, dsl::GoTo>) {
          out = cflib::hl_go_to(c.position_m.x, c.position_m.y, c.position_m.z, c.yaw_rad,
                                c.duration_s, c.relative, c.linear);
          return true;
        } else if constexpr (std::is_same_v<T, dsl::Stop>) {
          out = cflib::hl_stop();
          return true;
        } else {
          return false;
        }
      },
      body);
}

const char* command_name(const dsl::CommandBody& body) {
  static const char* const names[] = {"takeoff", "land",   "go_to", "stop", "hover",
                                      "velocity", "follow", "set",   "fault"};
  return names[body.index()];
}

}  // namespace

Timeline::Timeline(const dsl::Scenario& scenario) : scenario_(scenario) {
  for (const auto& c : scenario.timeline) {
    fw::CrtpPacket p;
    if (!encode(c.body, p)) {
      dsl::Diagnostic d;
      d.file = scenario.file;
      d.where = c.where;
      d.message = std::string("the runtime cannot fly `") + command_name(c.body) + "` yet";
      d.help = "see docs/architecture.md for what the runtime supports";
      unsupported_.push_back(std::move(d));
    }
  }
}

void Timeline::fire_due(dsl::SimTime now, Radio& radio) {
  const auto& cmds = scenario_.timeline;
  while (next_ < cmds.size() && cmds[next_].time <= now) {
    const dsl::Command& c = cmds[next_++];
    fw::CrtpPacket p;
    if (!encode(c.body, p)) continue;
    for (int drone : c.targets) radio.send_uplink(now, drone, p, c.broadcast);
  }
}

}  // namespace crazysim::rt
