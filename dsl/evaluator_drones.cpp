// Drones and fleets: where they start and how each is built and configured.
#include "dsl/evaluator_drones.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <type_traits>

#include "dsl/call_args.h"
#include "dsl/names.h"

namespace crazysim::dsl {

bool DroneEvaluator::check_new_name(const std::string& name, SourceRange where, const char* what) {
  if (is_unit_name(name) || name == "all" || name == "true" || name == "false" || name == "pi") {
    error(where,
          "`" + name + "` is " + (is_unit_name(name) ? "a unit" : "reserved") +
              " and cannot name a " + what,
          "pick another name");
    return false;
  }
  auto it = state_.drone_names.find(name);
  if (it != state_.drone_names.end()) {
    error(where, "`" + name + "` is already declared on line " + std::to_string(it->second.line),
          "give each drone and fleet its own name");
    return false;
  }
  if (scopes_.lookup(name)) {
    error(where, "`" + name + "` already names a value", "pick another name");
    return false;
  }
  return true;
}

bool DroneEvaluator::check_spacing(Vec3 p, SourceRange where, const std::string& what) {
  for (const auto& other : state_.scenario->drones) {
    double dx = p.x - other.position_m.x, dy = p.y - other.position_m.y,
           dz = p.z - other.position_m.z;
    double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (d < 0.1) {
      error(where,
            what + " starts " + format_quantity(d, Dim::length()) + " from `" + other.name +
                "` (declared on line " + std::to_string(other.where.line) + "), closer than 0.1 m",
            "drones that start this close collide on the ground; space them further apart");
      return false;
    }
  }
  return true;
}

int DroneEvaluator::add_drone(const std::string& name, Vec3 position, SourceRange where) {
  if (static_cast<int>(state_.scenario->drones.size()) >= diag_.limits().max_drones) {
    error(where, "more than " + std::to_string(diag_.limits().max_drones) + " drones",
          "a scenario holds at most " + std::to_string(diag_.limits().max_drones) + " drones");
    return -1;
  }
  DroneSpec d;
  d.name = name;
  d.position_m = position;
  d.where = where;
  state_.scenario->drones.push_back(d);
  state_.drone_names[name] = where;
  return static_cast<int>(state_.scenario->drones.size()) - 1;
}

void DroneEvaluator::exec_drone(const ast::Stmt& s) {
  if (!s.main || s.main->kind != ast::Expr::Kind::Name) {
    error(s.main ? s.main->where : s.where, "`drone` needs a name",
          "write `drone cf1 at (0, 0, 0) m`");
    return;
  }
  const ast::Clause* at = nullptr;
  for (const auto& c : s.clauses) {
    if (c.keyword == "at" && !at) {
      at = &c;
    } else {
      error(c.where, "unexpected `" + c.keyword + "` in `drone`",
            "write `drone cf1 at (0, 0, 0) m`");
      return;
    }
  }
  if (s.assign) {
    error(s.assign_where, "a drone is placed with `at`, not `=`",
          "write `drone " + s.main->text + " at (0, 0, 0) m`");
    return;
  }
  if (!at) {
    error(s.main->where, "`drone " + s.main->text + "` needs a position",
          "write `drone " + s.main->text + " at (0, 0, 0) m`");
    return;
  }
  const std::string& name = s.main->text;
  if (!check_new_name(name, s.main->where, "drone")) return;
  auto pos = ex_.vector3(ex_.eval(*at->value), Dim::length(), "a drone position");
  if (!pos) {
    state_.drone_names[name] = s.main->where;  // later uses of the name stay silent
    return;
  }
  if (pos->z < 0) {
    error(at->value->where, "a drone cannot start below the ground (z < 0)", "use z >= 0");
    return;
  }
  if (!check_spacing(*pos, at->value->where, "`" + name + "`")) {
    state_.drone_names[name] = s.main->where;
    return;
  }
  int index = add_drone(name, *pos, s.main->where);
  if (index < 0 || !s.has_block) return;
  auto saved = block_.drones;
  block_.drones = {index};
  {
    Scopes::Block scope(scopes_);
    blocks_.exec_block(s.block, Context::Drone);
  }
  block_.drones = saved;
}

void DroneEvaluator::exec_fleet(const ast::Stmt& s) {
  if (!s.main || s.main->kind != ast::Expr::Kind::Name || !s.assign || !s.clauses.empty()) {
    error(s.main ? s.main->where : s.where, "`fleet` needs a name and a layout",
          "write `fleet cf = grid(rows: 2, cols: 2, spacing: 1 m)`");
    return;
  }
  const std::string& name = s.main->text;
  if (!check_new_name(name, s.main->where, "fleet")) return;
  state_.drone_names[name] = s.main->where;
  Value layout = ex_.eval(*s.assign);
  if (!layout.ok()) return;
  static const std::vector<std::string> layouts = {"grid", "line", "ring", "points"};
  if (layout.kind != Value::Kind::Object ||
      std::find(layouts.begin(), layouts.end(), layout.str) == layouts.end()) {
    std::string near = layout.kind == Value::Kind::Object ? closest_name(layout.str, layouts) : "";
    error(s.assign->where, "a fleet needs a layout, got " + describe_value(layout),
          near.empty() ? "layouts are " + list_names(layouts)
                       : "the closest layout is `" + near + "`");
    return;
  }
  CallArgs args(diag_, layout.str, layout.fields, layout.where);
  std::vector<Vec3> positions;
  Vec3 origin;
  auto read_origin = [&](const char* key) {
    if (const Value* o = args.get(key)) {
      auto v = ex_.vector3(*o, Dim::length(), "`" + std::string(key) + "`");
      if (!v) return false;
      origin = *v;
    }
    return true;
  };
  auto count_arg = [&](const char* key, const char* example) -> std::optional<int> {
    const Value* v = args.require(key, example);
    if (!v) return std::nullopt;
    auto n = ex_.whole_number(*v, "`" + std::string(key) + "`");
    if (!n) return std::nullopt;
    if (*n < 1 || *n > diag_.limits().max_drones) {
      error(v->where,
            "`" + std::string(key) + "` must be from 1 to " +
                std::to_string(diag_.limits().max_drones) + ", got " + std::to_string(*n),
            "write e.g. `" + std::string(key) + ": " + std::string(example) + "`");
      return std::nullopt;
    }
    return n;
  };
  auto length_arg = [&](const char* key, const char* example) -> std::optional<double> {
    const Value* v = args.require(key, example);
    if (!v) return std::nullopt;
    auto d = ex_.quantity(*v, Dim::length(), "`" + std::string(key) + "`");
    if (d && *d <= 0) {
      error(v->where, "`" + std::string(key) + "` must be positive",
            "write e.g. `" + std::string(key) + ": " + std::string(example) + "`");
      return std::nullopt;
    }
    return d;
  };
  bool ok = true;
  if (layout.str == "grid") {
    auto rows = count_arg("rows", "4");
    auto cols = count_arg("cols", "4");
    auto spacing = length_arg("spacing", "1 m");
    ok = read_origin("origin") && rows && cols && spacing;
    if (ok && static_cast<long>(*rows) * *cols > diag_.limits().max_drones) {
      error(layout.where, "the grid holds " + std::to_string(static_cast<long>(*rows) * *cols) +
                              " drones, more than " + std::to_string(diag_.limits().max_drones));
      ok = false;
    }
    if (ok)
      for (int r = 0; r < *rows; ++r)
        for (int c = 0; c < *cols; ++c)
          positions.push_back({origin.x + c * *spacing, origin.y + r * *spacing, origin.z});
  } else if (layout.str == "line") {
    auto count = count_arg("count", "4");
    auto spacing = length_arg("spacing", "1 m");
    Vec3 dir{1, 0, 0};
    if (const Value* d = args.get("direction")) {
      auto v = ex_.vector3(*d, Dim::none(), "`direction`");
      double n = v ? std::sqrt(v->x * v->x + v->y * v->y + v->z * v->z) : 0;
      if (v && n == 0)
        error(d->where, "`direction` cannot be zero", "write e.g. `direction: (1, 0, 0)`");
      if (!v || n == 0) ok = false;
      if (ok) dir = {v->x / n, v->y / n, v->z / n};
    }
    ok = read_origin("origin") && ok && count && spacing;
    if (ok)
      for (int i = 0; i < *count; ++i)
        positions.push_back({origin.x + i * *spacing * dir.x, origin.y + i * *spacing * dir.y,
                             origin.z + i * *spacing * dir.z});
  } else if (layout.str == "ring") {
    auto count = count_arg("count", "8");
    auto radius = length_arg("radius", "1 m");
    ok = read_origin("center") && count && radius;
    if (ok)
      for (int i = 0; i < *count; ++i) {
        double a = 2 * kPi * i / *count;
        positions.push_back(
            {origin.x + *radius * std::cos(a), origin.y + *radius * std::sin(a), origin.z});
      }
  } else {  // points
    const Value* list = args.positional(0);
    if (!list) list = args.get("positions");
    if (!list) {
      error(layout.where, "`points` needs a list of positions",
            "write `points([(0, 0, 0) m, (1, 0, 0) m])`");
      ok = false;
    } else if (list->kind != Value::Kind::List || list->items.empty()) {
      error(list->where,
            "`points` needs a non-empty list of positions, got " + describe_value(*list),
            "write `points([(0, 0, 0) m, (1, 0, 0) m])`");
      ok = false;
    } else {
      for (const auto& item : list->items) {
        auto p = ex_.vector3(item, Dim::length(), "a fleet position");
        if (!p) {
          ok = false;
          break;
        }
        positions.push_back(*p);
      }
    }
  }
  args.finish();
  if (!ok) return;
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!check_spacing(positions[i], s.assign->where,
                       "member " + std::to_string(i + 1) + " of `" + name + "`"))
      return;
  FleetSpec fleet;
  fleet.name = name;
  fleet.where = s.main->where;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (positions[i].z < 0) {
      error(s.assign->where,
            "fleet member " + std::to_string(i + 1) + " starts below the ground (z < 0)");
      return;
    }
    std::string member = name + std::to_string(i + 1);
    auto taken = state_.drone_names.find(member);
    if (taken != state_.drone_names.end()) {
      error(s.main->where,
            "fleet `" + name + "` names its members " + name + "1, " + name + "2, ...: `" + member +
                "` is already declared on line " + std::to_string(taken->second.line),
            "give the fleet another name");
      return;
    }
    if (!check_new_name(member, s.main->where, "drone")) return;
    int index = add_drone(member, positions[i], s.main->where);
    if (index < 0) return;
    fleet.members.push_back(index);
  }
  // Members too close to each other collide on the ground.
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      double dx = positions[i].x - positions[j].x, dy = positions[i].y - positions[j].y,
             dz = positions[i].z - positions[j].z;
      if (dx * dx + dy * dy + dz * dz < 0.1 * 0.1) {
        error(s.assign->where,
              "members " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " of `" +
                  name + "` start closer than 0.1 m",
              "space them further apart");
        return;
      }
    }
  state_.scenario->fleets.push_back(fleet);
  if (!s.has_block) return;
  auto saved = block_.drones;
  block_.drones = fleet.members;
  {
    Scopes::Block scope(scopes_);
    blocks_.exec_block(s.block, Context::Fleet);
  }
  block_.drones = saved;
}

void DroneEvaluator::exec_drone_setting(const ast::Stmt& s) {
  const std::string& k = s.keyword;
  if (k == "mocap" || k == "positioning") {
    PositioningSpec p = state_.scenario->positioning;
    world_.exec_positioning(s, p);
    for (int d : block_.drones) state_.scenario->drones[d].positioning = p;
    return;
  }
  if (k == "app") {
    if (!s.main || s.main->kind != ast::Expr::Kind::String || !s.clauses.empty() || s.assign ||
        s.has_block) {
      error(s.main ? s.main->where : s.where, "`app` needs the app's folder in quotes",
            "write `app \"apps/my_controller\"` (relative to this file)");
      return;
    }
    if (s.main->text.empty()) {
      error(s.main->where, "`app` needs a folder name", "write `app \"apps/my_controller\"`");
      return;
    }
    AppSpec app;
    app.written = s.main->text;
    app.file = diag_.file().name();
    app.where = s.main->where;
    const std::filesystem::path p(app.written);
    app.path =
        p.is_absolute()
            ? p.lexically_normal().string()
            : (std::filesystem::path(app.file).parent_path() / p).lexically_normal().string();
    for (int d : block_.drones) state_.scenario->drones[d].app = app;
    return;
  }
  if (k == "firmware") {
    if (!s.main || s.main->kind != ast::Expr::Kind::String || !s.clauses.empty() || s.assign ||
        s.has_block) {
      error(s.main ? s.main->where : s.where, "`firmware` needs the checkout's folder in quotes",
            "write `firmware \"path/to/crazyflie-firmware\"` (relative to this file)");
      return;
    }
    if (s.main->text.empty()) {
      error(s.main->where, "`firmware` needs a folder name",
            "write `firmware \"path/to/crazyflie-firmware\"`");
      return;
    }
    FirmwareSpec f;
    f.written = s.main->text;
    f.file = diag_.file().name();
    f.where = s.main->where;
    const std::filesystem::path p(f.written);
    f.path = p.is_absolute()
                 ? p.lexically_normal().string()
                 : (std::filesystem::path(f.file).parent_path() / p).lexically_normal().string();
    for (int d : block_.drones) state_.scenario->drones[d].firmware = f;
    return;
  }
  if (k == "config") {
    if (!s.main || s.main->kind != ast::Expr::Kind::String || s.main->text.empty() ||
        !s.clauses.empty() || s.assign || s.has_block) {
      error(s.main ? s.main->where : s.where, "`config` needs a Kconfig file in quotes",
            "write `config \"bolt_defconfig\"` (a file of the checkout's configs/, or a path)");
      return;
    }
    for (int d : block_.drones) {
      FirmwareConfig& c = state_.scenario->drones[d].firmware_config;
      c.config = s.main->text;
      c.config_where = s.main->where;
      if (c.file.empty()) c.file = diag_.file().name();
    }
    return;
  }
  if (k == "set") {
    const bool name_ok = s.main && s.main->kind == ast::Expr::Kind::Name &&
                         s.main->text.rfind("CONFIG_", 0) == 0 && s.main->text.size() > 7;
    const ast::Expr* v = s.assign.get();
    const bool value_ok =
        v && (v->kind == ast::Expr::Kind::Name || v->kind == ast::Expr::Kind::String ||
              (v->kind == ast::Expr::Kind::Number && !v->unit));
    if (!name_ok || !value_ok || !s.clauses.empty() || s.has_block) {
      error(s.main ? s.main->where : s.where, "`set` needs a Kconfig symbol and its value",
            "write `set CONFIG_ESTIMATOR_UKF_ENABLE = y` (y, n, a number or \"text\")");
      return;
    }
    std::string value = v->text;
    if (v->kind == ast::Expr::Kind::String) value = "\"" + v->text + "\"";
    if (v->kind == ast::Expr::Kind::Number) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", v->number);
      value = text;
    }
    for (int d : block_.drones) {
      FirmwareConfig& c = state_.scenario->drones[d].firmware_config;
      c.set.push_back(s.main->text + "=" + value);
      c.set_where.push_back(s.main->where);
      if (c.file.empty()) c.file = diag_.file().name();
    }
    return;
  }
  if (k == "param" || k == "stored") {
    if (!s.main || !s.assign || !s.clauses.empty() || s.has_block) {
      error(s.where, "`" + k + "` needs a name and a value",
            k == "param" ? "write `param \"posCtlPid.xKp\" = 2.5`"
                         : "write `stored \"pm.lowVoltage\" = 3.3`");
      return;
    }
    auto name = ex_.text(ex_.eval(*s.main), "a parameter name");
    if (!name) return;
    static const std::regex form("[A-Za-z_][A-Za-z0-9_]*\\.[A-Za-z_][A-Za-z0-9_]*");
    if (!std::regex_match(*name, form)) {
      error(s.main->where, "`" + *name + "` is not a firmware parameter name",
            "parameters are named `group.name`, e.g. \"posCtlPid.xKp\"");
      return;
    }
    auto value = ex_.quantity(ex_.eval(*s.assign), Dim::none(), "a parameter value");
    if (!value) return;
    for (int d : block_.drones)
      state_.scenario->drones[d].params.push_back({*name, *value, s.main->where, k == "stored"});
    return;
  }
  if (k == "battery") {
    if (s.main || !s.clauses.empty() || s.assign || !s.has_block) {
      error(s.where, "`battery` takes a block",
            "write `battery { capacity 250 mAh; charge 60 % }`");
      return;
    }
    Scopes::Block scope(scopes_);
    blocks_.exec_block(s.block, Context::Battery);
    return;
  }
  if (!s.main || !s.clauses.empty() || s.assign || s.has_block) {
    error(s.where, "`" + k + "` takes one value");
    return;
  }
  // A word of a closed set (dsl/scenario.h's name tables), as its enum value.
  auto choose = [&](const auto& table) -> std::optional<std::decay_t<decltype(table[0].first)>> {
    std::vector<std::string> options;
    for (const auto& entry : table) options.push_back(entry.second);
    auto w = ex_.word(*s.main, "`" + k + "`");
    if (!w) return std::nullopt;
    for (const auto& [value, name] : table)
      if (*w == name) return value;
    std::string near = closest_name(*w, options);
    error(
        s.main->where, "unknown " + k + " `" + *w + "`",
        near.empty() ? "choose " + list_names(options) : "the closest known one is `" + near + "`");
    return std::nullopt;
  };
  if (k == "model") {
    if (auto m = choose(drone_model_names()))
      for (int d : block_.drones) state_.scenario->drones[d].model = *m;
  } else if (k == "controller") {
    if (auto c = choose(controller_names()))
      for (int d : block_.drones) state_.scenario->drones[d].controller = *c;
  } else if (k == "estimator") {
    if (auto e = choose(estimator_names()))
      for (int d : block_.drones) state_.scenario->drones[d].estimator = *e;
  } else if (k == "mass") {
    auto m = ex_.quantity(ex_.eval(*s.main), Dim::mass(), "a mass");
    if (!m) return;
    if (*m <= 0 || *m > 1) {
      error(s.main->where,
            "a Crazyflie's mass must be above 0 and at most 1 kg, got " +
                format_quantity(*m, Dim::mass()),
            "write e.g. `mass 32 g`");
      return;
    }
    for (int d : block_.drones) state_.scenario->drones[d].mass_kg = *m;
  } else if (k == "deck") {
    if (s.main->kind == ast::Expr::Kind::Name &&
        (s.main->text == "flow" || s.main->text == "flowdeck" || s.main->text == "flow2")) {
      error(s.main->where, "the flow deck is a positioning deck",
            "write `positioning flowdeck` in the block");
      return;
    }
    auto deck = choose(deck_names());
    if (!deck) return;
    for (int d : block_.drones) {
      DroneSpec& drone = state_.scenario->drones[d];
      for (const DeckSpec& had : drone.decks)
        if (had.kind == *deck) {
          error(s.main->where,
                "`" + drone.name + "` already has a " + name_of(*deck) + " deck (line " +
                    std::to_string(had.where.line) + ")",
                "a Crazyflie carries one deck of a kind");
          return;
        }
      drone.decks.push_back({*deck, s.main->where});
    }
  } else if (k == "yaw") {
    auto y = ex_.quantity(ex_.eval(*s.main), Dim::angle(), "a yaw");
    if (!y) return;
    for (int d : block_.drones) state_.scenario->drones[d].yaw_rad = *y;
  } else if (k == "radio") {
    auto w = ex_.word(*s.main, "`radio`");
    if (!w) return;
    std::vector<std::string> names;
    for (const auto& r : state_.scenario->radios)
      if (!r.name.empty()) names.push_back(r.name);
    if (std::find(names.begin(), names.end(), *w) == names.end()) {
      std::string near = closest_name(*w, names);
      error(s.main->where, "unknown radio profile `" + *w + "`",
            near.empty() ? (names.empty() ? "declare it first: `radio " + *w + " { loss 1 % }`"
                                          : "profiles are " + list_names(names))
                         : "the closest known profile is `" + near + "`");
      return;
    }
    for (int d : block_.drones) state_.scenario->drones[d].radio = *w;
  }
}

// `battery { capacity 250 mAh; charge 60 % }`: the cell of every drone of the block.
void DroneEvaluator::exec_battery_setting(const ast::Stmt& s) {
  const std::string& k = s.keyword;
  if (!s.main || !s.clauses.empty() || s.assign || s.has_block) {
    error(s.where, "`" + k + "` takes one value",
          k == "capacity" ? "write `capacity 250 mAh`" : "write `charge 60 %`");
    return;
  }
  if (k == "capacity") {
    auto c = ex_.quantity(ex_.eval(*s.main), Dim::charge(), "a capacity");
    if (!c) return;
    // 10 mAh .. 10 Ah: from the smallest cell a Crazyflie could lift to far beyond it.
    if (!(*c >= 36) || !(*c <= 36000)) {
      error(s.main->where,
            "a battery's capacity must be between 10 mAh and 10 Ah, got " +
                format_quantity(*c / 3.6, Dim::none()) + " mAh",
            "a Crazyflie 2.1's cell is `capacity 250 mAh`");
      return;
    }
    for (int d : block_.drones) state_.scenario->drones[d].battery_capacity_C = *c;
  } else if (k == "charge") {
    auto c = ex_.quantity(ex_.eval(*s.main), Dim::none(), "a state of charge");
    if (!c) return;
    if (!(*c >= 0) || !(*c <= 1)) {
      error(s.main->where,
            "a battery's charge must be between 0 % and 100 %, got " +
                format_quantity(*c * 100, Dim::none()) + " %",
            "write e.g. `charge 60 %`");
      return;
    }
    for (int d : block_.drones) state_.scenario->drones[d].battery_charge = *c;
  }
}

}  // namespace crazysim::dsl
