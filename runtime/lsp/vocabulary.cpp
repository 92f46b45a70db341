#include "runtime/lsp/vocabulary.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "dsl/evaluator_commands.h"
#include "dsl/units.h"
#include "firmware/absent_hardware.h"
#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "firmware/stack.h"

namespace crazysim::rt::lsp {

const std::vector<Word>& keywords() {
  static const std::vector<Word> words = {
      // The file's settings (docs/scenario-language.md).
      {"scenario", "`scenario \"title\"`: the scenario's title (once)."},
      {"duration", "`duration T`: how long the run lasts (default 10 s)."},
      {"seed", "`seed N`: the seed all randomness derives from (default 0)."},
      {"drone", "`drone NAME at (x, y, z) m [{ ... }]`: places one drone (z >= 0)."},
      {"fleet",
       "`fleet NAME = LAYOUT [{ ... }]`: places several drones, NAME1, NAME2, ... "
       "(`grid`, `line`, `ring`, `points`)."},
      {"world",
       "`world { ... }`: gravity, wind, gusts, the ground, box obstacles and sensor noise."},
      {"radio",
       "`radio [NAME] { ... }`: a radio profile (latency, loss, retries, bandwidth, outages); "
       "in a drone block, `radio NAME` picks one."},
      {"mocap",
       "`mocap { rate; noise; latency; send pose|position }`: motion capture, sent over the "
       "radio (the default: 100 Hz, 0.5 mm, 4 ms, pose)."},
      {"positioning",
       "`positioning mocap|perfect|flowdeck|none`: how drones learn where they are."},
      {"let", "`let NAME = value`: names a value (a number with its unit, a position, drones...)."},
      {"for", "`for NAME in RANGE|LIST { ... }`: repeats a block."},
      {"if", "`if CONDITION { ... } [else { ... }]`: a block on a condition of values."},
      {"else", "`} else { ... }`: the block when the `if` condition is false."},
      {"at",
       "`at T: command` / `at T { commands }`: commands at a time; `drone NAME at (x, y, z) m`: "
       "a position; `... at T` in an expectation: at one instant."},
      {"expect",
       "`expect [NAME:] FORMULA [window] [fails] [in P of seeds]`: a property of the run, "
       "judged with a margin."},
      {"import",
       "`import \"file.scn\"`: the definitions of another file (lets, drones, world...)."},
      {"sweep",
       "`sweep NAME in RANGE|LIST`: one variant of the scenario per value (each run on its own)."},
      // World.
      {"gravity", "`gravity 9.81 m/s^2`: the world's gravity."},
      {"wind",
       "`wind SPEED from BEARING` or `wind (x, y, z) m/s`: a steady wind (the bearing it blows "
       "from: 0 deg north, 90 deg east)."},
      {"gusts", "`gusts SPEED`: the standard deviation of the gust speed."},
      {"ground", "`ground on|off`: whether there is a floor to stand and land on."},
      {"obstacle",
       "`obstacle box(min: (..) m, max: (..) m)` or `obstacle cylinder(base: (..) m, radius: R, "
       "height: H)`: a static solid the drones strike and the range sensors see."},
      {"room",
       "`room (x, y, z) m` or `room box(min: (x, y, 0) m, max: (..) m)`: four walls and a "
       "ceiling around the flight; the floor is the ground."},
      {"sensor_noise", "`sensor_noise on|off`: noise on the simulated sensors."},
      // Radio.
      {"latency",
       "`latency T|constant(T)|uniform(low:, high:)|normal(mean:, stddev:)|histogram(...)`: "
       "one-way latency, both directions (in `mocap`: the motion capture's latency)."},
      {"uplink_latency", "`uplink_latency ...`: the latency ground -> drone."},
      {"downlink_latency", "`downlink_latency ...`: the latency drone -> ground."},
      {"loss", "`loss P %`: the share of packet attempts lost."},
      {"retries", "`retries N`: retries of a unicast packet (default 10)."},
      {"retry_interval", "`retry_interval T`: the time between two attempts of a packet."},
      {"bandwidth", "`bandwidth N packets/s`: what one radio moves (0 = no contention)."},
      {"drones_per_radio", "`drones_per_radio N`: drones sharing one radio dongle (1 to 256)."},
      {"outage", "`outage from A to B`: the radio is down from A to B."},
      // Motion capture.
      {"rate", "`rate F Hz`: how often motion capture sends."},
      {"noise", "`noise D mm`: the standard deviation of the motion capture's position noise."},
      {"send", "`send pose|position`: EXT_POSE or EXT_POSITION packets."},
      // Drone blocks.
      {"model", "`model cf21|cf21_legacy|cf21_upgrade`: the airframe."},
      {"controller", "`controller pid|mellinger|indi|brescianini|lee`: the firmware's controller."},
      {"estimator", "`estimator auto|complementary|kalman|ukf`: the firmware's estimator."},
      {"mass", "`mass M g`: the drone's mass (with decks and markers)."},
      {"yaw", "`yaw A deg`: the initial heading; `yaw(D)`: the heading signal."},
      {"param", "`param \"group.name\" = value`: a firmware param at boot, in its own units."},
      {"stored",
       "`stored \"group.name\" = value`: a persistent param already in the drone's storage."},
      {"app", "`app \"folder\"`: a Crazyflie app each drone of the block runs (docs/apps.md)."},
      {"battery", "`battery { capacity C mAh; charge P % }`: the drone's cell."},
      {"deck",
       "`deck multiranger` or `deck zranger`: a range deck beside the positioning one (the "
       "Multi-ranger's five sensors, the Z-ranger's downward one)."},
      {"capacity", "`capacity C mAh`: the cell's capacity (10 mAh to 10 Ah)."},
      {"charge", "`charge P %`: the cell's state of charge at the start."},
      {"firmware",
       "`firmware \"checkout\" { ... }`: fly a crazyflie-firmware checkout instead of the "
       "re-implementation (docs/firmware-in-the-loop.md)."},
      {"config", "`config NAME = value`: a Kconfig setting of the firmware checkout."},
      {"set",
       "`cf1.set \"group.name\" = value`: a param write over the radio, at a time; in a "
       "firmware block, a setting."},
      // Clauses and the words of expressions.
      {"from",
       "`from A`: the window from A to the end; `wind ... from BEARING`; `outage from A to B`; "
       "`TRAJECTORY from POSITION`: the trajectory moved to start there."},
      {"to", "`from A to B`: an outage's end."},
      {"in", "`for x in ...`, `sweep x in ...`; `in P % of seeds`: a seed statistic."},
      {"step", "`A .. B step S`: a range with its step."},
      {"broadcast", "`broadcast cf.command(...)`: one packet for every drone, no retries."},
      {"and", "Both hold."},
      {"or", "At least one holds."},
      {"not", "The opposite."},
      {"implies", "`P implies Q`: whenever P holds, Q holds."},
      // Expectations.
      {"always", "`always P`: P holds at every instant of the window (the default)."},
      {"eventually", "`eventually P`: P holds at some instant of the window."},
      {"until", "`P until Q`: P holds until Q does."},
      {"during", "`during A .. B`: the window from A to B."},
      {"by", "`by T`: the window from the start to T."},
      {"within", "`within D [after E]`: the window of length D (after the event E)."},
      {"after", "`after E`: from the event E on."},
      {"fails", "`... fails`: the expectation must not hold (a negative test)."},
      {"of", "`in P % of seeds`; `at least K of SET`."},
      {"seeds", "`in P % of seeds`: the share of a sweep's seeds that must satisfy it."},
      {"all", "`all SET: P`: every drone of SET satisfies P."},
      {"some", "`some SET: P`: at least one drone of SET satisfies P."},
      {"least", "`at least K of SET: P` (a quantifier); `for at least D` (a dwell)."},
      {"most", "`at most K of SET: P`."},
      {"before", "Not a window word: write `by T` (the parser says so at the line)."},
      {"between", "Not a comparison nor a window: write `during A .. B`."},
      {"rms", "`rms SIGNAL(D)`: the root mean square of a signal over the window."},
      {"max", "`max SIGNAL(D)`: the largest value over the window; `max(a, b)`: the larger."},
      {"min", "`min SIGNAL(D)`: the smallest value over the window; `min(a, b)`: the smaller."},
      {"mean", "`mean SIGNAL(D)`: the mean over the window."},
  };
  return words;
}

const std::vector<Word>& signals() {
  static const std::vector<Word> words = {
      {"altitude", "`altitude(D)`, m: z of the drone."},
      {"speed", "`speed(D)`, m/s: |v|."},
      {"vertical_speed", "`vertical_speed(D)`, m/s: v_z (positive up)."},
      {"horizontal_speed", "`horizontal_speed(D)`, m/s: |v_xy|."},
      {"acceleration", "`acceleration(D)`, m/s^2: |a|."},
      {"tilt", "`tilt(D)`, rad: the angle of the drone's z axis from vertical."},
      {"yaw", "`yaw(D)`, rad: the heading, -180 deg .. 180 deg."},
      {"tracking_error", "`tracking_error(D)`, m: distance from the commanded position."},
      {"estimator_error", "`estimator_error(D)`, m: the estimate's distance from the truth."},
      {"battery", "`battery(D)`, V: the cell's voltage."},
      {"touchdown_speed", "`touchdown_speed(D)`, m/s: the speed of the last touchdown."},
      {"latency", "`latency(D)`, s: the latest delivered uplink packet's latency."},
      {"loss", "`loss(D)`: the share of uplink packets lost so far."},
      {"distance", "`distance(A, B)`, m: between two drones."},
      {"distance_to", "`distance_to(D, (x, y, z) m)`, m: from a drone to a point."},
      {"clearance",
       "`clearance(D)`, m: from the drone's centre to the nearest obstacle or wall (not the "
       "floor); negative inside a solid."},
      {"log", "`log(D, \"group.name\")`: a firmware log variable, in the firmware's units."},
      {"param", "`param(D, \"group.name\")`: a firmware param's value."},
      {"separation", "`separation(SET [, among: flying])`, m: the smallest pairwise distance."},
      {"horizontal_separation", "`horizontal_separation(SET)`, m: the smallest in x, y."},
      {"vertical_separation", "`vertical_separation(SET)`, m: the smallest in z."},
      {"landed", "`landed(D)`: on the ground, motors idle."},
      {"crashed", "`crashed(D)`: hit the ground or an obstacle too hard, or flipped."},
      {"flying", "`flying(D)`: in the air."},
      {"inside", "`inside(D, box(min:, max:))`: within the box."},
      {"outside", "`outside(D, box(min:, max:))`: out of the box."},
  };
  return words;
}

std::vector<std::string> command_names() { return dsl::CommandEvaluator::names(); }

std::vector<std::string> unit_names() { return dsl::unit_names(); }

std::string unit_doc(const std::string& name) {
  auto u = dsl::find_unit(name);
  if (!u) return "";
  std::string kind = dsl::dim_kind(u->dim);
  std::string si = dsl::si_symbol(u->dim);
  char factor[64];
  std::snprintf(factor, sizeof factor, "%.10g", u->to_si);
  std::string s = "`" + name + "`: a unit of " + (kind.empty() ? "a plain number" : kind);
  if (si != name) s += "; 1 " + name + " = " + factor + (si.empty() ? "" : " " + si);
  return s + ".";
}

namespace {

std::string format_default(fw::VarType type, double v) {
  char buf[64];
  if (type == fw::VarType::Float)
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(v)));
  else
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  return buf;
}

std::string flags_text(const fw::ParamEntry& p) {
  std::string f;
  auto add = [&f](const char* w) { f += f.empty() ? w : std::string(", ") + w; };
  if (p.flags & fw::kParamCore) add("core");
  if (p.flags & fw::kParamReadOnly) add("read-only");
  if (p.flags & fw::kParamPersistent) add("persistent");
  return f;
}

}  // namespace

const std::vector<TocEntry>& toc() {
  static const std::vector<TocEntry> entries = [] {
    std::vector<TocEntry> v;
    std::set<std::string> inert, seen_params, seen_logs;
    for (const auto& a : fw::absent_names()) inert.insert(a.name);
    // With and without the flow deck: its params and logs exist only on a drone with one.
    for (bool flow : {false, true}) {
      fw::PlatformConfig config;
      config.flow_deck = flow;
      fw::Crazyflie cf(config);
      for (const auto& p : cf.stack().registry.params()) {
        if (!seen_params.insert(p.full_name()).second) continue;
        TocEntry e;
        e.param = true;
        e.name = p.full_name();
        e.type = fw::var_type_name(p.type);
        e.unit = p.unit;
        e.description = p.description + (inert.count(e.name) ? " (inert)" : "");
        e.flags = flags_text(p);
        e.default_value = format_default(p.type, p.default_value);
        v.push_back(std::move(e));
      }
      for (const auto& l : cf.stack().registry.logs()) {
        if (!seen_logs.insert(l.full_name()).second) continue;
        TocEntry e;
        e.name = l.full_name();
        e.type = fw::var_type_name(l.type);
        e.unit = l.unit;
        e.description = l.description + (inert.count(e.name) ? " (inert)" : "");
        v.push_back(std::move(e));
      }
    }
    return v;
  }();
  return entries;
}

const TocEntry* find_toc(const std::string& name) {
  for (const auto& e : toc())
    if (e.param && e.name == name) return &e;
  for (const auto& e : toc())
    if (!e.param && e.name == name) return &e;
  return nullptr;
}

std::string toc_doc(const TocEntry& e) {
  std::string s = std::string(e.param ? "param" : "log variable") + " `" + e.name + "`: " + e.type;
  if (e.param) s += ", default " + e.default_value;
  if (!e.unit.empty()) s += ", unit " + e.unit;
  if (!e.flags.empty()) s += " (" + e.flags + ")";
  if (!e.description.empty()) s += "\n\n" + e.description;
  return s;
}

const Word* find_keyword(const std::string& name) {
  for (const auto& w : keywords())
    if (w.name == name) return &w;
  return nullptr;
}

const Word* find_signal(const std::string& name) {
  for (const auto& w : signals())
    if (w.name == name) return &w;
  return nullptr;
}

}  // namespace crazysim::rt::lsp
