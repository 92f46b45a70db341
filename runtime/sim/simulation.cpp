#include "runtime/sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "runtime/apps/fleet_apps.h"
#include "runtime/ground/follow_player.h"
#include "runtime/ground/mocap.h"
#include "runtime/ground/timeline.h"
#include "runtime/monitor/closest_pair.h"
#include "runtime/monitor/expectation_monitor.h"
#include "runtime/radio/radio.h"
#include "runtime/sensors/perfect_pose.h"
#include "runtime/sensors/sensor_suite.h"
#include "runtime/sim/worker_pool.h"
#include "runtime/world/world.h"

namespace crazysim::rt {
namespace {

constexpr dsl::SimTime kTick = World::kStep;  // 1 ms

// What the ground station knows of each drone for its MPC: the nominal mass and THRUST_MAX.
std::vector<FollowDroneInfo> follow_infos(const std::vector<DroneBodyConfig>& bodies) {
  std::vector<FollowDroneInfo> out;
  for (const auto& b : bodies) {
    FollowDroneInfo f;
    f.mass_kg = b.mass_kg;
    f.thrust_max_per_motor_n = b.model == "cf21_upgrade" ? 0.18 : 0.12;
    out.push_back(f);
  }
  return out;
}

// The poses the ground station's own controllers (MPC) see: every drone with positioning,
// at its mocap rate, noise and latency ("perfect" positioning: exact and immediate).
std::vector<MocapTarget> ground_mocap_targets(const dsl::Scenario& s) {
  std::vector<MocapTarget> out;
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    MocapTarget t;
    t.drone = static_cast<int>(i);  // unicast frames: the packed id is not used
    t.spec = s.drones[i].positioning ? *s.drones[i].positioning : s.positioning;
    if (t.spec.kind == dsl::PositioningSpec::Kind::FlowDeck) continue;
    if (t.spec.kind == dsl::PositioningSpec::Kind::Perfect) {
      t.spec.noise_m = 0;
      t.spec.latency_s = 0;
    }
    t.spec.send_pose = true;
    out.push_back(t);
  }
  return out;
}

// Diagnostics found after loading carry no source text: quote their lines from the file
// (when it can be read), so they print with a caret like the front end's.
void quote_source_lines(const std::string& file, std::vector<dsl::Diagnostic>& diagnostics) {
  bool needed = false;
  for (const auto& d : diagnostics) needed |= d.where.line > 0 && d.source_line.empty();
  if (!needed) return;
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (auto& d : diagnostics)
    if (d.where.line > 0 && d.source_line.empty() && d.where.line <= static_cast<int>(lines.size()))
      d.source_line = lines[d.where.line - 1];
}

std::vector<DroneBodyConfig> body_configs(const dsl::Scenario& s) {
  std::vector<DroneBodyConfig> out;
  for (const auto& d : s.drones) out.push_back(body_config(d));
  return out;
}

const dsl::PositioningSpec& positioning_of(const dsl::Scenario& s, const dsl::DroneSpec& d) {
  return d.positioning ? *d.positioning : s.positioning;
}

// Stage timing for bench: wall seconds since `t0`, when profiling.
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

struct Simulation::Impl {
  const dsl::Scenario& scenario;
  RunOptions options;
  std::vector<std::string> names;
  std::vector<std::unique_ptr<fw::Crazyflie>> firmware;
  std::vector<SensorSuite> sensors;
  std::vector<bool> perfect;  // per drone: perfect positioning (the true pose to the estimator)
  World world;
  Radio radio;
  Timeline timeline;
  // Ground-station controllers of `follow` (mpc, stream, onboard) and the motion-capture
  // frames they run on. The frames are the ground station's own copy (exact floats, unicast
  // form), of the same captures the drones get over the radio.
  FollowPlayer follow;
  MotionCapture ground_mocap;
  std::vector<MocapPacket> mocap_due;  // scratch
  // Motion capture as the drones get it: localization packets over the radio (the same
  // seeded frames as the ground station's copy).
  MotionCapture mocap;
  std::vector<MocapPacket> mocap_out;          // scratch
  std::vector<std::vector<int>> mocap_groups;  // radio -> its motion-capture drones
  WorkerPool pool;
  // Profiling (bench): per-partition firmware and physics seconds, and the stages.
  std::vector<double> partition_firmware_s, partition_physics_s;
  StageTiming stages;
  std::vector<ExpectationMonitor> monitors;
  std::vector<DroneObservation> observations;
  std::vector<dsl::Diagnostic> diagnostics;
  // The drones' apps (after `firmware`: destroyed before it).
  apps::FleetApps apps;
  dsl::SimTime now = 0;
  bool stopped = false;  // after_tick asked to end the run

  // Telemetry for plots, sampled every trace_every.
  dsl::SimTime trace_every;
  std::vector<DroneTrace> traces;
  std::vector<std::pair<double, double>> separation_trace;
  std::vector<Event> events;
  std::vector<DroneConsole> console;         // per drone, once one printed
  std::vector<std::string> console_pending;  // the line each drone is printing
  ClosestPairFinder closest;
  std::vector<Eigen::Vector3d> positions;  // scratch for the separation trace

  Impl(const dsl::Scenario& s, const RunOptions& o)
      : scenario(s),
        options(o),
        firmware(boot_firmware(s, place_on_radios(s.radios, radio_profiles(s)))),
        world(s.world, body_configs(s), s.seed),
        radio(s.radios.empty() ? std::vector<dsl::RadioProfile>{dsl::RadioProfile{}} : s.radios,
              radio_profiles(s), s.seed),
        timeline(s, firmware),
        follow(s, "", follow_infos(body_configs(s))),
        ground_mocap(ground_mocap_targets(s), s.seed, MocapSending::Unicast),
        mocap(mocap_targets(s, radio), s.seed),
        pool(std::max(1, std::min(o.threads, world.partition_count()))) {
    apps = apps::FleetApps(s, firmware, &diagnostics);
    for (std::size_t i = 0; i < s.drones.size(); ++i) {
      const auto& d = s.drones[i];
      names.push_back(d.name);
      const bool flow_deck = positioning_of(s, d).kind == dsl::PositioningSpec::Kind::FlowDeck;
      perfect.push_back(positioning_of(s, d).kind == dsl::PositioningSpec::Kind::Perfect);
      sensors.emplace_back(s.world, s.seed, static_cast<int>(i), flow_deck);
      for (const auto& p : d.params) {
        if (!firmware[i]->set_param(p.name, p.value)) {
          dsl::Diagnostic diag;
          diag.file = s.file;
          diag.where = p.where;
          diag.message = "the firmware has no writable param `" + p.name + "`";
          diag.help = "`crazysim firmware params` lists every param";
          diagnostics.push_back(std::move(diag));
        }
      }
    }
    for (const auto& d : timeline.unsupported()) diagnostics.push_back(d);
    for (const auto& d : follow.diagnostics()) diagnostics.push_back(d);
    follow.set_mocap_targets(ground_mocap_targets(s));
    quote_source_lines(s.file, diagnostics);
    for (const auto& e : s.expectations) monitors.emplace_back(e, s.duration, names);
    observations.resize(s.drones.size());
    for (std::size_t i = 0; i < s.drones.size(); ++i) {
      if (positioning_of(s, s.drones[i]).kind != dsl::PositioningSpec::Kind::Mocap) continue;
      const int r = radio.radio_of(static_cast<int>(i));
      if (static_cast<int>(mocap_groups.size()) <= r) mocap_groups.resize(r + 1);
      mocap_groups[r].push_back(static_cast<int>(i));
    }
    partition_firmware_s.assign(world.partition_count(), 0);
    partition_physics_s.assign(world.partition_count(), 0);

    const dsl::SimTime by_size =
        s.duration / 1000 * static_cast<dsl::SimTime>(s.drones.size()) / 250;
    trace_every = std::max<dsl::SimTime>(20000, by_size / 1000 * 1000);
    traces.resize(s.drones.size());
    for (std::size_t i = 0; i < traces.size(); ++i) traces[i].name = names[i];
    observe();
  }

  // One firmware per drone, booted with its platform (props, radio id, decks) and its
  // estimator: a drone with positioning (motion capture, perfect, flow deck) flies Kalman,
  // as labs configure it, unless its block says `estimator complementary`. The radio id
  // (the last byte of its radio address, its id in packed localization packets) is its
  // place on its radio: unique per radio (runtime/radio/radio.h, place_on_radios).
  static std::vector<std::unique_ptr<fw::Crazyflie>> boot_firmware(
      const dsl::Scenario& s, const std::vector<RadioPlace>& places) {
    std::vector<std::unique_ptr<fw::Crazyflie>> out;
    for (std::size_t i = 0; i < s.drones.size(); ++i) {
      const auto& d = s.drones[i];
      const dsl::PositioningSpec::Kind kind = positioning_of(s, d).kind;
      fw::PlatformConfig pc;
      pc.name = d.name;
      pc.radio_id = static_cast<std::uint8_t>(places[i].index_on_radio);
      pc.flow_deck = kind == dsl::PositioningSpec::Kind::FlowDeck;
      if (d.model == "cf21_legacy") pc.props = fw::Propellers::Legacy;
      if (d.model == "cf21_upgrade") pc.props = fw::Propellers::ThrustUpgrade;
      pc.estimator = boot_estimator(d);
      // Perfect positioning: the true pose straight to the estimator (run_partition).
      pc.perfect_pose_to_estimator = kind == dsl::PositioningSpec::Kind::Perfect;
      out.push_back(std::make_unique<fw::Crazyflie>(pc));
      // stabilizer.controller: 1 PID, 2 Mellinger, as a client would write it.
      if (d.controller == "mellinger") out.back()->set_param("stabilizer.controller", 2);
      if (kind == dsl::PositioningSpec::Kind::FlowDeck) {
        // A flow deck measures motion, not position: labs tell the Kalman filter where the
        // drone starts (kalman.initialX/Y/Z/Yaw, as cflib's examples do).
        out.back()->set_param("kalman.initialX", d.position_m.x);
        out.back()->set_param("kalman.initialY", d.position_m.y);
        out.back()->set_param("kalman.initialZ", d.position_m.z);
        out.back()->set_param("kalman.initialYaw", d.yaw_rad);
        out.back()->set_param("kalman.resetEstimation", 1);
      }
    }
    return out;
  }

  // `estimator complementary | kalman` is honored; `auto` is Kalman for every positioning
  // the language has (motion capture, perfect, flow deck). A drone without positioning
  // would boot fw::BootEstimator::Auto, the real firmware's deck-based choice.
  static fw::BootEstimator boot_estimator(const dsl::DroneSpec& d) {
    if (d.estimator == "complementary") return fw::BootEstimator::Complementary;
    return fw::BootEstimator::Kalman;
  }

  // Drones positioned by motion capture; a packed broadcast goes to the drones of a radio.
  static std::vector<MocapTarget> mocap_targets(const dsl::Scenario& s, const Radio& radio) {
    std::vector<MocapTarget> out;
    for (std::size_t i = 0; i < s.drones.size(); ++i) {
      const dsl::PositioningSpec& p = positioning_of(s, s.drones[i]);
      if (p.kind != dsl::PositioningSpec::Kind::Mocap) continue;
      MocapTarget t;
      t.drone = static_cast<int>(i);
      t.radio_id = static_cast<std::uint8_t>(radio.index_on_radio(t.drone));  // as the firmware's
      t.group = radio.radio_of(t.drone);
      t.spec = p;
      out.push_back(t);
    }
    return out;
  }

  static std::vector<int> radio_profiles(const dsl::Scenario& s) {
    std::vector<int> out;
    for (const auto& d : s.drones) {
      int k = 0;
      for (std::size_t j = 0; j < s.radios.size(); ++j)
        if (s.radios[j].name == d.radio) k = static_cast<int>(j);
      out.push_back(k);
    }
    return out;
  }

  // --- the stages of one tick -------------------------------------------------
  void deliver_radio() {
    radio.deliver_uplink(now, [this](int d, const fw::CrtpPacket& p) { firmware[d]->receive(p); });
    radio.deliver_downlink(now, [this](int d, const fw::CrtpPacket& p) {
      follow.receive(d, now, p);
      if (options.on_downlink) options.on_downlink(now, d, p);
    });
  }

  void run_ground_station() {
    mocap_due.clear();
    ground_mocap.take_due(now, mocap_due);
    for (const auto& m : mocap_due) follow.add_mocap(m);
    // Before the timeline: a command that ends a follow goes out after its notifySetpointsStop.
    if (options.play_timeline) follow.tick(now, radio);
    if (options.play_timeline) timeline.fire_due(now, radio, world);
    // Motion capture: frames of the state after the last step, sent after their latency.
    mocap.capture(now, world);
    mocap_out.clear();
    mocap.take_due(now, mocap_out);
    for (const MocapPacket& m : mocap_out) {
      if (m.drone >= 0)
        radio.send_uplink(now, m.drone, m.packet);
      else
        radio.send_broadcast(now, mocap_groups.at(m.group), m.packet);
    }
  }

  // The sensor sample of drone i from its state after the last step.
  fw::SensorInput sense(int i, const DroneTruth& t) {
    fw::SensorInput s;
    sensors[i].sample(static_cast<std::uint64_t>(now / kTick), t, s);
    return s;
  }

  // Firmware and physics of one partition: independent of every other partition.
  void run_partition(int p) {
    auto [begin, end] = world.partition_range(p);
    const auto t0 = options.profile_stages ? Clock::now() : Clock::time_point{};
    for (int i = begin; i < end; ++i) {
      const DroneTruth& t = world.truth(i);
      fw::Crazyflie& cf = *firmware[i];
      // Perfect positioning: the true pose goes to the estimator. Every other drone's
      // estimator sees only its sensors and the packets that reach it over the radio.
      if (perfect[i]) cf.set_true_pose(perfect_pose(t));
      cf.tick(sense(i, t));
      apps.run_tasks(i);
      world.set_motor_pwm(i, cf.motor_pwm());
    }
    if (!options.profile_stages) {
      world.step_partition(p);
      return;
    }
    const auto t1 = Clock::now();
    world.step_partition(p);
    partition_firmware_s[p] += std::chrono::duration<double>(t1 - t0).count();
    partition_physics_s[p] += since(t1);
  }

  void run_firmware_and_physics() {
    world.begin_tick(now);
    pool.run(world.partition_count(), [this](int p) { run_partition(p); });
    if (!apps.empty()) apps.check();  // a fault in app code ends the run (AppFault)
    world.end_tick();
    ground_mocap.capture(now + kTick, world);
    // Downlink packets enter the radio in drone order, after the parallel stage.
    for (std::size_t i = 0; i < firmware.size(); ++i) {
      auto& out = firmware[i]->outbox();
      for (const auto& p : out) {
        if (p.port() == static_cast<std::uint8_t>(fw::CrtpPort::Console)) console_text(i, p);
        radio.send_downlink(now, static_cast<int>(i), p);
      }
      out.clear();
    }
    for (auto& e : world.take_events())
      events.push_back({dsl::time_to_seconds(e.time), names.at(e.drone), e.kind, e.detail});
  }

  // Console packets become lines (a line ends at '\n').
  void console_text(std::size_t drone, const fw::CrtpPacket& p) {
    if (console.size() < firmware.size()) {
      console.resize(firmware.size());
      console_pending.resize(firmware.size());
      for (std::size_t i = 0; i < console.size(); ++i) console[i].drone = names.at(i);
    }
    std::string& pending = console_pending[drone];
    for (int k = 0; k < p.size; ++k) {
      const char c = static_cast<char>(p.data[static_cast<std::size_t>(k)]);
      if (c != '\n') {
        pending.push_back(c);
        continue;
      }
      // Stamped with the end of the tick that printed it: the firmware's own clock then.
      const dsl::SimTime at = now + kTick;
      if (options.on_console) options.on_console(at, static_cast<int>(drone), pending);
      DroneConsole& dc = console[drone];
      if (dc.lines.size() < kMaxConsoleLines) {
        dc.lines.push_back({dsl::time_to_seconds(at), pending});
      } else {
        ++dc.dropped;
      }
      pending.clear();
    }
  }

  void observe() {
    for (std::size_t i = 0; i < observations.size(); ++i) {
      const DroneTruth& t = world.truth(static_cast<int>(i));
      DroneObservation& o = observations[i];
      o.position_m = t.position_m;
      o.velocity_mps = t.velocity_mps;
      const double r22 = t.attitude.toRotationMatrix()(2, 2);
      o.tilt_rad = std::acos(std::clamp(r22, -1.0, 1.0));
      o.battery_v = t.battery_v;
      o.crashed = t.crashed;
      const auto pwm = firmware[i]->motor_pwm();
      o.flying = std::any_of(pwm.begin(), pwm.end(), [](std::uint16_t m) { return m > 0; });
      o.landed = t.on_ground && t.velocity_mps.norm() < 0.05;
      // The reference: the active follow's trajectory, else the setpoint of the drone's
      // high-level commander while it flies a plan (takeoff, go_to, land, spiral, an
      // onboard trajectory, and the hold after them), as its controller sees it.
      const auto ref = follow.reference(static_cast<int>(i), now);
      const fw::HighLevelCommander& hlc = firmware[i]->stack().hlc;
      o.has_reference = ref.has_value() || hlc.control_active();
      if (ref)
        o.reference_m = *ref;
      else if (hlc.control_active())
        o.reference_m = {hlc.pos.x, hlc.pos.y, hlc.pos.z};
    }
    for (auto& m : monitors) m.observe(now, observations);
    if (now % trace_every == 0) record_trace();
  }

  void record_trace() {
    const double t_s = dsl::time_to_seconds(now);
    const double nan = std::nan("");
    for (std::size_t i = 0; i < traces.size(); ++i) {
      DroneTrace& tr = traces[i];
      const DroneObservation& o = observations[i];
      tr.t_s.push_back(t_s);
      tr.x_m.push_back(o.position_m.x());
      tr.y_m.push_back(o.position_m.y());
      tr.z_m.push_back(o.position_m.z());
      tr.ref_x_m.push_back(o.has_reference ? o.reference_m.x() : nan);
      tr.ref_y_m.push_back(o.has_reference ? o.reference_m.y() : nan);
      tr.ref_z_m.push_back(o.has_reference ? o.reference_m.z() : nan);
      tr.tracking_error_m.push_back(o.has_reference ? (o.position_m - o.reference_m).norm() : nan);
    }
    if (observations.size() >= 2) {
      positions.clear();
      for (const auto& o : observations) positions.push_back(o.position_m);
      separation_trace.emplace_back(t_s, closest.find(positions).distance_m);
    }
  }

  bool step() {
    if (now >= scenario.duration || stopped) return false;
    if (options.before_tick) options.before_tick(now, radio);
    if (options.profile_stages) {
      profiled_tick();
    } else {
      deliver_radio();
      run_ground_station();
      run_firmware_and_physics();
      now += kTick;
      observe();
    }
    if (options.after_tick && !options.after_tick(now)) stopped = true;
    return now < scenario.duration && !stopped;
  }
  void profiled_tick();
};

// The same tick with each stage timed. The parallel stage's wall time is split between
// firmware and physics by their CPU time summed over the partitions.
void Simulation::Impl::profiled_tick() {
  auto t = Clock::now();
  deliver_radio();
  stages.radio_s += since(t);
  t = Clock::now();
  run_ground_station();
  stages.ground_s += since(t);
  double fw0 = 0, ph0 = 0;
  for (std::size_t p = 0; p < partition_firmware_s.size(); ++p)
    fw0 += partition_firmware_s[p], ph0 += partition_physics_s[p];
  t = Clock::now();
  run_firmware_and_physics();
  const double parallel_s = since(t);
  double fw1 = 0, ph1 = 0;
  for (std::size_t p = 0; p < partition_firmware_s.size(); ++p)
    fw1 += partition_firmware_s[p], ph1 += partition_physics_s[p];
  const double cpu = (fw1 - fw0) + (ph1 - ph0);
  const double fw_share = cpu > 0 ? (fw1 - fw0) / cpu : 0.5;
  stages.firmware_s += parallel_s * fw_share;
  stages.physics_s += parallel_s * (1 - fw_share);
  now += kTick;
  t = Clock::now();
  observe();
  stages.monitors_s += since(t);
}

Simulation::Simulation(const dsl::Scenario& scenario, const RunOptions& options)
    : impl_(std::make_unique<Impl>(scenario, options)) {}
Simulation::~Simulation() = default;

const std::vector<dsl::Diagnostic>& Simulation::diagnostics() const { return impl_->diagnostics; }
bool Simulation::ready() const {
  for (const auto& d : impl_->diagnostics)
    if (d.severity == dsl::Diagnostic::Severity::Error) return false;
  return true;
}
bool Simulation::step() { return impl_->step(); }
dsl::SimTime Simulation::now() const { return impl_->now; }
int Simulation::drone_count() const { return static_cast<int>(impl_->firmware.size()); }
const World& Simulation::world() const { return impl_->world; }
fw::Crazyflie& Simulation::firmware(int drone) { return *impl_->firmware.at(drone); }

RunResult Simulation::result() const {
  const Impl& m = *impl_;
  RunResult r;
  r.file = m.scenario.file;
  r.title = m.scenario.title;
  r.variant = m.scenario.variant;
  r.seed = m.scenario.seed;
  r.drones = static_cast<int>(m.firmware.size());
  r.sim_time_s = dsl::time_to_seconds(m.now);
  r.diagnostics = m.diagnostics;
  r.events = m.events;
  for (const auto& c : m.console)
    if (!c.lines.empty()) r.console.push_back(c);
  r.traces = m.traces;
  r.separation_trace = m.separation_trace;
  r.timing.stages = m.stages;
  r.verdict = Verdict::Pass;
  for (const auto& mon : m.monitors) {
    r.expectations.push_back(mon.result());
    // A statistical expectation is judged over the seeds of its sweep, not per run.
    const ExpectationResult& e = r.expectations.back();
    if (e.verdict == Verdict::Fail && !e.seed_share) r.verdict = Verdict::Fail;
  }
  for (const auto& d : m.diagnostics)
    if (d.severity == dsl::Diagnostic::Severity::Error) r.verdict = Verdict::Error;
  for (std::size_t i = 0; i < m.firmware.size(); ++i) {
    const int d = static_cast<int>(i);
    auto stats = [](const LinkCounters& c) {
      LinkStats s;
      s.sent = c.sent;
      s.delivered = c.delivered;
      s.retried = c.retried;
      s.lost = c.lost;
      s.latency_histogram_ms = c.latency_histogram_ms;
      return s;
    };
    RadioStats s;
    s.drone = m.names[i];
    s.radio = m.radio.radio_of(d);
    s.uplink = stats(m.radio.uplink_counters(d));
    s.downlink = stats(m.radio.downlink_counters(d));
    r.radio.push_back(std::move(s));
  }
  return r;
}

RunResult run_scenario(const dsl::Scenario& scenario, const RunOptions& options) {
  const auto start = Clock::now();
  Simulation sim(scenario, options);
  bool timed_out = false;
  if (sim.ready()) {
    while (sim.step()) {
      if (sim.now() % 100000 != 0) continue;  // every 100 ms of simulated time
      if (options.progress)
        options.progress(dsl::time_to_seconds(sim.now()), dsl::time_to_seconds(scenario.duration));
      if (options.timeout_s > 0 &&
          std::chrono::duration<double>(Clock::now() - start).count() > options.timeout_s) {
        timed_out = true;
        break;
      }
    }
  }
  RunResult r = sim.result();
  if (timed_out) {
    dsl::Diagnostic d;
    d.file = scenario.file;
    d.message = "the run exceeded its wall-time limit of " + std::to_string(options.timeout_s) +
                " s at " + std::to_string(r.sim_time_s) + " s of simulated time";
    r.diagnostics.push_back(std::move(d));
    r.verdict = Verdict::Error;
  }
  r.timing.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  r.timing.rtf = r.timing.wall_s > 0 ? r.sim_time_s / r.timing.wall_s : 0;
  return r;
}

}  // namespace crazysim::rt
