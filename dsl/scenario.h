// The scenario model: plain data that says who flies, over what radio, doing what,
// and what must stay true. The language (dsl/frontend.h) builds it; C++ users can
// build one in code. Knows nothing of physics. SI units everywhere (suffixes say which).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace crazysim::dsl {

// Simulated time: an integer count of microseconds, never a float sum.
using SimTime = std::int64_t;  // us
constexpr SimTime kUsPerSecond = 1000000;
inline SimTime seconds_to_time(double s) {
  return static_cast<SimTime>(s * 1e6 + (s >= 0 ? 0.5 : -0.5));
}
inline double time_to_seconds(SimTime t) { return static_cast<double>(t) * 1e-6; }

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// Where a construct was written: 1-based line and columns, end_col exclusive.
struct SourceRange {
  int line = 0;
  int col = 0;
  int end_col = 0;
};

// Indices into Scenario::drones.
using DroneSet = std::vector<int>;

// ---------------------------------------------------------------------------
// World
struct Box {
  Vec3 min_m, max_m;
};

// A vertical solid cylinder standing on `base_m` (the centre of its bottom face).
struct Cylinder {
  Vec3 base_m;
  double radius_m = 0;
  double height_m = 0;
};

// An obstacle: static solid geometry that drones strike, range sensors see and `clearance`
// measures. Numbered in the order written ("obstacle 1", ...).
struct Obstacle {
  enum class Shape { Box, Cylinder } shape = Shape::Box;
  Box box;            // Box
  Cylinder cylinder;  // Cylinder
  SourceRange where;
  static Obstacle of(const Box& b) {
    Obstacle o;
    o.box = b;
    return o;
  }
  static Obstacle of(const Cylinder& c) {
    Obstacle o;
    o.shape = Shape::Cylinder;
    o.cylinder = c;
    return o;
  }
};

struct WorldSpec {
  double gravity_mps2 = 9.81;
  Vec3 wind_mps;        // steady wind, world frame (velocity of the air)
  double gust_mps = 0;  // gust intensity (std dev of the gust speed)
  bool ground = true;   // a floor at z = 0
  std::vector<Obstacle> obstacles;
  // The room: its four walls and ceiling around the interior `room` (min z 0: its floor is
  // the ground); unset, no walls.
  std::optional<Box> room;
  SourceRange room_where;
  bool sensor_noise = true;  // IMU/baro noise, bias and scale errors
};

// ---------------------------------------------------------------------------
// Radio between the ground station and the drones
struct LatencyModel {
  enum class Kind { Constant, Uniform, Normal, Histogram } kind = Kind::Constant;
  double a_s = 0;  // constant: value; uniform: low; normal: mean
  double b_s = 0;  // uniform: high; normal: std dev (clamped at zero)
  // A recorded histogram: entry (latency s, weight) is the bin [latency, latency + bin);
  // a draw picks a bin by weight, then a latency uniformly inside it (0 = exact values).
  std::vector<std::pair<double, double>> histogram;
  double histogram_bin_s = 0;
};

struct Outage {
  SimTime from = 0, to = 0;
};

struct RadioProfile {
  std::string name;  // "" is the default profile
  LatencyModel uplink, downlink;
  double loss = 0;   // probability per attempt, 0..1
  int retries = 10;  // unicast retries before the packet is dropped
  double retry_interval_s = 0.5e-3;
  double bandwidth_pps = 0;  // packets per second one radio moves; 0 = no contention
  int drones_per_radio = 0;  // how many drones share one radio; 0 = all of its users
  std::vector<Outage> outages;
  SourceRange where;
};

// ---------------------------------------------------------------------------
// Positioning
struct PositioningSpec {
  // None: no positioning deck or system (the firmware then boots its automatic estimator
  // choice, complementary without a deck).
  enum class Kind { Mocap, Perfect, FlowDeck, None } kind = Kind::Mocap;
  double rate_hz = 100;     // mocap frame rate
  double noise_m = 0.5e-3;  // std dev per axis
  double latency_s = 4e-3;  // capture to send
  bool send_pose = true;    // EXT_POSE (with attitude) rather than EXT_POSITION
};

// ---------------------------------------------------------------------------
// Drones
struct ParamSetting {
  std::string name;  // real firmware name, "group.name"
  double value = 0;  // in the firmware's own units
  SourceRange where;
  // `stored "pm.lowVoltage" = 3.3`: the value is in the drone's persistent storage (its
  // EEPROM) before the flight, as if a client had set and stored it; only for persistent
  // params.
  bool stored = false;
};

// The closed sets a drone block chooses from; the word the language uses for each value
// is in the tables below (name_of, *_names()), in the order messages list them.
enum class DroneModel { Cf21, Cf21Legacy, Cf21Upgrade };  // cf21 | cf21_legacy | cf21_upgrade
// pid | mellinger | indi | brescianini | lee: stabilizer.controller 1..5, in that order.
enum class ControllerKind { Pid, Mellinger, Indi, Brescianini, Lee };
// auto | complementary | kalman | ukf (stabilizer.estimator 0, 1, 2, 3 at boot).
enum class EstimatorKind { Auto, Complementary, Kalman, Ukf };

template <typename E>
using NameTable = std::vector<std::pair<E, const char*>>;
const NameTable<DroneModel>& drone_model_names();
const NameTable<ControllerKind>& controller_names();
const NameTable<EstimatorKind>& estimator_names();

// Decks beside the positioning one (the flow deck is `positioning flowdeck`): the
// Multi-ranger (five VL53L1x: front, back, left, right, up; on top) and the Z-ranger v2 (one
// VL53L1x looking down; under the drone, where the flow deck goes too).
enum class DeckKind { Multiranger, Zranger };  // deck multiranger | zranger
const NameTable<DeckKind>& deck_names();
const char* name_of(DeckKind d);
struct DeckSpec {
  DeckKind kind = DeckKind::Multiranger;
  SourceRange where;
};
// The language's word for a value ("cf21_upgrade"); "?" for a value outside the table.
const char* name_of(DroneModel m);
const char* name_of(ControllerKind c);
const char* name_of(EstimatorKind e);

// `app "apps/my_controller"`: a Crazyflie app folder (C sources, app-config) the drone
// runs (runtime/apps).
struct AppSpec {
  std::string path;     // resolved: absolute, or relative to the working directory
  std::string written;  // as the scenario wrote it
  std::string file;     // the scenario (or imported) file of the `app` line
  SourceRange where;
};

// `firmware "path/to/crazyflie-firmware"`: the drone flies this crazyflie-firmware checkout,
// built and booted per drone (runtime/fwbuild, runtime/fwloop), instead of crazysim's
// re-implementation of the flight stack.
struct FirmwareSpec {
  std::string path;     // resolved: absolute, or relative to the working directory
  std::string written;  // as the scenario wrote it
  std::string file;     // the scenario (or imported) file of the `firmware` line
  SourceRange where;
};

// The Kconfig choices of a checkout drone's build: `config "bolt_defconfig"` (a file of the
// checkout's configs/, or a path; default cf2_defconfig) and `set CONFIG_X = y` lines
// (applied after it, in order).
struct FirmwareConfig {
  std::string config;  // "" = cf2_defconfig
  SourceRange config_where;
  std::vector<std::string> set;  // "CONFIG_X=y", as the build's --set takes them
  std::vector<SourceRange> set_where;
  std::string file;  // the file of the first of these lines
  bool empty() const { return config.empty() && set.empty(); }
};

struct DroneSpec {
  std::string name;    // "cf1"
  Vec3 position_m;     // initial position
  double yaw_rad = 0;  // initial yaw
  DroneModel model = DroneModel::Cf21;
  std::optional<double> mass_kg;  // override for decks and markers
  // `battery { capacity 250 mAh; charge 60 % }`: the cell's capacity (coulombs; 250 mAh is
  // 900 C) and its state of charge at the start (0..1); unset: a full 250 mAh cell.
  std::optional<double> battery_capacity_C;
  std::optional<double> battery_charge;
  ControllerKind controller = ControllerKind::Pid;
  EstimatorKind estimator = EstimatorKind::Auto;
  std::string radio;                           // radio profile name ("" = default)
  std::optional<PositioningSpec> positioning;  // per-drone override
  std::vector<DeckSpec> decks;                 // each kind at most once
  bool has_deck(DeckKind k) const {
    for (const DeckSpec& d : decks)
      if (d.kind == k) return true;
    return false;
  }
  std::vector<ParamSetting> params;
  std::optional<AppSpec> app;
  std::optional<FirmwareSpec> firmware;
  FirmwareConfig firmware_config;
  SourceRange where;
};

struct FleetSpec {
  std::string name;  // "cf": members are cf1..cfN
  DroneSet members;
  SourceRange where;
};

// ---------------------------------------------------------------------------
// Trajectories (evaluated in runtime/; parameters only here)
struct TrajectorySpec {
  enum class Kind {
    Circle,
    TiltedCircle,
    Lemniscate,
    Helix,
    Line,
    Waypoints,
    Polynomial
  } kind = Kind::Circle;
  double radius_m = 1;
  double rise_m = 0;        // tilted circle z amplitude, helix climb per turn
  double omega_rps = 0.75;  // angular rate, rad/s
  double ramp_per_s = 0;    // tanh ramp rate a (0 = no ramp)
  double phase_rad = 0;
  Vec3 offset_m;  // `center:` and `+ (x, y, z) m`
  // `TRAJECTORY from P`: moved (after the offset) so that it starts at P, whatever its shape
  std::optional<Vec3> start_m;
  double duration_s = 0;  // line, waypoints
  std::vector<Vec3> points_m;
  std::string file;  // polynomial CSV
  SourceRange where;
};

// ---------------------------------------------------------------------------
// Timeline commands

// The shortest a planned motion may last (a takeoff, land or go_to, a trajectory, a piece
// of a polynomial file): one tick. The firmware's planner fits a 7th-order polynomial over
// a takeoff's, land's or go_to's duration in single precision, which is no longer finite
// below about 10 us (1e-9 s gave NaN setpoints: the drone silently never took off).
constexpr double kMinMotionDuration_s = 0.001;

struct Takeoff {
  double height_m = 1;
  double duration_s = 2;
  std::optional<double> velocity_mps;  // with-velocity form
};
struct Land {
  double height_m = 0;
  double duration_s = 2;
  std::optional<double> velocity_mps;
};
struct GoTo {
  Vec3 position_m;
  double yaw_rad = 0;
  double duration_s = 2;
  bool relative = false;
  bool linear = false;
};
struct Stop {};
struct Hover {        // streamed hover setpoint until `until`
  Vec3 velocity_mps;  // body vx, vy; z unused
  double z_m = 1;
  double yaw_rate_rps = 0;
  double rate_hz = 10;
  SimTime until = 0;
};
struct Velocity {  // streamed world velocity setpoint until `until`
  Vec3 velocity_mps;
  double yaw_rate_rps = 0;
  double rate_hz = 10;
  SimTime until = 0;
};
struct Follow {
  enum class By { Onboard, Stream, Mpc } by = By::Onboard;
  int trajectory = -1;  // index into Scenario::trajectories
  double rate_hz = 100;
  double horizon_s = 3;
  int steps = 20;
  double tau_s = 0.08;  // mpc: the model's attitude time constant (paper: 0.08 s)
  // mpc: estimate the acceleration the model does not explain and predict with it
  // (offset-free); false is the paper's MPC, without integral action.
  bool offset_free = true;
  SimTime until = 0;  // 0 = until the trajectory ends / the scenario ends
};
struct SetParam {
  std::string name;
  double value = 0;
};
struct Fault {
  enum class Kind { Motor, Battery, RadioOutage, Kill } kind = Fault::Kind::Kill;
  int motor = 1;            // M1..M4
  double thrust_share = 0;  // remaining share 0..1
  double voltage_v = 0;
  double duration_s = 0;
};

using CommandBody =
    std::variant<Takeoff, Land, GoTo, Stop, Hover, Velocity, Follow, SetParam, Fault>;

struct Command {
  SimTime time = 0;
  DroneSet targets;
  bool broadcast = false;
  CommandBody body;
  SourceRange where;
};

// ---------------------------------------------------------------------------
// Expectations: formulas of signal temporal logic over the sampled run, with quantifiers
// over drones. docs/verification.md ("What a verdict means") is the semantics; the
// runtime's monitor (runtime/monitor) and the tests' reference evaluator implement it.
enum class SignalKind {
  // Numeric signals of one drone (`drone`; `other` for Distance).
  Altitude,         // m, z of the drone
  Speed,            // m/s, |v|
  VerticalSpeed,    // m/s, v_z (positive up)
  HorizontalSpeed,  // m/s, |(v_x, v_y)|
  Acceleration,     // m/s^2, |dv/dt| of the true velocity (no value at the first sample)
  Tilt,             // rad, angle between body z and world z
  Yaw,              // rad, in (-pi, pi]
  TrackingError,    // m, distance to the reference of the active follow/go_to; no value without one
  EstimatorError,   // m, |estimated position - true position|
  Battery,          // V
  Distance,         // m, between `drone` and `other`
  DistanceTo,       // m, between `drone` and `point_m`
  // m, from the drone's centre of mass to the nearest surface of an obstacle or of the
  // room's walls and ceiling (not the floor), negative inside a solid; +inf with none.
  Clearance,
  TouchdownSpeed,  // m/s, the descent speed at the drone's latest touchdown; no value before one
  Log,             // a firmware log variable `name` of the drone, in the TOC's unit ("" if none)
  Param,           // a firmware param `name` of the drone
  Latency,  // s, latency of the latest uplink packet delivered to the drone; no value before one
  Loss,     // share 0..1 of the uplink packets sent to the drone so far that were lost
  // Numeric signals of a set of drones (`set`): the smallest over its pairs, +inf with fewer
  // than two drones (with `among_flying`, fewer than two flying).
  Separation,            // m, 3-D distance
  HorizontalSeparation,  // m, distance in the x-y plane
  VerticalSeparation,    // m, |z_a - z_b|
  // True/false signals of one drone: robustness +1 / -1, or a signed distance.
  Landed,
  Crashed,
  Flying,
  Inside,   // inside `box`: signed distance to its surface, m (positive inside)
  Outside,  // outside `box`: minus that distance
};

bool signal_is_bool(SignalKind k);
// Separation, HorizontalSeparation, VerticalSeparation.
bool signal_is_of_set(SignalKind k);

// A drone argument of a signal: one named drone, or a drone variable bound by a quantifier
// (written as a set of drones: `altitude(cf)` inside `all cf: ...`, or implicitly).
struct DroneTerm {
  int drone = -1;     // index into Scenario::drones, or -1
  int variable = -1;  // index into Expectation::variables, or -1
};

struct Signal {
  SignalKind kind = SignalKind::Altitude;
  DroneTerm drone;            // signals of one drone
  DroneTerm other;            // Distance
  DroneSet set;               // signals of a set, sorted, no repeats
  bool among_flying = false;  // separation among the drones that are flying at that instant
  Box box;                    // Inside, Outside
  Vec3 point_m;               // DistanceTo
  std::string name;           // Log, Param: the firmware's "group.name"
};

enum class Aggregate { None, Rms, Max, Min, Mean };
enum class CompareOp { Less, LessEqual, Greater, GreaterEqual };

// A time window. Absolute: [from, to] from the run's start. Relative: [t + from, t + to] at
// the instant t where the formula is judged. Anchored: [e + from, e + to] where e is the
// first instant the formula's `anchor` holds (no instant: the window is empty). `to_end`:
// up to the end of the run (then `to` is unused).
struct Window {
  enum class Base { Absolute, Relative, Anchored } base = Base::Absolute;
  SimTime from = 0, to = 0;
  bool to_end = true;
};

enum class Quantifier { All, Some, AtLeast, AtMost };

struct Formula;
using FormulaPtr = std::shared_ptr<const Formula>;

struct Formula {
  enum class Kind {
    Compare,     // signal op threshold (an aggregate of the signal over `window`)
    Bool,        // a true/false signal
    Not,         // children[0]
    And,         // children[0], children[1]
    Or,          //
    Implies,     //
    Always,      // children[0] at every instant of `window`
    Eventually,  // children[0] at some instant of `window`
    Until,       // children[0] holds until children[1] does, at an instant of `window`
    Dwell,       // children[0] holds throughout some stretch of `dwell` inside `window`
    Quantified,  // children[0] for all/some/at least k/at most k drones of `variable`
  } kind = Kind::Compare;
  // Compare, Bool
  Signal signal;
  Aggregate aggregate = Aggregate::None;  // Compare: over `window` (absolute), one number
  CompareOp op = CompareOp::LessEqual;
  double threshold = 0;  // SI, in `unit`
  std::string unit;      // "m", "m/s", "rad", "V", ... ("" for a plain number)
  // Always, Eventually, Until, Dwell; an aggregate's window (absolute)
  Window window;
  FormulaPtr anchor;  // Window::Base::Anchored: the event (a formula with no temporal operator)
  SimTime dwell = 0;  // Dwell: the stretch's length
  // Quantified
  Quantifier quantifier = Quantifier::All;
  int count = 0;      // AtLeast, AtMost: k
  int variable = -1;  // index into Expectation::variables
  std::vector<FormulaPtr> children;
  SourceRange where;
};

// A drone variable: ranges over `set` (sorted, no repeats, at least one drone).
struct DroneVariable {
  DroneSet set;
  std::string written;  // as the scenario wrote the set ("cf", "cf - cf3")
};

struct Expectation {
  std::string name;  // given with `expect name: ...`, else derived from the line
  std::string text;  // the formula as written, with its window
  // The formula, judged at time 0. A set of drones that no quantifier binds is bound by one
  // around the whole formula (all, or some for `some(cf)`): the parser makes those nodes, so
  // `formula` is closed.
  FormulaPtr formula;
  std::vector<DroneVariable> variables;
  bool must_fail = false;            // `... fails`
  std::optional<double> seed_share;  // `in 95 % of seeds` -> 0.95
  SourceRange where;
};

// ---------------------------------------------------------------------------
struct Scenario {
  std::string file;  // as given on the command line
  std::string title;
  std::string variant;  // "" or e.g. "latency=20ms"
  SimTime duration = 10 * kUsPerSecond;
  std::uint64_t seed = 0;
  WorldSpec world;
  std::vector<RadioProfile> radios;  // radios[0] is the default profile
  PositioningSpec positioning;
  std::vector<DroneSpec> drones;
  std::vector<FleetSpec> fleets;
  std::vector<TrajectorySpec> trajectories;
  std::vector<Command> timeline;  // sorted by time, stable in source order
  std::vector<Expectation> expectations;
};

}  // namespace crazysim::dsl
