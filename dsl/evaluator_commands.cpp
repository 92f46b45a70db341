// Commands at a time: what the ground station tells the drones, as cflib would.
#include <cmath>

#include "dsl/call_args.h"
#include "dsl/evaluator.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

const std::vector<std::string>& command_names() {
  static const std::vector<std::string> names = {"takeoff", "land",     "go_to",   "stop",
                                                 "hover",   "velocity", "follow",  "set",
                                                 "fault",   "kill",     "battery", "radio_outage"};
  return names;
}

}  // namespace

void Evaluator::exec_command(const ast::Stmt& s) {
  const ast::Expr& call = *s.call;
  const ast::Expr& callee = call.kind == ast::Expr::Kind::Call ? *call.items[0] : call;
  if (callee.kind != ast::Expr::Kind::Member) {
    error(callee.where, "a command is sent to drones: write `target.command(...)`",
          "e.g. `cf1.land(duration: 2 s)`");
    return;
  }
  const std::string& name = callee.text;
  Value target = eval(*callee.items[0]);
  auto targets = drones(target, "a command");
  if (std::find(command_names().begin(), command_names().end(), name) == command_names().end()) {
    std::string near = closest_name(name, command_names());
    error(callee.text_where, "unknown command `" + name + "`",
          near.empty() ? "commands are " + list_names(command_names(), 20)
                       : "the closest known command is `" + near + "`");
    return;
  }
  // Arguments are evaluated even when the target is broken, to report their errors too.
  std::vector<Value::Field> fields;
  bool args_ok = true;
  if (call.kind == ast::Expr::Kind::Call) {
    for (const auto& a : call.args) {
      // `by: onboard` names a way to follow, not a value.
      bool word =
          a.name == "by" && a.value->kind == ast::Expr::Kind::Name && !lookup(a.value->text);
      Value v;
      if (word) {
        v.kind = Value::Kind::Object;
        v.str = a.value->text;
        v.where = a.value->where;
      } else {
        v = eval(*a.value);
      }
      args_ok = args_ok && v.ok();
      fields.push_back({a.name, a.name_where, std::make_shared<Value>(std::move(v))});
    }
  }
  if (!args_ok) return;
  Command cmd;
  cmd.time = *now_;
  cmd.targets = targets.value_or(DroneSet{});
  cmd.broadcast = s.broadcast;
  cmd.where = s.where;
  SourceRange where = call.where;

  if (name == "set") {
    auto param = text(eval(*s.param), "a parameter name");
    auto value = quantity(eval(*s.assign), Dim::none(), "a parameter value");
    if (!param || !value) return;
    if (param->find('.') == std::string::npos || param->front() == '.' || param->back() == '.') {
      error(s.param->where, "`" + *param + "` is not a firmware parameter name",
            "parameters are named `group.name`, e.g. \"posCtlPid.xKp\"");
      return;
    }
    if (s.broadcast) {
      error(s.where, "parameters are set per drone, not broadcast", "remove `broadcast`");
      return;
    }
    cmd.body = SetParam{*param, *value};
    if (targets) scenario_->timeline.push_back(cmd);
    return;
  }

  CallArgs args(*this, name, fields, where);
  auto positive_time = [&](const char* key, double fallback) -> std::optional<double> {
    const Value* v = args.get(key);
    if (!v) return fallback;
    auto t = quantity(*v, Dim::time(), "`" + std::string(key) + "`");
    if (t && *t <= 0) {
      error(v->where,
            "`" + std::string(key) + "` must be positive, got " + format_quantity(*t, Dim::time()));
      return std::nullopt;
    }
    return t;
  };
  auto until = [&](bool required) -> std::optional<SimTime> {
    const Value* v = required ? args.require("until", "10 s") : args.get("until");
    if (!v) return required ? std::nullopt : std::optional<SimTime>(0);
    auto t = time_value(*v, "`until`");
    if (!t) return std::nullopt;
    if (*t <= *now_) {
      error(v->where, "`until` must be after the command's time (" +
                          format_quantity(time_to_seconds(*now_), Dim::time()) + ")");
      return std::nullopt;
    }
    time_checks_.push_back({*t, v->where, file_, "`until`"});
    return t;
  };
  auto rate = [&](double fallback) -> std::optional<double> {
    const Value* v = args.get("rate");
    if (!v) return fallback;
    auto r = quantity(*v, Dim::rate(), "`rate`");
    if (r && (*r < 1 || *r > 1000)) {
      error(v->where,
            "`rate` must be from 1 Hz to 1000 Hz, got " + format_quantity(*r, Dim::rate()));
      return std::nullopt;
    }
    return r;
  };
  auto no_broadcast = [&]() {
    if (!s.broadcast) return true;
    error(s.where, "`" + name + "` cannot be broadcast", "remove `broadcast`");
    return false;
  };

  if (name == "takeoff" || name == "land") {
    bool takeoff = name == "takeoff";
    double height = takeoff ? 1.0 : 0.0;
    if (const Value* h = args.get("height")) {
      auto v = quantity(*h, Dim::length(), "`height`");
      if (!v) return;
      if (*v < 0 || (takeoff && *v <= 0) || *v > 10) {
        error(h->where, std::string("`height` must be ") + (takeoff ? "above 0 m" : "from 0 m") +
                            " and at most 10 m, got " + format_quantity(*v, Dim::length()));
        return;
      }
      height = *v;
    }
    const Value* vel = args.get("velocity");
    const Value* dur = args.get("duration");
    if (vel && dur) {
      error(vel->where, "give `duration` or `velocity`, not both", "remove one of them");
      return;
    }
    std::optional<double> velocity;
    if (vel) {
      velocity = quantity(*vel, Dim::speed(), "`velocity`");
      if (!velocity) return;
      if (*velocity <= 0) {
        error(vel->where, "`velocity` must be positive");
        return;
      }
    }
    auto duration = positive_time("duration", 2.0);
    args.finish();
    if (!duration) return;
    if (takeoff)
      cmd.body = Takeoff{height, *duration, velocity};
    else
      cmd.body = Land{height, *duration, velocity};
  } else if (name == "go_to") {
    const Value* p = args.require("position", "(0, 0, 1) m");
    std::optional<Vec3> pos = p ? vector3(*p, Dim::length(), "`position`") : std::nullopt;
    GoTo g;
    if (const Value* y = args.get("yaw")) {
      auto v = quantity(*y, Dim::angle(), "`yaw`");
      if (!v) return;
      g.yaw_rad = *v;
    }
    auto duration = positive_time("duration", 2.0);
    for (const char* flag : {"relative", "linear"}) {
      if (const Value* f = args.get(flag)) {
        auto b = truth(*f, "`" + std::string(flag) + "`");
        if (!b) return;
        (std::string(flag) == "relative" ? g.relative : g.linear) = *b;
      }
    }
    args.finish();
    if (!pos || !duration) return;
    if (!g.relative && pos->z < 0) {
      error(p->where, "`position` is below the ground (z < 0)");
      return;
    }
    g.position_m = *pos;
    g.duration_s = *duration;
    cmd.body = g;
  } else if (name == "stop") {
    args.finish();
    cmd.body = Stop{};
  } else if (name == "hover") {
    Hover h;
    if (const Value* v = args.get("velocity")) {
      auto vv = vector3(*v, Dim::speed(), "`velocity`");
      if (!vv) return;
      h.velocity_mps = *vv;
    }
    const Value* z = args.require("z", "1 m");
    auto zz = z ? quantity(*z, Dim::length(), "`z`") : std::nullopt;
    if (zz && (*zz <= 0 || *zz > 10)) {
      error(z->where, "`z` must be above 0 m and at most 10 m");
      zz.reset();
    }
    if (const Value* y = args.get("yaw_rate")) {
      auto v = quantity(*y, Dim::angular_rate(), "`yaw_rate`");
      if (!v) return;
      h.yaw_rate_rps = *v;
    }
    auto r = rate(10);
    auto u = until(true);
    args.finish();
    if (!zz || !r || !u || !no_broadcast()) return;
    h.z_m = *zz;
    h.rate_hz = *r;
    h.until = *u;
    cmd.body = h;
  } else if (name == "velocity") {
    Velocity v;
    const Value* vel = args.positional(0);
    if (!vel) vel = args.require("velocity", "(0.5, 0, 0) m/s");
    auto vv = vel ? vector3(*vel, Dim::speed(), "`velocity`") : std::nullopt;
    if (const Value* y = args.get("yaw_rate")) {
      auto yr = quantity(*y, Dim::angular_rate(), "`yaw_rate`");
      if (!yr) return;
      v.yaw_rate_rps = *yr;
    }
    auto r = rate(10);
    auto u = until(true);
    args.finish();
    if (!vv || !r || !u || !no_broadcast()) return;
    v.velocity_mps = *vv;
    v.rate_hz = *r;
    v.until = *u;
    cmd.body = v;
  } else if (name == "follow") {
    Follow f;
    if (!build_follow(args, f, *now_)) return;
    auto u = until(false);
    args.finish();
    if (!u) return;
    f.until = *u;
    cmd.body = f;
  } else if (name == "fault") {
    Fault f;
    f.kind = Fault::Kind::Motor;
    const Value* m = args.require("motor", "2");
    auto motor = m ? whole_number(*m, "`motor`") : std::nullopt;
    if (motor && (*motor < 1 || *motor > 4)) {
      error(m->where, "`motor` must be 1 to 4 (M1..M4), got " + std::to_string(*motor));
      motor.reset();
    }
    const Value* t = args.require("thrust", "50 %");
    auto share = t ? quantity(*t, Dim::none(), "`thrust`") : std::nullopt;
    if (share && (*share < 0 || *share > 1)) {
      error(t->where, "`thrust` must be from 0 % to 100 %");
      share.reset();
    }
    args.finish();
    if (!motor || !share || !no_broadcast()) return;
    f.motor = *motor;
    f.thrust_share = *share;
    cmd.body = f;
  } else if (name == "battery") {
    Fault f;
    f.kind = Fault::Kind::Battery;
    const Value* v = args.require("voltage", "3.3 V");
    auto volts = v ? quantity(*v, Dim::voltage(), "`voltage`") : std::nullopt;
    if (volts && (*volts < 2.5 || *volts > 4.5)) {
      error(v->where, "`voltage` must be from 2.5 V to 4.5 V, got " +
                          format_quantity(*volts, Dim::voltage()));
      volts.reset();
    }
    args.finish();
    if (!volts || !no_broadcast()) return;
    f.voltage_v = *volts;
    cmd.body = f;
  } else if (name == "radio_outage") {
    Fault f;
    f.kind = Fault::Kind::RadioOutage;
    const Value* v = args.require("for", "2 s");
    auto d = v ? quantity(*v, Dim::time(), "`for`") : std::nullopt;
    if (d && *d <= 0) {
      error(v->where, "`for` must be positive");
      d.reset();
    }
    args.finish();
    if (!d || !no_broadcast()) return;
    f.duration_s = *d;
    cmd.body = f;
  } else if (name == "kill") {
    Fault f;
    f.kind = Fault::Kind::Kill;
    args.finish();
    if (!no_broadcast()) return;
    cmd.body = f;
  }
  // A broken target was reported; the command was still checked, but is not kept.
  if (targets) scenario_->timeline.push_back(cmd);
}

}  // namespace crazysim::dsl
