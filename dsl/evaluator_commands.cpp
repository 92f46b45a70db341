// Commands at a time: what the ground station tells the drones, as cflib would.
#include "dsl/evaluator_commands.h"

#include <algorithm>
#include <cmath>

#include "dsl/names.h"

namespace crazysim::dsl {

// Every command, in the order the hints list them.
const std::vector<CommandEvaluator::Entry>& CommandEvaluator::table() {
  static const std::vector<Entry> entries = {
      {"takeoff", &CommandEvaluator::build_takeoff},
      {"land", &CommandEvaluator::build_land},
      {"go_to", &CommandEvaluator::build_go_to},
      {"stop", &CommandEvaluator::build_stop},
      {"hover", &CommandEvaluator::build_hover},
      {"velocity", &CommandEvaluator::build_velocity},
      {"follow", &CommandEvaluator::build_follow},
      {"set", &CommandEvaluator::build_set},
      {"fault", &CommandEvaluator::build_motor_fault},
      {"kill", &CommandEvaluator::build_kill},
      {"battery", &CommandEvaluator::build_battery},
      {"radio_outage", &CommandEvaluator::build_radio_outage},
  };
  return entries;
}

const std::vector<std::string>& CommandEvaluator::names() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> v;
    for (const auto& e : table()) v.push_back(e.name);
    return v;
  }();
  return list;
}

void CommandEvaluator::exec_command(const ast::Stmt& s) {
  const ast::Expr& call = *s.call;
  const ast::Expr& callee = call.kind == ast::Expr::Kind::Call ? *call.items[0] : call;
  if (callee.kind != ast::Expr::Kind::Member) {
    error(callee.where, "a command is sent to drones: write `target.command(...)`",
          "e.g. `cf1.land(duration: 2 s)`");
    return;
  }
  const std::string& name = callee.text;
  Value target = ex_.eval(*callee.items[0]);
  auto targets = ex_.drones(target, "a command");
  const auto& entries = table();
  auto entry =
      std::find_if(entries.begin(), entries.end(), [&](const Entry& e) { return name == e.name; });
  if (entry == entries.end()) {
    std::string near = closest_name(name, names());
    error(callee.text_where, "unknown command `" + name + "`",
          near.empty() ? "commands are " + list_names(names(), 20)
                       : "the closest known command is `" + near + "`");
    return;
  }
  // Arguments are evaluated even when the target is broken, to report their errors too.
  std::vector<Value::Field> fields;
  bool args_ok = true;
  if (call.kind == ast::Expr::Kind::Call) {
    for (const auto& a : call.args) {
      // `by: onboard` names a way to follow, not a value.
      bool word = a.name == "by" && a.value->kind == ast::Expr::Kind::Name &&
                  !scopes_.lookup(a.value->text);
      Value v;
      if (word) {
        v.kind = Value::Kind::Object;
        v.str = a.value->text;
        v.where = a.value->where;
      } else {
        v = ex_.eval(*a.value);
      }
      args_ok = args_ok && v.ok();
      fields.push_back({a.name, a.name_where, std::make_shared<Value>(std::move(v))});
    }
  }
  if (!args_ok) return;
  Command cmd;
  cmd.time = *block_.now;
  cmd.targets = targets.value_or(DroneSet{});
  cmd.broadcast = s.broadcast;
  cmd.where = s.where;
  CallArgs args(diag_, name, fields, call.where);
  Site site{s, name, args, cmd};
  if (!(this->*(entry->build))(site)) return;
  // A broken target was reported; the command was still checked, but is not kept.
  if (targets) state_.scenario->timeline.push_back(cmd);
}

std::optional<double> CommandEvaluator::positive_time(Site& site, const char* key,
                                                      double fallback) {
  const Value* v = site.args.get(key);
  if (!v) return fallback;
  auto t = ex_.quantity(*v, Dim::time(), "`" + std::string(key) + "`");
  if (t && *t <= 0) {
    error(v->where,
          "`" + std::string(key) + "` must be positive, got " + format_quantity(*t, Dim::time()),
          "write e.g. `" + std::string(key) + ": 2 s`");
    return std::nullopt;
  }
  if (t && *t < kMinMotionDuration_s) {
    error(
        v->where,
        "`" + std::string(key) + "` must be at least 1 ms, got " + format_quantity(*t, Dim::time()),
        "the firmware's planner needs a motion of one tick (1 ms) or longer: e.g. `" +
            std::string(key) + ": 2 s`");
    return std::nullopt;
  }
  return t;
}

std::optional<SimTime> CommandEvaluator::until(Site& site, bool required) {
  const Value* v = required ? site.args.require("until", "10 s") : site.args.get("until");
  if (!v) return required ? std::nullopt : std::optional<SimTime>(0);
  auto t = ex_.time_value(*v, "`until`");
  if (!t) return std::nullopt;
  SimTime now = *block_.now;
  if (*t <= now) {
    error(v->where,
          "`until` must be after the command's time (" +
              format_quantity(time_to_seconds(now), Dim::time()) + ")",
          "`until` is the time the command ends, not its length: e.g. `until: " +
              format_quantity(time_to_seconds(now) + 2, Dim::time()) + "`");
    return std::nullopt;
  }
  state_.time_checks.push_back({*t, v->where, diag_.file_ptr(), "`until`"});
  return t;
}

std::optional<double> CommandEvaluator::rate(Site& site, double fallback) {
  const Value* v = site.args.get("rate");
  if (!v) return fallback;
  auto r = ex_.quantity(*v, Dim::rate(), "`rate`");
  if (r && (*r < 1 || *r > 1000)) {
    error(v->where, "`rate` must be from 1 Hz to 1000 Hz, got " + format_quantity(*r, Dim::rate()),
          "write e.g. `rate: 50 Hz`");
    return std::nullopt;
  }
  return r;
}

bool CommandEvaluator::no_broadcast(Site& site) {
  if (!site.s.broadcast) return true;
  error(site.s.where, "`" + site.name + "` cannot be broadcast", "remove `broadcast`");
  return false;
}

bool CommandEvaluator::build_set(Site& site) {
  const ast::Stmt& s = site.s;
  if (!s.param || !s.assign) {  // written as a call: `cf1.set("posCtlPid.xKp", 2)`
    error(s.call->where, "`set` is written with the parameter's name and `=`",
          "write `cf1.set \"posCtlPid.xKp\" = 2.5`");
    return false;
  }
  auto param = ex_.text(ex_.eval(*s.param), "a parameter name");
  auto value = ex_.quantity(ex_.eval(*s.assign), Dim::none(), "a parameter value");
  if (!param || !value) return false;
  if (param->find('.') == std::string::npos || param->front() == '.' || param->back() == '.') {
    error(s.param->where, "`" + *param + "` is not a firmware parameter name",
          "parameters are named `group.name`, e.g. \"posCtlPid.xKp\"");
    return false;
  }
  if (s.broadcast) {
    error(s.where, "parameters are set per drone, not broadcast", "remove `broadcast`");
    return false;
  }
  site.cmd.body = SetParam{*param, *value};
  return true;
}

bool CommandEvaluator::build_takeoff(Site& site) { return build_takeoff_or_land(site, true); }
bool CommandEvaluator::build_land(Site& site) { return build_takeoff_or_land(site, false); }

bool CommandEvaluator::build_takeoff_or_land(Site& site, bool takeoff) {
  CallArgs& args = site.args;
  double height = takeoff ? 1.0 : 0.0;
  if (const Value* h = args.get("height")) {
    auto v = ex_.quantity(*h, Dim::length(), "`height`");
    if (!v) return false;
    if (*v < 0 || (takeoff && *v <= 0) || *v > 10) {
      error(h->where,
            std::string("`height` must be ") + (takeoff ? "above 0 m" : "from 0 m") +
                " and at most 10 m, got " + format_quantity(*v, Dim::length()),
            takeoff ? "the height above the ground to climb to: e.g. `height: 1 m`"
                    : "the height to land to, 0 m for the ground: e.g. `height: 0 m`");
      return false;
    }
    height = *v;
  }
  const Value* vel = args.get("velocity");
  const Value* dur = args.get("duration");
  if (vel && dur) {
    error(vel->where, "give `duration` or `velocity`, not both", "remove one of them");
    return false;
  }
  std::optional<double> velocity;
  if (vel) {
    velocity = ex_.quantity(*vel, Dim::speed(), "`velocity`");
    if (!velocity) return false;
    if (*velocity <= 0) {
      error(vel->where, "`velocity` must be positive", "write a speed such as `0.5 m/s`");
      return false;
    }
  }
  auto duration = positive_time(site, "duration", 2.0);
  args.finish();
  if (!duration) return false;
  if (takeoff)
    site.cmd.body = Takeoff{height, *duration, velocity};
  else
    site.cmd.body = Land{height, *duration, velocity};
  return true;
}

bool CommandEvaluator::build_go_to(Site& site) {
  CallArgs& args = site.args;
  const Value* p = args.require("position", "(0, 0, 1) m");
  std::optional<Vec3> pos = p ? ex_.vector3(*p, Dim::length(), "`position`") : std::nullopt;
  GoTo g;
  if (const Value* y = args.get("yaw")) {
    auto v = ex_.quantity(*y, Dim::angle(), "`yaw`");
    if (!v) return false;
    g.yaw_rad = *v;
  }
  auto duration = positive_time(site, "duration", 2.0);
  for (const char* flag : {"relative", "linear"}) {
    if (const Value* f = args.get(flag)) {
      auto b = ex_.truth(*f, "`" + std::string(flag) + "`");
      if (!b) return false;
      (std::string(flag) == "relative" ? g.relative : g.linear) = *b;
    }
  }
  args.finish();
  if (!pos || !duration) return false;
  if (!g.relative && pos->z < 0) {
    error(p->where, "`position` is below the ground (z < 0)",
          "z is the height above the ground: e.g. `(0, 0, 1) m`");
    return false;
  }
  g.position_m = *pos;
  g.duration_s = *duration;
  site.cmd.body = g;
  return true;
}

bool CommandEvaluator::build_stop(Site& site) {
  site.args.finish();
  site.cmd.body = Stop{};
  return true;
}

bool CommandEvaluator::build_hover(Site& site) {
  CallArgs& args = site.args;
  Hover h;
  if (const Value* v = args.get("velocity")) {
    auto vv = ex_.vector3(*v, Dim::speed(), "`velocity`");
    if (!vv) return false;
    h.velocity_mps = *vv;
  }
  const Value* z = args.require("z", "1 m");
  auto zz = z ? ex_.quantity(*z, Dim::length(), "`z`") : std::nullopt;
  if (zz && (*zz <= 0 || *zz > 10)) {
    error(z->where, "`z` must be above 0 m and at most 10 m", "write e.g. `z: 1 m`");
    zz.reset();
  }
  if (const Value* y = args.get("yaw_rate")) {
    auto v = ex_.quantity(*y, Dim::angular_rate(), "`yaw_rate`");
    if (!v) return false;
    h.yaw_rate_rps = *v;
  }
  auto r = rate(site, 10);
  auto u = until(site, true);
  args.finish();
  if (!zz || !r || !u || !no_broadcast(site)) return false;
  h.z_m = *zz;
  h.rate_hz = *r;
  h.until = *u;
  site.cmd.body = h;
  return true;
}

bool CommandEvaluator::build_velocity(Site& site) {
  CallArgs& args = site.args;
  Velocity v;
  const Value* vel = args.positional(0);
  if (!vel) vel = args.require("velocity", "(0.5, 0, 0) m/s");
  auto vv = vel ? ex_.vector3(*vel, Dim::speed(), "`velocity`") : std::nullopt;
  if (const Value* y = args.get("yaw_rate")) {
    auto yr = ex_.quantity(*y, Dim::angular_rate(), "`yaw_rate`");
    if (!yr) return false;
    v.yaw_rate_rps = *yr;
  }
  auto r = rate(site, 10);
  auto u = until(site, true);
  args.finish();
  if (!vv || !r || !u || !no_broadcast(site)) return false;
  v.velocity_mps = *vv;
  v.rate_hz = *r;
  v.until = *u;
  site.cmd.body = v;
  return true;
}

bool CommandEvaluator::build_follow(Site& site) {
  Follow f;
  if (!follow_trajectory(site.args, f)) return false;
  auto u = until(site, false);
  site.args.finish();
  if (!u) return false;
  f.until = *u;
  site.cmd.body = f;
  return true;
}

bool CommandEvaluator::build_motor_fault(Site& site) {
  CallArgs& args = site.args;
  Fault f;
  f.kind = Fault::Kind::Motor;
  const Value* m = args.require("motor", "2");
  auto motor = m ? ex_.whole_number(*m, "`motor`") : std::nullopt;
  if (motor && (*motor < 1 || *motor > 4)) {
    error(m->where, "`motor` must be 1 to 4 (M1..M4), got " + std::to_string(*motor),
          "the firmware numbers the motors M1 to M4: e.g. `motor: 2`");
    motor.reset();
  }
  const Value* t = args.require("thrust", "50 %");
  auto share = t ? ex_.quantity(*t, Dim::none(), "`thrust`") : std::nullopt;
  if (share && (*share < 0 || *share > 1)) {
    error(t->where, "`thrust` must be from 0 % to 100 %",
          "the share of thrust the motor keeps: e.g. `thrust: 50 %`");
    share.reset();
  }
  args.finish();
  if (!motor || !share || !no_broadcast(site)) return false;
  f.motor = *motor;
  f.thrust_share = *share;
  site.cmd.body = f;
  return true;
}

bool CommandEvaluator::build_battery(Site& site) {
  CallArgs& args = site.args;
  Fault f;
  f.kind = Fault::Kind::Battery;
  const Value* v = args.require("voltage", "3.3 V");
  auto volts = v ? ex_.quantity(*v, Dim::voltage(), "`voltage`") : std::nullopt;
  if (volts && (*volts < 2.5 || *volts > 4.5)) {
    error(v->where,
          "`voltage` must be from 2.5 V to 4.5 V, got " + format_quantity(*volts, Dim::voltage()));
    volts.reset();
  }
  args.finish();
  if (!volts || !no_broadcast(site)) return false;
  f.voltage_v = *volts;
  site.cmd.body = f;
  return true;
}

bool CommandEvaluator::build_radio_outage(Site& site) {
  CallArgs& args = site.args;
  Fault f;
  f.kind = Fault::Kind::RadioOutage;
  const Value* v = args.require("for", "2 s");
  auto d = v ? ex_.quantity(*v, Dim::time(), "`for`") : std::nullopt;
  if (d && *d <= 0) {
    error(v->where, "`for` must be positive", "write e.g. `for: 2 s`");
    d.reset();
  }
  args.finish();
  if (!d || !no_broadcast(site)) return false;
  f.duration_s = *d;
  site.cmd.body = f;
  return true;
}

bool CommandEvaluator::build_kill(Site& site) {
  Fault f;
  f.kind = Fault::Kind::Kill;
  site.args.finish();
  if (!no_broadcast(site)) return false;
  site.cmd.body = f;
  return true;
}

bool CommandEvaluator::follow_trajectory(CallArgs& args, Follow& f) {
  const Value* t = args.positional(0);
  if (!t) t = args.get("trajectory");
  if (!t) {
    error(args.where(), "`follow` needs a trajectory",
          "write `follow(circle(radius: 0.5 m), by: onboard)`");
    return false;
  }
  Value converted;
  if (t->kind == Value::Kind::Object && t->str == "line") {
    converted = ex_.make_trajectory("line", t->fields, t->where);
    if (!converted.ok()) return false;
    t = &converted;
  }
  if (t->kind != Value::Kind::Trajectory) {
    std::string near = t->kind == Value::Kind::Object
                           ? closest_name(t->str, ExprEvaluator::trajectory_names())
                           : "";
    // A figure eight, as the Crazyflie demos call it, is the paper's lemniscate.
    if (t->kind == Value::Kind::Object && (t->str == "figure8" || t->str == "figure_eight" ||
                                           t->str == "figure_8" || t->str == "eight"))
      near = "lemniscate` (a figure eight), e.g. `lemniscate(radius: 1 m)";
    error(t->where, "`follow` needs a trajectory, got " + describe_value(*t),
          near.empty()
              ? "trajectories are `circle`, `tilted_circle`, `lemniscate`, `helix`, `line`, "
                "`waypoints` and `polynomial`"
              : "the closest trajectory is `" + near + "`");
    return false;
  }
  auto it = std::find(state_.trajectory_ids.begin(), state_.trajectory_ids.end(), t->trajectory);
  if (it == state_.trajectory_ids.end()) {
    state_.trajectory_ids.push_back(t->trajectory);
    state_.scenario->trajectories.push_back(*t->trajectory);
    it = state_.trajectory_ids.end() - 1;
  }
  f.trajectory = static_cast<int>(it - state_.trajectory_ids.begin());
  const Value* by = args.get("by");
  if (!by) return true;  // onboard
  static const std::vector<std::string> ways = {"onboard", "stream", "mpc"};
  if (by->kind != Value::Kind::Object ||
      std::find(ways.begin(), ways.end(), by->str) == ways.end()) {
    std::string near = by->kind == Value::Kind::Object ? closest_name(by->str, ways) : "";
    error(by->where,
          "`by` is `onboard`, `stream(rate: ..)` or `mpc(..)`, got " + describe_value(*by),
          near.empty() ? "" : "the closest known one is `" + near + "`");
    return false;
  }
  CallArgs how(diag_, by->str, by->fields, by->where);
  bool ok = true;
  if (by->str == "onboard") {
    f.by = Follow::By::Onboard;
  } else {
    f.by = by->str == "stream" ? Follow::By::Stream : Follow::By::Mpc;
    if (const Value* r = how.get("rate")) {
      auto q = ex_.quantity(*r, Dim::rate(), "`rate`");
      if (q && (*q < 1 || *q > 1000)) {
        error(r->where, "`rate` must be from 1 Hz to 1000 Hz", "write e.g. `rate: 100 Hz`");
        q.reset();
      }
      if (!q)
        ok = false;
      else
        f.rate_hz = *q;
    }
    if (by->str == "mpc") {
      if (const Value* h = how.get("horizon")) {
        auto q = ex_.quantity(*h, Dim::time(), "`horizon`");
        if (q && (*q <= 0 || *q > 60)) {
          error(h->where, "`horizon` must be above 0 s and at most 60 s",
                "write e.g. `horizon: 3 s`");
          q.reset();
        }
        if (!q)
          ok = false;
        else
          f.horizon_s = *q;
      }
      if (const Value* tau = how.get("tau")) {
        auto q = ex_.quantity(*tau, Dim::time(), "`tau`");
        if (q && (*q <= 0 || *q > 2)) {
          error(tau->where, "`tau` must be above 0 s and at most 2 s", "write e.g. `tau: 0.08 s`");
          q.reset();
        }
        if (!q)
          ok = false;
        else
          f.tau_s = *q;
      }
      if (const Value* of = how.get("offset_free")) {
        auto b = ex_.truth(*of, "`offset_free`");
        if (!b)
          ok = false;
        else
          f.offset_free = *b;
      }
      if (const Value* st = how.get("steps")) {
        auto n = ex_.whole_number(*st, "`steps`");
        if (n && (*n < 1 || *n > 200)) {
          error(st->where, "`steps` must be from 1 to 200", "write e.g. `steps: 20`");
          n.reset();
        }
        if (!n)
          ok = false;
        else
          f.steps = *n;
      }
    }
  }
  how.finish();
  return ok;
}

}  // namespace crazysim::dsl
