#include "runtime/ground/timeline.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "dsl/names.h"
#include "firmware/registry.h"
#include "runtime/client/packets.h"
#include "runtime/client/toc.h"

namespace crazysim::rt {
namespace {

namespace cflib = client::packets;
constexpr double kRadToDeg = 180.0 / M_PI;

// The high-level commander packet of a command, if it is one.
bool high_level(const dsl::CommandBody& body, fw::CrtpPacket& out) {
  if (auto* c = std::get_if<dsl::Takeoff>(&body)) {
    out = c->velocity_mps ? cflib::hl_takeoff_with_velocity(c->height_m, *c->velocity_mps, false)
                          : cflib::hl_takeoff(c->height_m, c->duration_s);
  } else if (auto* c = std::get_if<dsl::Land>(&body)) {
    out = c->velocity_mps ? cflib::hl_land_with_velocity(c->height_m, *c->velocity_mps, false)
                          : cflib::hl_land(c->height_m, c->duration_s);
  } else if (auto* c = std::get_if<dsl::GoTo>(&body)) {
    out = cflib::hl_go_to(c->position_m.x, c->position_m.y, c->position_m.z, c->yaw_rad,
                          c->duration_s, c->relative, c->linear);
  } else if (std::holds_alternative<dsl::Stop>(body)) {
    out = cflib::hl_stop();
  } else {
    return false;
  }
  return true;
}

// A param write [u16 id, value] as cflib sends it once it has the TOC.
bool param_write(const fw::Drone& cf, const std::string& name, double value, fw::CrtpPacket& out) {
  const fw::Registry& reg = cf.registry();
  const int id = reg.find_param(name);
  if (id < 0) return false;
  const fw::ParamEntry& e = reg.params()[id];
  if (e.read_only()) return false;
  std::uint8_t bytes[2 + 8] = {static_cast<std::uint8_t>(id & 0xFF),
                               static_cast<std::uint8_t>(id >> 8)};
  const std::uint8_t type = fw::param_toc_type(e);
  if (!client::encode_param(type, value, bytes + 2)) return false;
  out = fw::CrtpPacket::make(fw::CrtpPort::Param, 2, bytes, 2 + client::param_type_size(type));
  return true;
}

}  // namespace

std::string unwritable_param_help(const fw::Drone& cf, const std::string& name,
                                  const std::string& tail) {
  const fw::Registry& reg = cf.registry();
  if (reg.find_param(name) >= 0) return "`" + name + "` is read-only; " + tail;
  std::vector<std::string> names;
  for (const auto& e : reg.params()) names.push_back(e.group + "." + e.name);
  std::string near = dsl::closest_name(name, names);
  return near.empty() ? tail : "the closest is `" + near + "`; " + tail;
}

namespace {

dsl::Diagnostic located(const dsl::Scenario& s, const dsl::Command& c, std::string message,
                        std::string help) {
  dsl::Diagnostic d;
  d.file = s.file;
  d.where = c.where;
  d.message = std::move(message);
  d.help = std::move(help);
  return d;
}

}  // namespace

const char* const kParamValueHelp =
    "a client cannot write it either (cflib refuses it); `crazysim firmware params` lists "
    "every param with its type";

std::string param_value_problem(const fw::Drone& cf, const std::string& name, double value) {
  const fw::Registry& reg = cf.registry();
  const int id = reg.find_param(name);
  if (id < 0) return {};
  const std::string why = fw::var_value_problem(reg.params()[id].type, value);
  return why.empty() ? why : "`" + name + "`: " + why;
}

Timeline::Timeline(const dsl::Scenario& scenario,
                   const std::vector<std::unique_ptr<fw::Drone>>& firmware,
                   const std::function<bool(int drone)>& skip_params)
    : scenario_(scenario),
      streams_(static_cast<int>(scenario.drones.size())),
      param_writes_(scenario.timeline.size()) {
  for (std::size_t i = 0; i < scenario.timeline.size(); ++i) {
    const dsl::Command& c = scenario.timeline[i];
    if (std::holds_alternative<dsl::Follow>(c.body)) {
      // Flown by the follow player (runtime/ground/follow_player.h), before the timeline.
    } else if (auto* p = std::get_if<dsl::SetParam>(&c.body)) {
      for (int d : c.targets) {
        if (skip_params && skip_params(d)) continue;
        fw::CrtpPacket pkt;
        if (std::string why = param_value_problem(*firmware.at(d), p->name, p->value);
            !why.empty()) {
          unsupported_.push_back(located(scenario, c, why, kParamValueHelp));
          break;
        }
        if (!param_write(*firmware.at(d), p->name, p->value, pkt)) {
          unsupported_.push_back(
              located(scenario, c, "the firmware has no writable param `" + p->name + "`",
                      unwritable_param_help(*firmware.at(d), p->name,
                                            "`crazysim firmware params` lists every param "
                                            "with its type")));
          break;
        }
        param_writes_[i].push_back({d, pkt});
      }
    }
  }
}

void Timeline::play(const dsl::Command& c, std::size_t index, dsl::SimTime now, Radio& radio) {
  const dsl::SimTime end = scenario_.duration;
  fw::CrtpPacket hl;
  if (high_level(c.body, hl)) {
    for (int d : c.targets) {
      streams_.stop(now, d, radio);  // a script ends its stream before a high-level command
      radio.send_uplink(now, d, hl, c.broadcast);
    }
  } else if (auto* h = std::get_if<dsl::Hover>(&c.body)) {
    const dsl::Hover v = *h;
    for (int d : c.targets)
      streams_.start(
          now, d, dsl::seconds_to_time(1.0 / v.rate_hz), v.until > 0 ? v.until : end,
          [v](dsl::SimTime) {
            return cflib::setpoint_hover(v.velocity_mps.x, v.velocity_mps.y,
                                         v.yaw_rate_rps * kRadToDeg, v.z_m);
          },
          radio);
  } else if (auto* vel = std::get_if<dsl::Velocity>(&c.body)) {
    const dsl::Velocity v = *vel;
    for (int d : c.targets)
      streams_.start(
          now, d, dsl::seconds_to_time(1.0 / v.rate_hz), v.until > 0 ? v.until : end,
          [v](dsl::SimTime) {
            return cflib::setpoint_velocity_world(v.velocity_mps.x, v.velocity_mps.y,
                                                  v.velocity_mps.z, v.yaw_rate_rps * kRadToDeg);
          },
          radio);
  } else if (std::holds_alternative<dsl::SetParam>(c.body)) {
    for (const auto& [d, pkt] : param_writes_[index]) radio.send_uplink(now, d, pkt, c.broadcast);
  } else if (auto* f = std::get_if<dsl::Fault>(&c.body)) {
    if (f->kind == dsl::Fault::Kind::RadioOutage)
      for (int d : c.targets) radio.add_outage(d, now, now + dsl::seconds_to_time(f->duration_s));
  }
}

void Timeline::fire_due(dsl::SimTime now, Radio& radio) {
  const auto& cmds = scenario_.timeline;
  while (next_ < cmds.size() && cmds[next_].time <= now) {
    play(cmds[next_], next_, now, radio);
    ++next_;
  }
  streams_.fire_due(now, radio);
}

void Timeline::take_due_faults(dsl::SimTime now, std::vector<DueFault>& faults) {
  const auto& cmds = scenario_.timeline;
  for (; next_fault_ < cmds.size() && cmds[next_fault_].time <= now; ++next_fault_) {
    const auto* f = std::get_if<dsl::Fault>(&cmds[next_fault_].body);
    if (f == nullptr || f->kind == dsl::Fault::Kind::RadioOutage) continue;
    for (int d : cmds[next_fault_].targets) faults.push_back({d, *f});
  }
}

}  // namespace crazysim::rt
