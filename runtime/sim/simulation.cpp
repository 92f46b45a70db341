#include "runtime/sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "dsl/names.h"
#include "firmware/crazyflie.h"
#include "firmware/registry.h"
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
#include "runtime/sim/drone_state.h"
#include "runtime/sim/fleet_setup.h"
#include "runtime/sim/source_quotes.h"
#include "runtime/sim/stage_timer.h"
#include "runtime/sim/worker_pool.h"
#include "runtime/world/world.h"

namespace crazysim::rt {
namespace {

// The firmware variables a run samples: RunOptions::observe_variables when given, else
// what the scenario's expectations read.
ObservedVariables variables_to_observe(const dsl::Scenario& s, const RunOptions& o) {
  if (!o.observe_variables.empty()) return o.observe_variables;
  return observed_variables(s.expectations);
}

}  // namespace

struct Simulation::Impl {
  // Shared (or, from run_scenario, borrowed for the call): every member below that keeps a
  // reference into the scenario (monitors, timeline, follow) points into this one.
  std::shared_ptr<const dsl::Scenario> held;
  const dsl::Scenario& scenario;
  RunOptions options;
  FleetSetup setup;  // first: the members below are built from it
  std::vector<std::string> names;
  std::vector<dsl::Diagnostic> diagnostics;
  std::vector<std::unique_ptr<fw::Drone>> firmware;
  std::vector<char> stop_reported;  // per drone: its firmware's stop is an event already
  // Per drone: its flight software is gone (an app fault under contain_app_faults): not
  // ticked, deaf to the radio, silent; its motors are off for good.
  std::vector<char> dead;
  std::vector<dsl::Diagnostic> app_faults;  // those app faults, at their `app` lines
  // The drones' apps (after `firmware`: destroyed before it; before `timeline`: a timed
  // `set` of an app's PARAM_ADD param is encoded against the TOC the app completes).
  apps::FleetApps apps;
  std::vector<SensorSuite> sensors;
  std::vector<bool> perfect;  // per drone: perfect positioning (the true pose to the estimator)
  World world;
  Radio radio;
  Timeline timeline;
  std::vector<DueFault> faults;  // scratch: the timeline's physics faults due this tick
  // Ground-station controllers of `follow` (mpc, stream, onboard) and the motion-capture
  // frames they run on. The frames are the ground station's own copy (exact floats, unicast
  // form), of the same captures the drones get over the radio (the same seeded noise).
  FollowPlayer follow;
  MotionCapture ground_mocap;
  std::vector<MocapPacket> mocap_due;  // scratch
  // Motion capture as the drones get it: localization packets over the radio.
  MotionCapture mocap;
  std::vector<MocapPacket> mocap_out;          // scratch
  std::vector<std::vector<int>> mocap_groups;  // radio -> its motion-capture drones
  WorkerPool pool;
  // Profiling (bench): per-partition firmware and physics seconds, and the stages.
  std::vector<double> partition_firmware_s, partition_physics_s;
  StageTiming stages;
  std::vector<ExpectationMonitor> monitors;
  std::vector<DroneObservation> observations;
  std::vector<char> was_on_ground;  // per drone, at the last observation (touchdowns)
  std::vector<double> last_vz_mps;  // per drone, at the last observation
  std::vector<char> rose;           // per drone: above kTouchdownRise_m since its touchdown
  static constexpr double kTouchdownRise_m = 0.05;
  std::vector<DroneStateMachine> flight_states;  // per drone: idle, flying, landed, crashed...
  // The firmware variables sampled into DroneObservation::values, each resolved once per
  // drone at start: variable_handles[drone * observed.size() + k].
  ObservedVariables observed;
  // Whether an expectation reads `clearance` (else it is not computed: +inf).
  bool observe_clearance = false;
  std::vector<fw::Drone::VariableHandle> variable_handles;
  // Per drone: what observe() reads of its firmware, sampled right after its tick in the
  // parallel stage, while the drone's flight stack is still in the cache.
  std::vector<fw::Drone::Observables> firmware_seen;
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

  Impl(std::shared_ptr<const dsl::Scenario> shared, const RunOptions& o)
      : held(std::move(shared)),
        scenario(*held),
        options(o),
        setup(scenario),
        firmware(boot_firmware(scenario, setup, diagnostics)),
        apps(scenario, firmware, &diagnostics),
        world(scenario.world, setup.bodies, scenario.seed),
        radio(setup.radios, setup.radio_profile, scenario.seed),
        timeline(scenario, firmware, [this](int i) { return apps.failed_to_load(i); }),
        follow(scenario, "", setup.follow_info),
        ground_mocap(setup.ground_mocap, scenario.seed, MocapSending::Unicast),
        mocap(radio_mocap_targets(scenario, radio), scenario.seed),
        mocap_groups(rt::mocap_groups(scenario, radio)),
        pool(std::max(1, std::min(o.threads, world.partition_count()))) {
    const dsl::Scenario& s = scenario;
    stop_reported.assign(firmware.size(), 0);
    dead.assign(firmware.size(), 0);
    write_block_params(
        s, firmware, [this](int i) { return apps.failed_to_load(i); }, diagnostics);
    for (std::size_t i = 0; i < s.drones.size(); ++i) {
      const auto& d = s.drones[i];
      names.push_back(d.name);
      const dsl::PositioningSpec::Kind kind = positioning_of(s, d).kind;
      perfect.push_back(kind == dsl::PositioningSpec::Kind::Perfect);
      sensors.emplace_back(s.world, s.seed, static_cast<int>(i), sensor_decks(s, d));
    }
    for (const auto& d : timeline.unsupported()) diagnostics.push_back(d);
    for (const auto& d : follow.diagnostics()) diagnostics.push_back(d);
    follow.set_mocap_targets(setup.ground_mocap);
    observed = variables_to_observe(s, o);
    observe_clearance = reads_signal(s.expectations, dsl::SignalKind::Clearance);
    for (const auto& e : s.expectations) {
      monitors.emplace_back(e, s.duration, names, observed);
      if (monitors.back().problem().empty()) continue;
      dsl::Diagnostic diag;
      diag.file = s.file;
      diag.where = e.where;
      diag.message = monitors.back().problem();
      diagnostics.push_back(std::move(diag));
    }
    quote_source_lines(s.file, diagnostics);
    observations.resize(s.drones.size());
    for (int i = 0; i < static_cast<int>(s.drones.size()); ++i) {
      flight_states.emplace_back(world.truth(i).on_ground);
      was_on_ground.push_back(world.truth(i).on_ground);
      last_vz_mps.push_back(0);
      rose.push_back(0);
    }
    partition_firmware_s.assign(world.partition_count(), 0);
    partition_physics_s.assign(world.partition_count(), 0);

    const dsl::SimTime by_size =
        s.duration / 1000 * static_cast<dsl::SimTime>(s.drones.size()) / 250;
    trace_every = std::max<dsl::SimTime>(20000, by_size / 1000 * 1000);
    traces.resize(s.drones.size());
    for (std::size_t i = 0; i < traces.size(); ++i) traces[i].name = names[i];
    // After the apps loaded: their PARAM_ADD and LOG_ADD names are the drone's too.
    for (std::size_t i = 0; i < firmware.size() && !observed.empty(); ++i) {
      for (const ObservedVariable& v : observed)
        variable_handles.push_back(firmware[i]->find_variable(v.name, v.param));
      observations[i].values.assign(observed.size(), DroneObservation::kNoValue);
    }
    report_unknown_variables();
    firmware_seen.resize(firmware.size());
    for (std::size_t i = 0; i < firmware.size(); ++i) sample_firmware(i);
    apply_due_faults();
    observe();
  }

  // A log(...) or param(...) that no drone's firmware has is an error at its expectation.
  void report_unknown_variables() {
    if (observed.empty() || firmware.empty()) return;
    std::vector<bool> known(observed.size(), false);
    for (std::size_t i = 0; i < firmware.size(); ++i)
      for (std::size_t k = 0; k < observed.size(); ++k)
        if (variable_handles[i * observed.size() + k].ptr) known[k] = true;
    std::function<void(const dsl::Formula&)> visit = [&](const dsl::Formula& f) {
      using K = dsl::SignalKind;
      const bool atom = f.kind == dsl::Formula::Kind::Compare || f.kind == dsl::Formula::Kind::Bool;
      if (atom && (f.signal.kind == K::Log || f.signal.kind == K::Param)) {
        const bool param = f.signal.kind == K::Param;
        const ObservedVariable v{f.signal.name, param};
        const auto at = std::find(observed.begin(), observed.end(), v);
        if (at != observed.end() && !known[static_cast<std::size_t>(at - observed.begin())]) {
          std::vector<std::string> names;
          const auto& reg = firmware[0]->registry();
          if (param)
            for (const auto& e : reg.params()) names.push_back(e.group + "." + e.name);
          else
            for (const auto& e : reg.logs()) names.push_back(e.group + "." + e.name);
          const std::string near = dsl::closest_name(v.name, names);
          dsl::Diagnostic d;
          d.file = scenario.file;
          d.where = f.where;
          d.message = "`" + v.name + "` is not a firmware " + (param ? "param" : "log variable") +
                      " of any drone here";
          d.help = near.empty() ? std::string("`crazysim firmware ") + (param ? "params" : "logs") +
                                      "` lists them all"
                                : "the closest is `" + near + "`";
          diagnostics.push_back(std::move(d));
          known[static_cast<std::size_t>(at - observed.begin())] = true;  // once
        }
      }
      for (const auto& c : f.children)
        if (c) visit(*c);
      if (f.anchor) visit(*f.anchor);
    };
    for (const auto& e : scenario.expectations)
      if (e.formula) visit(*e.formula);
    quote_source_lines(scenario.file, diagnostics);
  }

  // --- one tick: the pipeline, written once ----------------------------------
  // Each stage is timed when profiling (bench); the parallel stage's wall time is split
  // between firmware and physics by their CPU time summed over the partitions.
  void tick() {
    const bool profile = options.profile_stages;
    {
      StageTimer t(profile, stages.radio_s);
      deliver_radio();
    }
    {
      StageTimer t(profile, stages.ground_s);
      run_ground_station();
    }
    {
      const double fw0 = profile ? sum(partition_firmware_s) : 0;
      const double ph0 = profile ? sum(partition_physics_s) : 0;
      double parallel_s = 0;
      {
        StageTimer t(profile, parallel_s);
        run_firmware_and_physics();
      }
      if (profile) {
        const double fw = sum(partition_firmware_s) - fw0, ph = sum(partition_physics_s) - ph0;
        const double fw_share = fw + ph > 0 ? fw / (fw + ph) : 0.5;
        stages.firmware_s += parallel_s * fw_share;
        stages.physics_s += parallel_s * (1 - fw_share);
      }
    }
    now += World::kStep;
    apply_due_faults();  // before the observation of `now`: a kill at t is a crash at t
    {
      StageTimer t(profile, stages.monitors_s);
      observe();
    }
  }

  static double sum(const std::vector<double>& v) {
    double total = 0;
    for (double x : v) total += x;
    return total;
  }

  void deliver_radio() {
    radio.deliver_uplink(now, [this](int d, const fw::CrtpPacket& p) {
      if (dead[d]) return;
      // The nRF measures the signal strength of each packet it receives (radio.rssi).
      firmware[d]->set_link_rssi(link_rssi_minus_dbm(world.truth(d).position_m.norm()));
      firmware[d]->receive(p);
    });
    radio.deliver_downlink(now, [this](int d, const fw::CrtpPacket& p) {
      follow.receive(d, now, p);
      if (options.on_downlink) options.on_downlink(now, d, p);
    });
  }

  // Motion capture of the state after the last step (time `now`), both copies in one
  // place: the drones' (packets over the radio, from t = 0) and the ground station's
  // (for its own controllers; its first frame is the one after the first step).
  void capture_motion() {
    mocap.capture(now, world);
    if (now > 0) ground_mocap.capture(now, world);
  }

  void run_ground_station() {
    capture_motion();
    mocap_due.clear();
    ground_mocap.take_due(now, mocap_due);
    for (const auto& m : mocap_due) follow.add_mocap(m);
    // Before the timeline: a command that ends a follow goes out after its notifySetpointsStop.
    if (options.play_timeline) follow.tick(now, radio);
    if (options.play_timeline) timeline.fire_due(now, radio);
    // Motion-capture frames whose latency has passed go out over the radio.
    mocap_out.clear();
    mocap.take_due(now, mocap_out);
    for (const MocapPacket& m : mocap_out) {
      if (m.drone >= 0)
        radio.send_uplink(now, m.drone, m.packet);
      else
        radio.send_broadcast(now, mocap_groups.at(m.group), m.packet);
    }
  }

  // The one place where the plan changes the physics: the faults due by `now`, applied to
  // the state at `now` before it is observed. The next step is the first to fly with them,
  // as when they were applied at the start of the tick; only what is observed at `now`
  // changes (a kill at 4 s is crashed at 4 s, its event at 4 s).
  void apply_due_faults() {
    if (!options.play_timeline) return;
    timeline.take_due_faults(now, faults);
    if (faults.empty()) return;
    bool killed = false;
    for (const DueFault& f : faults) {
      switch (f.fault.kind) {
        case dsl::Fault::Kind::Motor:
          world.set_motor_share(f.drone, f.fault.motor - 1, f.fault.thrust_share);
          break;
        case dsl::Fault::Kind::Battery:
          world.set_battery_override(f.drone, f.fault.voltage_v);
          break;
        case dsl::Fault::Kind::Kill:
          world.kill(f.drone, now);
          killed = true;
          break;
        case dsl::Fault::Kind::RadioOutage:  // acted on by the timeline, on the radio
          break;
      }
    }
    faults.clear();
    // The kill events, now: a kill at the scenario's last instant has no next tick.
    if (killed) take_world_events();
  }

  void take_world_events() {
    for (auto& e : world.take_events())
      events.push_back({dsl::time_to_seconds(e.time), names.at(e.drone), e.kind, e.detail});
  }

  // The sensor sample of drone i from its state after the last step.
  fw::SensorInput sense(int i, const DroneTruth& t) {
    fw::SensorInput s;
    sensors[i].sample(static_cast<std::uint64_t>(now / World::kStep), t, s);
    return s;
  }

  // What the observation of drone i needs of its firmware, after its tick: nothing else
  // touches the firmware before observe() runs.
  void sample_firmware(std::size_t i) {
    const fw::Drone& cf = *firmware[i];
    firmware_seen[i] = cf.observables();
    const std::size_t n = observed.size();
    for (std::size_t k = 0; k < n; ++k)
      observations[i].values[k] = cf.read_variable(variable_handles[i * n + k]);
  }

  // Firmware and physics of one partition: independent of every other partition.
  void run_partition(int p) {
    auto [begin, end] = world.partition_range(p);
    const auto t0 = options.profile_stages ? StageClock::now() : StageClock::time_point{};
    for (int i = begin; i < end; ++i) {
      const DroneTruth& t = world.truth(i);
      fw::Drone& cf = *firmware[i];
      // Perfect positioning: the true pose goes to the estimator. Every other drone's
      // estimator sees only its sensors and the packets that reach it over the radio.
      if (dead[i]) {
        world.set_motor_pwm(i, {0, 0, 0, 0});
        continue;  // its last observables stay as they were
      }
      if (perfect[i]) cf.set_true_pose(perfect_pose(t));
      cf.tick(sense(i, t));
      apps.run_tasks(i);
      sample_firmware(static_cast<std::size_t>(i));
      world.set_motor_pwm(i, cf.motor_pwm());
    }
    if (!options.profile_stages) {
      world.step_partition(p);
      return;
    }
    const auto t1 = StageClock::now();
    world.step_partition(p);
    partition_firmware_s[p] += std::chrono::duration<double>(t1 - t0).count();
    partition_physics_s[p] += seconds_since(t1);
  }

  void run_firmware_and_physics() {
    world.begin_tick(now);
    pool.run(world.partition_count(), [this](int p) { run_partition(p); });
    // A fault in app code ends the run (AppFault); an app that exited or could not
    // allocate stops its drone's motors for good, as the real firmware would stop. Under
    // contain_app_faults (serve) a fault ends its drone instead: the firmware is gone with
    // the app, the link is silent, and the run (every other drone) goes on; the fault is
    // the run's error at its end.
    if (!apps.empty()) {
      for (const auto& stop : apps.check(options.contain_app_faults)) {
        events.push_back({dsl::time_to_seconds(now), names.at(stop.drone), stop.kind, stop.detail});
        world.kill(stop.drone, now, false);
        if (!stop.fault) continue;
        dead[stop.drone] = 1;
        firmware[stop.drone]->outbox().clear();
        dsl::Diagnostic d;
        d.file = stop.app.file;
        d.where = stop.app.where;
        d.message = "app fault: " + stop.detail;
        app_faults.push_back(std::move(d));
        quote_source_lines(stop.app.file, app_faults);
      }
    }
    // A drone's firmware that stopped itself (a checkout's failed ASSERT, hard fault...) is a
    // flight event; its motors are off, the physics decides what follows.
    for (std::size_t i = 0; i < firmware.size(); ++i) {
      if (stop_reported[i] || !firmware[i]->stopped()) continue;
      stop_reported[i] = 1;
      events.push_back({dsl::time_to_seconds(now), names.at(i), firmware[i]->stop_kind(),
                        firmware[i]->stop_detail()});
    }
    world.end_tick();
    // Downlink packets enter the radio in drone order, after the parallel stage.
    for (std::size_t i = 0; i < firmware.size(); ++i) {
      auto& out = firmware[i]->outbox();
      for (const auto& p : out) {
        if (p.port() == static_cast<std::uint8_t>(fw::CrtpPort::Console)) console_text(i, p);
        radio.send_downlink(now, static_cast<int>(i), p);
      }
      out.clear();
    }
    take_world_events();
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
      const dsl::SimTime at = now + World::kStep;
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
    constexpr double kPi = 3.14159265358979323846;
    const double tick_s = dsl::time_to_seconds(World::kStep);
    for (std::size_t i = 0; i < observations.size(); ++i) {
      const int d = static_cast<int>(i);
      const DroneTruth& t = world.truth(d);
      DroneObservation& o = observations[i];
      // o.velocity_mps still holds the velocity of the observation before (one tick ago).
      if (now > 0) o.acceleration_mps2 = (t.velocity_mps - o.velocity_mps) / tick_s;
      o.position_m = t.position_m;
      o.velocity_mps = t.velocity_mps;
      // The three entries of the rotation matrix needed, as Eigen's toRotationMatrix
      // computes them (the same bits), without the other six.
      const Eigen::Quaterniond& q = t.attitude;
      const double tx = 2 * q.x(), ty = 2 * q.y(), tz = 2 * q.z();
      const double r22 = 1 - (tx * q.x() + ty * q.y());
      const double r00 = 1 - (ty * q.y() + tz * q.z());
      const double r10 = ty * q.x() + tz * q.w();
      o.tilt_rad = std::acos(std::clamp(r22, -1.0, 1.0));
      const double yaw = std::atan2(r10, r00);
      o.yaw_rad = yaw <= -kPi ? kPi : yaw;  // (-pi, pi]
      o.battery_v = t.battery_v;
      if (observe_clearance) o.clearance_m = world.geometry().clearance_m(t.position_m);
      const fw::Drone::Observables& fo = firmware_seen[i];
      o.estimate_m = {fo.estimate_m[0], fo.estimate_m[1], fo.estimate_m[2]};
      const LinkStats& up = radio.uplink_counters(d);
      o.uplink_latency_s = up.last_latency_us < 0 ? DroneObservation::kNoValue
                                                  : static_cast<double>(up.last_latency_us) * 1e-6;
      o.uplink_loss = up.sent > 0 ? static_cast<double>(up.lost) / static_cast<double>(up.sent) : 0;
      // One state per drone (runtime/sim/drone_state.h, docs/drone-states.md): exactly one
      // of landed, flying and crashed holds.
      DroneFacts f;
      f.on_ground = t.on_ground;
      f.tilt_rad = o.tilt_rad;
      f.speed_mps = t.velocity_mps.norm();
      f.motors_running = !t.crashed && fo.motors_running;
      f.world_crash = t.crashed ? t.crash_cause : CrashCause::None;
      f.firmware_tumbled = fo.tumbled;
      DroneStateMachine& sm = flight_states[i];
      const bool crashed_now = sm.update(f);
      // Touchdown: the first tick on the floor after a flight above 5 cm (a landing, a fall
      // after a kill, a crash; the bounces after it are not touchdowns of their own); its
      // speed is the descent speed just before the contact took it.
      if (!t.on_ground && t.position_m.z() > kTouchdownRise_m) rose[i] = 1;
      if (t.on_ground && !was_on_ground[i] && rose[i]) {
        o.touchdown_speed_mps = std::max(-last_vz_mps[i], -t.velocity_mps.z());
        rose[i] = 0;
      }
      was_on_ground[i] = t.on_ground;
      last_vz_mps[i] = t.velocity_mps.z();
      if (crashed_now && sm.cause() == CrashCause::Tumbled)
        events.push_back({dsl::time_to_seconds(now), names[i], "tumble",
                          f.firmware_tumbled ? "the supervisor detected a tumble; motors stopped"
                                             : "lying on its side or back"});
      o.crashed = sm.crashed();
      o.flying = sm.flying();
      o.landed = sm.landed();
      // The reference: the active follow's trajectory, else the setpoint of the drone's
      // high-level commander while it flies a plan, as its controller sees it.
      const auto ref = follow.reference(static_cast<int>(i), now);
      o.has_reference = ref.has_value() || fo.plan_active;
      if (ref)
        o.reference_m = *ref;
      else if (fo.plan_active)
        o.reference_m = {fo.plan_position_m[0], fo.plan_position_m[1], fo.plan_position_m[2]};
    }
    for (auto& m : monitors) m.observe(now, observations);
    if (options.on_observe) options.on_observe(now, observations);
    if (options.record_traces && now % trace_every == 0) record_trace();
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
    tick();
    if (options.after_tick && !options.after_tick(now)) stopped = true;
    return now < scenario.duration && !stopped;
  }
};

Simulation::Simulation(std::shared_ptr<const dsl::Scenario> scenario, const RunOptions& options) {
  if (!scenario) throw std::invalid_argument("Simulation: no scenario");
  impl_ = std::make_unique<Impl>(std::move(scenario), options);
}
Simulation::Simulation(const dsl::Scenario& scenario, const RunOptions& options)
    : Simulation(std::make_shared<const dsl::Scenario>(scenario), options) {}
Simulation::Simulation(dsl::Scenario&& scenario, const RunOptions& options)
    : Simulation(std::make_shared<const dsl::Scenario>(std::move(scenario)), options) {}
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
fw::Crazyflie& Simulation::firmware(int drone) {
  auto* cf = dynamic_cast<fw::Crazyflie*>(impl_->firmware.at(drone).get());
  if (cf == nullptr)
    throw std::logic_error(impl_->names.at(drone) + " flies a checkout, not the re-implementation");
  return *cf;
}

fw::Drone& Simulation::drone(int drone) { return *impl_->firmware.at(drone); }

RunResult Simulation::result() const {
  const Impl& sim = *impl_;
  RunResult r;
  r.file = sim.scenario.file;
  r.title = sim.scenario.title;
  r.obstacles = sim.scenario.world.obstacles;
  r.room = sim.scenario.world.room;
  r.variant = sim.scenario.variant;
  r.seed = sim.scenario.seed;
  r.drones = static_cast<int>(sim.firmware.size());
  r.sim_time_s = dsl::time_to_seconds(sim.now);
  r.diagnostics = sim.diagnostics;
  for (const auto& d : sim.app_faults) r.diagnostics.push_back(d);
  r.events = sim.events;
  for (const auto& c : sim.console)
    if (!c.lines.empty()) r.console.push_back(c);
  r.traces = sim.traces;
  r.separation_trace = sim.separation_trace;
  r.timing.stages = sim.stages;
  r.verdict = Verdict::Pass;
  bool judged = false;
  for (const auto& mon : sim.monitors) {
    r.expectations.push_back(mon.result());
    // A statistical expectation is judged over the seeds of its sweep, not per run.
    const ExpectationResult& e = r.expectations.back();
    if (e.verdict == Verdict::Fail && !e.seed_share) r.verdict = Verdict::Fail;
    judged = judged || !e.vacuous;
  }
  // Nothing judged is not a pass (docs/verification.md): no expectation, or all vacuous.
  if (r.verdict == Verdict::Pass && !judged) r.verdict = Verdict::Empty;
  for (const auto& d : r.diagnostics)
    if (d.severity == dsl::Diagnostic::Severity::Error) r.verdict = Verdict::Error;
  if (r.verdict == Verdict::Error)
    for (auto& e : r.expectations) withdraw_verdict(e, "not judged: the run had errors");
  for (std::size_t i = 0; i < sim.firmware.size(); ++i) {
    const int d = static_cast<int>(i);
    RadioStats s;
    s.drone = sim.names[i];
    s.radio = sim.radio.radio_of(d);
    s.uplink = sim.radio.uplink_counters(d);
    s.downlink = sim.radio.downlink_counters(d);
    r.radio.push_back(std::move(s));
  }
  return r;
}

RunResult run_scenario(const dsl::Scenario& scenario, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Borrowed, not copied: the call outlives the simulation.
  Simulation sim(
      std::shared_ptr<const dsl::Scenario>(std::shared_ptr<const dsl::Scenario>(), &scenario),
      options);
  bool timed_out = false;
  if (sim.ready()) {
    while (sim.step()) {
      if (sim.now() % 100000 != 0) continue;  // every 100 ms of simulated time
      if (options.progress)
        options.progress(dsl::time_to_seconds(sim.now()), dsl::time_to_seconds(scenario.duration));
      if (options.cancel && options.cancel->load()) break;
      if (options.timeout_s > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              options.timeout_s) {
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
    for (auto& e : r.expectations) withdraw_verdict(e, "not judged: the run did not finish");
  }
  r.timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.timing.rtf = r.timing.wall_s > 0 ? r.sim_time_s / r.timing.wall_s : 0;
  return r;
}

}  // namespace crazysim::rt
