// Recording and making the STL differential test's traces.
#include "tests/runtime/monitor/stl_traces.h"

#include <cmath>
#include <random>

#include "runtime/sim/simulation.h"

namespace crazysim::rt::stl_ref {

namespace {

using dsl::seconds_to_time;

dsl::Scenario fleet(const std::string& title, int drones, double duration_s, std::uint64_t seed) {
  dsl::Scenario s;
  s.file = "stl_trace.scn";
  s.title = title;
  s.duration = seconds_to_time(duration_s);
  s.seed = seed;
  s.radios.push_back(dsl::RadioProfile{});
  for (int i = 0; i < drones; ++i) {
    dsl::DroneSpec d;
    d.name = "cf" + std::to_string(i + 1);
    d.position_m = {0.8 * i, 0, 0};
    s.drones.push_back(d);
  }
  return s;
}

void at(dsl::Scenario& s, double t_s, dsl::DroneSet targets, dsl::CommandBody body) {
  dsl::Command c;
  c.time = seconds_to_time(t_s);
  c.targets = std::move(targets);
  c.body = std::move(body);
  s.timeline.push_back(std::move(c));
}

dsl::Takeoff takeoff(double height_m, double duration_s) {
  dsl::Takeoff t;
  t.height_m = height_m;
  t.duration_s = duration_s;
  return t;
}

dsl::Land land(double duration_s) {
  dsl::Land l;
  l.duration_s = duration_s;
  return l;
}

dsl::GoTo go_to(dsl::Vec3 p_m, double duration_s) {
  dsl::GoTo g;
  g.position_m = p_m;
  g.duration_s = duration_s;
  return g;
}

dsl::DroneSet all_of(const dsl::Scenario& s) {
  dsl::DroneSet d;
  for (int i = 0; i < static_cast<int>(s.drones.size()); ++i) d.push_back(i);
  return d;
}

std::vector<std::string> names_of(const dsl::Scenario& s) {
  std::vector<std::string> n;
  for (const auto& d : s.drones) n.push_back(d.name);
  return n;
}

NamedTrace named(const std::string& name, const dsl::Scenario& s, int every) {
  return NamedTrace{name, record_run(s, every), names_of(s), {}};
}

}  // namespace

Trace record_run(const dsl::Scenario& scenario, int every) {
  Trace out;
  RunOptions options;
  options.on_observe = [&](dsl::SimTime now, const std::vector<DroneObservation>& drones) {
    if ((now / kTickUs) % every == 0) out.push_back(drones);
  };
  run_scenario(scenario, options);
  return out;
}

std::vector<NamedTrace> recorded_traces(int every) {
  std::vector<NamedTrace> out;
  {  // cf2 climbs to 1.6 m: over an altitude bound of, say, 1.2 m.
    dsl::Scenario s = fleet("altitude violation", 3, 4.0, 11);
    at(s, 0.2, all_of(s), takeoff(1.0, 1.0));
    at(s, 1.8, {1}, go_to({0.8, 0, 1.6}, 1.0));
    out.push_back(named("altitude_violation", s, every));
  }
  {  // Takeoff and landing, nothing wrong.
    dsl::Scenario s = fleet("nominal", 4, 4.5, 12);
    at(s, 0.2, all_of(s), takeoff(0.8, 1.0));
    at(s, 2.5, all_of(s), land(1.2));
    out.push_back(named("nominal", s, every));
  }
  {  // Motor M2 of cf1 at 10 % thrust in hover: it goes down.
    dsl::Scenario s = fleet("motor crash", 3, 4.5, 13);
    at(s, 0.2, all_of(s), takeoff(1.0, 1.0));
    dsl::Fault f;
    f.kind = dsl::Fault::Kind::Motor;
    f.motor = 2;
    f.thrust_share = 0.1;
    at(s, 2.0, {0}, f);
    out.push_back(named("motor_crash", s, every));
  }
  {  // cf2 killed in flight.
    dsl::Scenario s = fleet("kill", 3, 4.0, 14);
    at(s, 0.2, all_of(s), takeoff(1.0, 1.0));
    dsl::Fault f;
    f.kind = dsl::Fault::Kind::Kill;
    at(s, 2.0, {1}, f);
    out.push_back(named("kill", s, every));
  }
  {  // cf3 never takes off.
    dsl::Scenario s = fleet("one stays down", 3, 3.0, 15);
    at(s, 0.2, {0, 1}, takeoff(0.7, 1.0));
    out.push_back(named("never_takes_off", s, every));
  }
  {  // A lossy, jittery radio under go_to commands.
    dsl::Scenario s = fleet("lossy radio", 3, 4.0, 16);
    dsl::RadioProfile& r = s.radios[0];
    r.uplink.kind = r.downlink.kind = dsl::LatencyModel::Kind::Normal;
    r.uplink.a_s = r.downlink.a_s = 8e-3;
    r.uplink.b_s = r.downlink.b_s = 3e-3;
    r.loss = 0.2;
    at(s, 0.2, all_of(s), takeoff(1.0, 1.0));
    at(s, 1.6, {0}, go_to({0.3, 0.4, 1.2}, 1.0));
    at(s, 1.6, {2}, go_to({1.6, -0.4, 0.8}, 1.0));
    out.push_back(named("lossy_radio", s, every));
  }
  return out;
}

NamedTrace with_filled_fields(const NamedTrace& base, std::uint64_t seed) {
  NamedTrace t = base;
  t.name = base.name + "+filled";
  t.observed = {{"pm.vbat", false}, {"stabilizer.controller", true}, {"ctrltarget.z", false}};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.01);
  std::uniform_real_distribution<double> latency_s(0.002, 0.02);
  const double nan = DroneObservation::kNoValue;
  for (std::size_t k = 0; k < t.trace.size(); ++k) {
    for (std::size_t d = 0; d < t.trace[k].size(); ++d) {
      DroneObservation& o = t.trace[k][d];
      o.acceleration_mps2 =
          k == 0 ? Eigen::Vector3d::Constant(nan)
                 : Eigen::Vector3d((o.velocity_mps - t.trace[k - 1][d].velocity_mps) * 1e3);
      o.estimate_m = o.position_m + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      o.yaw_rad = std::atan2(o.velocity_mps.y(), o.velocity_mps.x() + 1e-3);
      // A wall at x = 1.5 m: the clearance shrinks as a drone nears it, negative past it.
      o.clearance_m = 1.5 - o.position_m.x();
      const bool was_flying = k > 0 && t.trace[k - 1][d].flying;
      o.touchdown_speed_mps = k == 0 ? nan : t.trace[k - 1][d].touchdown_speed_mps;
      if (was_flying && !o.flying) o.touchdown_speed_mps = -o.velocity_mps.z();
      // Latency from drone-dependent first packets on; loss growing slowly.
      o.uplink_latency_s = k < 20 * (d + 1) ? nan : latency_s(rng);
      o.uplink_loss = std::min(1.0, 0.001 * static_cast<double>(k) * static_cast<double>(d));
      // A log variable, a param (constant: ties) and a log with gaps.
      o.values = {o.battery_v, 1.0, (k / 40) % 2 == 0 ? o.position_m.z() : nan};
    }
  }
  return t;
}

std::vector<NamedTrace> synthetic_traces() {
  std::vector<NamedTrace> out;
  const double nan = DroneObservation::kNoValue;
  {
    // Three drones, 48 ticks, values on a 1/8 grid repeating every 6 ticks (ties across
    // ticks), cf1 and cf3 at the same heights (ties across drones), cf2 flying only from
    // tick 8, crashing at tick 30.
    NamedTrace t;
    t.name = "synthetic_ties";
    t.drone_names = {"cf1", "cf2", "cf3"};
    t.observed = {{"pm.vbat", false}, {"stabilizer.controller", true}};
    const double steps[6] = {0, 0.25, 0.5, 0.5, 0.25, 0.125};
    for (int k = 0; k < 48; ++k) {
      std::vector<DroneObservation> fleet(3);
      for (int d = 0; d < 3; ++d) {
        DroneObservation& o = fleet[d];
        const double z = steps[(k + (d == 1 ? 2 : 0)) % 6];
        o.position_m = Eigen::Vector3d(0.5 * (d == 2 ? 0 : d), d == 2 ? 0.5 : 0, z);
        o.velocity_mps = Eigen::Vector3d(0.125 * d, 0, steps[k % 6] - 0.25);
        o.acceleration_mps2 =
            k % 7 == 0 ? Eigen::Vector3d::Constant(nan) : Eigen::Vector3d(0, 0, steps[(k + d) % 6]);
        o.tilt_rad = steps[(k + d) % 6] / 4;
        o.yaw_rad = d == 1 ? 0.5 : -0.5;
        o.battery_v = 4.0 - 0.125 * (k / 16);
        const bool flies = d == 1 ? (k >= 8 && k < 30) : (k >= 2 && k < 40);
        o.flying = flies;
        o.crashed = d == 1 && k >= 30;
        o.landed = !o.flying && !o.crashed;
        o.has_reference = (k / 5) % 2 == 1;
        o.reference_m = o.position_m + Eigen::Vector3d(0, 0, 0.25);
        o.estimate_m = o.position_m + Eigen::Vector3d(0.125 * ((k + d) % 3), 0, 0);
        o.clearance_m = 0.25 * ((k + d) % 5) - 0.25;  // ties, and negative (inside a solid)
        o.touchdown_speed_mps = k < 20 ? nan : 0.25 * d;
        o.uplink_latency_s = k < 10 + 5 * d ? nan : 0.0078125 * ((k + d) % 4);
        o.uplink_loss = 0.125 * ((k / 12) % 3);
        o.values = {o.battery_v, k % 9 == 0 ? nan : 1.0};
      }
      t.trace.push_back(fleet);
    }
    out.push_back(t);
  }
  {
    // Two drones at rest, all signals constant: every window is a tie everywhere; the
    // second one has no reference, no latency and no touchdown ever.
    NamedTrace t;
    t.name = "synthetic_flat";
    t.drone_names = {"cf1", "cf2"};
    for (int k = 0; k < 24; ++k) {
      std::vector<DroneObservation> fleet(2);
      fleet[0].position_m = Eigen::Vector3d(0, 0, 0.5);
      fleet[1].position_m = Eigen::Vector3d(0, 0.5, 0.5);
      fleet[0].flying = fleet[1].flying = true;
      fleet[0].landed = fleet[1].landed = false;
      fleet[0].has_reference = true;
      fleet[0].reference_m = Eigen::Vector3d(0, 0, 1);
      fleet[0].uplink_latency_s = 0.0625;
      fleet[0].touchdown_speed_mps = 0.5;
      fleet[0].acceleration_mps2 = Eigen::Vector3d(0, 0, 0);
      t.trace.push_back(fleet);
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace crazysim::rt::stl_ref
