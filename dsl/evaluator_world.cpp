// The world the drones fly in, the radio profiles between them and the ground
// station, and how they learn their position.
#include "dsl/evaluator_world.h"

#include <algorithm>
#include <cmath>

#include "dsl/call_args.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

bool one_value(const ast::Stmt& s) {
  return s.main && s.clauses.empty() && !s.assign && !s.has_block;
}

}  // namespace

void WorldEvaluator::exec_world_setting(const ast::Stmt& s) {
  const std::string& k = s.keyword;
  WorldSpec& w = state_.scenario->world;
  if (k == "wind") {
    const ast::Clause* from = nullptr;
    for (const auto& c : s.clauses) {
      if (c.keyword == "from" && !from) {
        from = &c;
      } else {
        error(c.where, "unexpected `" + c.keyword + "` in `wind`",
              "write `wind 2 m/s from 270 deg`");
        return;
      }
    }
    if (!s.main || s.assign || s.has_block) {
      error(s.where, "`wind` needs a speed and a direction", "write `wind 2 m/s from 270 deg`");
      return;
    }
    Value v = ex_.eval(*s.main);
    if (!from) {
      if (v.kind == Value::Kind::Tuple) {
        if (auto vec = ex_.vector3(v, Dim::speed(), "`wind`")) w.wind_mps = *vec;
        return;
      }
      if (v.ok())
        error(s.main->where, "`wind` needs a direction",
              "write `wind 2 m/s from 270 deg` or a vector");
      return;
    }
    auto speed = ex_.quantity(v, Dim::speed(), "`wind`");
    auto dir = ex_.quantity(ex_.eval(*from->value), Dim::angle(), "the wind direction");
    if (!speed || !dir) return;
    if (*speed < 0 || *speed > 30) {
      error(s.main->where,
            "`wind` must be from 0 to 30 m/s, got " + format_quantity(*speed, Dim::speed()));
      return;
    }
    // A compass bearing the wind blows from (0 = from north, 90 = from east), x east, y north.
    w.wind_mps = {-*speed * std::sin(*dir), -*speed * std::cos(*dir), 0};
    return;
  }
  if (!one_value(s)) {
    error(s.where, "`" + k + "` takes one value");
    return;
  }
  if (k == "gravity") {
    auto g = ex_.quantity(ex_.eval(*s.main), Dim::acceleration(), "`gravity`");
    if (!g) return;
    if (*g <= 0 || *g > 30) {
      error(s.main->where, "`gravity` must be above 0 and at most 30 m/s^2",
            "write e.g. `gravity 9.81 m/s^2`");
      return;
    }
    w.gravity_mps2 = *g;
  } else if (k == "gusts") {
    auto g = ex_.quantity(ex_.eval(*s.main), Dim::speed(), "`gusts`");
    if (!g) return;
    if (*g < 0 || *g > 20) {
      error(s.main->where, "`gusts` must be from 0 to 20 m/s",
            "the standard deviation of the gust speed: e.g. `gusts 0.3 m/s`");
      return;
    }
    w.gust_mps = *g;
  } else if (k == "ground" || k == "sensor_noise") {
    auto word_value = ex_.word(*s.main, "`" + k + "`");
    if (!word_value) return;
    bool on;
    if (*word_value == "on" || *word_value == "true") {
      on = true;
    } else if (*word_value == "off" || *word_value == "false") {
      on = false;
    } else {
      error(s.main->where, "`" + k + "` is `on` or `off`, got `" + *word_value + "`",
            "write `" + k + " on` or `" + k + " off`");
      return;
    }
    (k == "ground" ? w.ground : w.sensor_noise) = on;
  } else if (k == "obstacle") {
    Value b = ex_.eval(*s.main);
    if (!b.ok()) return;
    if (b.kind == Value::Kind::Object && b.str == "box") {
      auto box = ex_.box(b, "obstacle box(min: (2, -1, 0) m, max: (2.5, 1, 1.5) m)");
      if (!box) return;
      Obstacle o = Obstacle::of(*box);
      o.where = s.where;
      w.obstacles.push_back(o);
    } else if (b.kind == Value::Kind::Object && b.str == "cylinder") {
      CallArgs args(diag_, "cylinder", b.fields, b.where);
      const Value* base = args.require("base", "(1, 0, 0) m");
      const Value* radius = args.require("radius", "0.2 m");
      const Value* height = args.require("height", "1.5 m");
      args.finish();
      auto c = base ? ex_.vector3(*base, Dim::length(), "`base`") : std::nullopt;
      auto r = radius ? ex_.quantity(*radius, Dim::length(), "`radius`") : std::nullopt;
      auto h = height ? ex_.quantity(*height, Dim::length(), "`height`") : std::nullopt;
      if (!c || !r || !h) return;
      if (!(*r > 0) || !(*h > 0)) {
        error(!(*r > 0) ? radius->where : height->where,
              "a cylinder needs a positive radius and height",
              "write e.g. `obstacle cylinder(base: (1, 0, 0) m, radius: 0.2 m, height: 1.5 m)`");
        return;
      }
      Obstacle o = Obstacle::of(Cylinder{*c, *r, *h});
      o.where = s.where;
      w.obstacles.push_back(o);
    } else {
      error(s.main->where,
            "`obstacle` needs a `box(min: .., max: ..)` or a `cylinder(base: .., radius: .., "
            "height: ..)`, got " +
                describe_value(b));
    }
  } else if (k == "room") {
    if (w.room) {
      error(s.where, "the room is already declared on line " + std::to_string(w.room_where.line),
            "a world has one room: its four walls and ceiling");
      return;
    }
    Value v = ex_.eval(*s.main);
    if (!v.ok()) return;
    std::optional<Box> room;
    const char* hint =
        "write `room (6, 4, 3) m` (centred on x = y = 0) or `room box(min: (-1, -2, "
        "0) m, max: (5, 2, 3) m)`";
    if (v.kind == Value::Kind::Tuple) {
      auto size = ex_.vector3(v, Dim::length(), "the room's size");
      if (!size) return;
      if (!(size->x > 0) || !(size->y > 0) || !(size->z > 0)) {
        error(s.main->where, "a room's size is positive on every axis", hint);
        return;
      }
      room = Box{{-size->x / 2, -size->y / 2, 0}, {size->x / 2, size->y / 2, size->z}};
    } else if (v.kind == Value::Kind::Object && v.str == "box") {
      room = ex_.box(v, hint);
      if (!room) return;
      if (room->min_m.z != 0) {
        error(s.main->where, "a room's floor is the ground: its `min` z must be 0 m", hint);
        return;
      }
    } else {
      error(s.main->where,
            "`room` needs its size or a `box(min: .., max: ..)`, got " + describe_value(v), hint);
      return;
    }
    w.room = room;
    w.room_where = s.where;
  }
}

void WorldEvaluator::exec_radio(const ast::Stmt& s) {
  if (!s.has_block || !s.clauses.empty() || s.assign) {
    error(s.where, "`radio` takes an optional name and a block", "write `radio { loss 1 % }`");
    return;
  }
  RadioProfile* profile = &state_.scenario->radios[0];
  if (s.main) {
    if (s.main->kind != ast::Expr::Kind::Name) {
      error(s.main->where, "a radio profile is named with a plain name",
            "write `radio slow { ... }`");
      return;
    }
    const std::string& name = s.main->text;
    for (const auto& r : state_.scenario->radios) {
      if (r.name == name) {
        error(s.main->where, "radio profile `" + name + "` is already declared on line " +
                                 std::to_string(r.where.line));
        return;
      }
    }
    RadioProfile r;
    r.name = name;
    r.where = s.main->where;
    state_.scenario->radios.push_back(r);
    profile = &state_.scenario->radios.back();
  } else {
    for (const auto& seen : state_.seen_settings) {
      if (seen.key == "radio") {
        error(s.where,
              "the default radio is already set on line " + std::to_string(seen.where.line),
              "merge the blocks, or name this profile: `radio slow { ... }`");
        return;
      }
    }
    state_.seen_settings.push_back({"radio", nullptr, s.where});
    profile->where = s.where;
  }
  // The block may add more profiles (it cannot: radio is top level), so the pointer is stable.
  RadioProfile* saved = block_.radio;
  block_.radio = profile;
  {
    Scopes::Block scope(scopes_);
    blocks_.exec_block(s.block, Context::Radio);
  }
  block_.radio = saved;
}

std::optional<LatencyModel> WorldEvaluator::latency_model(const ast::Expr& e) {
  Value v = ex_.eval(e);
  if (!v.ok()) return std::nullopt;
  LatencyModel m;
  auto nonneg = [&](const Value* x, const std::string& what) -> std::optional<double> {
    if (!x) return std::nullopt;
    auto t = ex_.quantity(*x, Dim::time(), what);
    if (t && (*t < 0 || *t > 10)) {
      error(x->where, what + " must be from 0 s to 10 s, got " + format_quantity(*t, Dim::time()));
      return std::nullopt;
    }
    return t;
  };
  if (v.kind == Value::Kind::Number) {
    auto t = nonneg(&v, "a latency");
    if (!t) return std::nullopt;
    m.kind = LatencyModel::Kind::Constant;
    m.a_s = *t;
    return m;
  }
  static const std::vector<std::string> models = {"constant", "uniform", "normal", "histogram"};
  if (v.kind != Value::Kind::Object ||
      std::find(models.begin(), models.end(), v.str) == models.end()) {
    std::string near = v.kind == Value::Kind::Object ? closest_name(v.str, models) : "";
    error(e.where, "a latency is a time or a model, got " + describe_value(v),
          near.empty() ? "write `8 ms`, `constant(8 ms)`, `uniform(low: 5 ms, high: 15 ms)` or "
                         "`normal(mean: 8 ms, stddev: 3 ms)`"
                       : "the closest known model is `" + near + "`");
    return std::nullopt;
  }
  CallArgs args(diag_, v.str, v.fields, v.where);
  bool ok = true;
  if (v.str == "constant") {
    const Value* x = args.positional(0);
    if (!x) x = args.require("value", "8 ms");
    auto t = nonneg(x, "the latency");
    ok = t.has_value();
    m.kind = LatencyModel::Kind::Constant;
    if (t) m.a_s = *t;
  } else if (v.str == "uniform") {
    auto lo = nonneg(args.require("low", "5 ms"), "`low`");
    auto hi = nonneg(args.require("high", "15 ms"), "`high`");
    ok = lo && hi;
    if (ok && *hi < *lo) {
      error(v.where, "`high` must not be below `low`");
      ok = false;
    }
    m.kind = LatencyModel::Kind::Uniform;
    if (ok) m.a_s = *lo, m.b_s = *hi;
  } else if (v.str == "normal") {
    auto mean = nonneg(args.require("mean", "8 ms"), "`mean`");
    auto sd = nonneg(args.require("stddev", "3 ms"), "`stddev`");
    ok = mean && sd;
    m.kind = LatencyModel::Kind::Normal;
    if (ok) m.a_s = *mean, m.b_s = *sd;
  } else {  // histogram
    const Value* list = args.positional(0);
    m.kind = LatencyModel::Kind::Histogram;
    if (!list || list->kind != Value::Kind::List || list->items.empty()) {
      error(list ? list->where : v.where, "`histogram` needs a list of (latency, weight) pairs",
            "write `histogram([(5 ms, 3), (20 ms, 1)])`");
      ok = false;
    } else {
      double total = 0;
      for (const auto& item : list->items) {
        if (item.kind != Value::Kind::Tuple || item.items.size() != 2) {
          error(item.where, "a histogram entry is a pair (latency, weight)", "write `(5 ms, 3)`");
          ok = false;
          break;
        }
        auto t = nonneg(&item.items[0], "a histogram latency");
        auto wgt = ex_.quantity(item.items[1], Dim::none(), "a histogram weight");
        if (!t || !wgt) {
          ok = false;
          break;
        }
        if (*wgt < 0) {
          error(item.where, "a histogram weight cannot be negative");
          ok = false;
          break;
        }
        total += *wgt;
        m.histogram.push_back({*t, *wgt});
      }
      if (ok && total <= 0) {
        error(list->where, "the histogram weights sum to zero");
        ok = false;
      }
      // Bins: `bin:` wide, else as wide as the entries' smallest spacing (a recording's
      // bins are equal); one entry alone is an exact value.
      if (const Value* bin = args.get("bin")) {
        auto w = nonneg(bin, "`bin`");
        if (!w) ok = false;
        if (w) m.histogram_bin_s = *w;
      } else if (ok) {
        std::vector<double> at;
        for (const auto& [t, w] : m.histogram) at.push_back(t);
        std::sort(at.begin(), at.end());
        double gap = 0;
        for (std::size_t i = 1; i < at.size(); ++i)
          if (at[i] > at[i - 1] && (gap == 0 || at[i] - at[i - 1] < gap)) gap = at[i] - at[i - 1];
        m.histogram_bin_s = gap;
      }
    }
  }
  args.finish();
  if (!ok) return std::nullopt;
  return m;
}

void WorldEvaluator::exec_radio_setting(const ast::Stmt& s, RadioProfile& r) {
  const std::string& k = s.keyword;
  if (k == "outage") {
    const ast::Clause *from = nullptr, *to = nullptr;
    for (const auto& c : s.clauses)
      (c.keyword == "from" ? from : c.keyword == "to" ? to : from) = &c;
    if (s.main || !from || !to || s.clauses.size() != 2 || s.assign || s.has_block) {
      error(s.where, "`outage` needs `from` and `to`", "write `outage from 5 s to 7 s`");
      return;
    }
    auto a = ex_.time_value(ex_.eval(*from->value), "the start of the outage");
    auto b = ex_.time_value(ex_.eval(*to->value), "the end of the outage");
    if (!a || !b) return;
    if (*b <= *a) {
      error(to->value->where, "the outage ends before it starts",
            "write the earlier time first: e.g. `outage from 10 s to 12 s`");
      return;
    }
    state_.time_checks.push_back({*a, from->value->where, diag_.file_ptr(), "the outage"});
    r.outages.push_back({*a, *b});
    return;
  }
  if (!one_value(s)) {
    error(s.where, "`" + k + "` takes one value");
    return;
  }
  if (k == "latency" || k == "uplink_latency" || k == "downlink_latency") {
    auto m = latency_model(*s.main);
    if (!m) return;
    if (k != "downlink_latency") r.uplink = *m;
    if (k != "uplink_latency") r.downlink = *m;
  } else if (k == "loss") {
    auto p = ex_.quantity(ex_.eval(*s.main), Dim::none(), "`loss`");
    if (!p) return;
    if (*p < 0 || *p > 1) {
      error(s.main->where,
            "`loss` is a probability from 0 % to 100 %, got " +
                format_quantity(*p * 100, Dim::none()) + " %",
            "write e.g. `loss 2 %`");
      return;
    }
    r.loss = *p;
  } else if (k == "retries") {
    auto n = ex_.whole_number(ex_.eval(*s.main), "`retries`");
    if (!n) return;
    if (*n < 0 || *n > 100) {
      error(s.main->where, "`retries` must be from 0 to 100", "write e.g. `retries 10`");
      return;
    }
    r.retries = *n;
  } else if (k == "retry_interval") {
    auto t = ex_.quantity(ex_.eval(*s.main), Dim::time(), "`retry_interval`");
    if (!t) return;
    if (*t <= 0 || *t > 1) {
      error(s.main->where, "`retry_interval` must be above 0 s and at most 1 s",
            "write e.g. `retry_interval 1 ms`");
      return;
    }
    r.retry_interval_s = *t;
  } else if (k == "bandwidth") {
    auto b = ex_.quantity(ex_.eval(*s.main), Dim::rate(), "`bandwidth`");
    if (!b) return;
    if (*b < 0) {
      error(s.main->where, "`bandwidth` cannot be negative",
            "write e.g. `bandwidth 1000 packets/s`, or 0 for no contention");
      return;
    }
    r.bandwidth_pps = *b;
  } else if (k == "drones_per_radio") {
    auto n = ex_.whole_number(ex_.eval(*s.main), "`drones_per_radio`");
    if (!n) return;
    if (*n < 1 || *n > 256) {
      // The packed localization id (the last byte of the radio address) tells at most 256
      // drones of one radio apart (runtime/radio/radio.h).
      error(s.main->where, "`drones_per_radio` must be from 1 to 256, got " + std::to_string(*n),
            "one radio addresses at most 256 drones (8-bit ids); leave `drones_per_radio` out "
            "and a larger fleet is split evenly across as few radios as it needs");
      return;
    }
    r.drones_per_radio = *n;
  }
}

void WorldEvaluator::exec_positioning(const ast::Stmt& s, PositioningSpec& p) {
  std::string kind;
  if (s.keyword == "mocap") {
    if (s.main || !s.clauses.empty() || s.assign) {
      error(s.where, "`mocap` takes a block", "write `mocap { rate 100 Hz; noise 1 mm }`");
      return;
    }
    kind = "mocap";
  } else {
    if (!s.main || !s.clauses.empty() || s.assign) {
      error(s.where, "`positioning` needs a kind", "write `positioning perfect`");
      return;
    }
    auto w = ex_.word(*s.main, "`positioning`");
    if (!w) return;
    static const std::vector<std::string> kinds = {"mocap", "perfect", "flowdeck", "none"};
    if (std::find(kinds.begin(), kinds.end(), *w) == kinds.end()) {
      std::string near = closest_name(*w, kinds);
      error(
          s.main->where, "unknown positioning `" + *w + "`",
          near.empty() ? "choose " + list_names(kinds) : "the closest known one is `" + near + "`");
      return;
    }
    kind = *w;
    if (s.has_block && kind != "mocap") {
      error(s.where, "only `mocap` positioning takes a block",
            "remove the block, or write `mocap { rate 100 Hz }`");
      return;
    }
  }
  p.kind = kind == "mocap"      ? PositioningSpec::Kind::Mocap
           : kind == "perfect"  ? PositioningSpec::Kind::Perfect
           : kind == "flowdeck" ? PositioningSpec::Kind::FlowDeck
                                : PositioningSpec::Kind::None;
  if (!s.has_block) return;
  PositioningSpec* saved = block_.positioning;
  block_.positioning = &p;
  {
    Scopes::Block scope(scopes_);
    blocks_.exec_block(s.block, Context::Mocap);
  }
  block_.positioning = saved;
}

void WorldEvaluator::exec_mocap_setting(const ast::Stmt& s, PositioningSpec& p) {
  const std::string& k = s.keyword;
  if (!one_value(s)) {
    error(s.where, "`" + k + "` takes one value");
    return;
  }
  if (k == "rate") {
    auto r = ex_.quantity(ex_.eval(*s.main), Dim::rate(), "`rate`");
    if (!r) return;
    if (*r < 1 || *r > 1000) {
      error(s.main->where,
            "`rate` must be from 1 Hz to 1000 Hz, got " + format_quantity(*r, Dim::rate()));
      return;
    }
    p.rate_hz = *r;
  } else if (k == "noise") {
    auto n = ex_.quantity(ex_.eval(*s.main), Dim::length(), "`noise`");
    if (!n) return;
    if (*n < 0 || *n > 1) {
      error(s.main->where, "`noise` must be from 0 m to 1 m", "write e.g. `noise 0.5 mm`");
      return;
    }
    p.noise_m = *n;
  } else if (k == "latency") {
    auto t = ex_.quantity(ex_.eval(*s.main), Dim::time(), "`latency`");
    if (!t) return;
    if (*t < 0 || *t > 1) {
      error(s.main->where, "`latency` must be from 0 s to 1 s", "write e.g. `latency 4 ms`");
      return;
    }
    p.latency_s = *t;
  } else if (k == "send") {
    auto w = ex_.word(*s.main, "`send`");
    if (!w) return;
    if (*w != "pose" && *w != "position") {
      error(s.main->where, "`send` is `pose` or `position`, got `" + *w + "`",
            "write `send pose` (EXT_POSE) or `send position` (EXT_POSITION)");
      return;
    }
    p.send_pose = *w == "pose";
  }
}

}  // namespace crazysim::dsl
