// Trajectories as values (`circle(..) + (1, 0, 0) m`, `line(..) from p`). Evaluating a
// trajectory over time is the runtime's job; here only its parameters are checked.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <sstream>

#include "dsl/call_args.h"
#include "dsl/evaluator_expr.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

// At most this much of a trajectory file is read (a device such as /dev/zero never ends).
constexpr std::size_t kMaxCsvBytes = 16 * 1024 * 1024;

// The first kMaxCsvBytes + 1 bytes of `in`.
std::string read_bounded(std::istream& in) {
  std::string s;
  char chunk[1 << 16];
  while (s.size() <= kMaxCsvBytes && (in.read(chunk, sizeof chunk) || in.gcount() > 0))
    s.append(chunk, static_cast<std::size_t>(in.gcount()));
  return s;
}

// Checks a Crazyswarm-style CSV: an optional header, then rows of 33 numbers (duration
// first, positive). Returns "" when it is fine, else what is wrong and where.
std::string check_poly_csv(std::istream& in) {
  std::string line;
  int row = 0, pieces = 0;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<double> values;
    std::size_t pos = 0;
    bool numeric = true;
    while (pos <= line.size()) {
      std::size_t comma = line.find(',', pos);
      std::string cell =
          line.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      char* end = nullptr;
      double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end == cell.c_str() ||
          std::string(end).find_first_not_of(" \t") != std::string::npos)
        numeric = false;
      values.push_back(v);
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (!numeric) {
      if (row == 1) continue;  // the header
      return "line " + std::to_string(row) + " is not a row of numbers";
    }
    if (values.size() != 33)
      return "line " + std::to_string(row) + " has " + std::to_string(values.size()) +
             " numbers, a piece needs 33";
    if (!(values[0] > 0) || !std::isfinite(values[0]))
      return "line " + std::to_string(row) + ": a piece's duration must be positive";
    if (values[0] < kMinMotionDuration_s)
      return "line " + std::to_string(row) + ": a piece's duration must be at least 1 ms (0.001)";
    ++pieces;
  }
  if (pieces == 0) return "the file has no pieces";
  return "";
}

// check_poly_csv over the file's first 16 MB; a larger file (or a device) is a problem.
std::string check_poly_file(std::istream& in) {
  std::string content = read_bounded(in);
  if (content.size() > kMaxCsvBytes) return "the file is larger than 16 MB";
  std::istringstream rows(content);
  return check_poly_csv(rows);
}

}  // namespace

const std::vector<std::string>& ExprEvaluator::trajectory_names() {
  static const std::vector<std::string> names = {"circle", "tilted_circle", "lemniscate", "helix",
                                                 "line",   "waypoints",     "polynomial"};
  return names;
}

bool ExprEvaluator::is_trajectory_name(const std::string& f) {
  const auto& n = trajectory_names();
  // `line` also names a fleet layout: it becomes a trajectory only in `follow`.
  return f != "line" && std::find(n.begin(), n.end(), f) != n.end();
}

Value ExprEvaluator::make_trajectory(const std::string& f, const std::vector<Value::Field>& fields,
                                     SourceRange where) {
  CallArgs args(diag_, f, fields, where);
  auto spec = std::make_shared<TrajectorySpec>();
  spec->where = where;
  bool ok = true;
  auto length = [&](const char* key, double& out, bool required, bool positive) {
    const Value* v = required ? args.require(key, "1 m") : args.get(key);
    if (!v) {
      ok = ok && !required;
      return;
    }
    auto q = quantity(*v, Dim::length(), "`" + std::string(key) + "`");
    if (q && positive && *q <= 0) {
      error(v->where, "`" + std::string(key) + "` must be positive",
            "write e.g. `" + std::string(key) + ": 0.5 m`");
      q.reset();
    }
    if (q && std::fabs(*q) > 100) {
      error(v->where, "`" + std::string(key) + "` must be at most 100 m",
            "write e.g. `" + std::string(key) + ": 0.5 m`");
      q.reset();
    }
    if (!q)
      ok = false;
    else
      out = *q;
  };
  auto periodic = [&](bool rise, bool rise_required) {
    length("radius", spec->radius_m, true, true);
    if (rise) length("rise", spec->rise_m, rise_required, false);
    if (const Value* v = args.get("omega")) {
      auto q = quantity(*v, Dim::angular_rate(), "`omega`");
      if (q && (*q == 0 || std::fabs(*q) > 50)) {
        error(v->where, "`omega` must be nonzero and at most 50 rad/s",
              "the angular rate around the shape: e.g. `omega: 0.75 rad/s`");
        q.reset();
      }
      if (!q)
        ok = false;
      else
        spec->omega_rps = *q;
    }
    if (const Value* v = args.get("ramp")) {
      auto q = quantity(*v, Dim::rate(), "`ramp`");
      if (q && *q < 0) {
        error(v->where, "`ramp` cannot be negative",
              "write e.g. `ramp: 0.1 /s`, or `0 /s` for none");
        q.reset();
      }
      if (!q)
        ok = false;
      else
        spec->ramp_per_s = *q;
    }
    if (const Value* v = args.get("phase")) {
      auto q = quantity(*v, Dim::angle(), "`phase`");
      if (!q)
        ok = false;
      else
        spec->phase_rad = *q;
    }
  };
  auto center = [&]() {
    if (const Value* v = args.get("center")) {
      auto p = vector3(*v, Dim::length(), "`center`");
      if (!p)
        ok = false;
      else
        spec->offset_m = *p;
    }
  };
  auto duration = [&]() {
    const Value* v = args.require("duration", "5 s");
    auto q = v ? quantity(*v, Dim::time(), "`duration`") : std::nullopt;
    if (q && *q <= 0) {
      error(v->where, "`duration` must be positive", "write e.g. `duration: 5 s`");
      q.reset();
    }
    if (q && *q < kMinMotionDuration_s) {
      error(v->where, "`duration` must be at least 1 ms, got " + format_quantity(*q, Dim::time()),
            "a trajectory lasts one tick (1 ms) or longer: e.g. `duration: 5 s`");
      q.reset();
    }
    if (!q)
      ok = false;
    else
      spec->duration_s = *q;
  };
  if (f == "circle") {
    spec->kind = TrajectorySpec::Kind::Circle;
    periodic(false, false);
    center();
  } else if (f == "tilted_circle") {
    spec->kind = TrajectorySpec::Kind::TiltedCircle;
    periodic(true, true);
    center();
  } else if (f == "lemniscate") {
    spec->kind = TrajectorySpec::Kind::Lemniscate;
    periodic(false, false);
    center();
  } else if (f == "helix") {
    spec->kind = TrajectorySpec::Kind::Helix;
    periodic(true, true);
    center();
  } else if (f == "line") {
    spec->kind = TrajectorySpec::Kind::Line;
    for (const char* key : {"from", "to"}) {
      const Value* v = args.require(key, "(0, 0, 1) m");
      auto p = v ? vector3(*v, Dim::length(), "`" + std::string(key) + "`") : std::nullopt;
      if (!p)
        ok = false;
      else
        spec->points_m.push_back(*p);
    }
    duration();
  } else if (f == "waypoints") {
    spec->kind = TrajectorySpec::Kind::Waypoints;
    const Value* list = args.positional(0);
    if (!list) list = args.get("points");
    if (!list || list->kind != Value::Kind::List || list->items.size() < 2) {
      error(list ? list->where : where, "`waypoints` needs a list of at least 2 positions",
            "write `waypoints([(0, 0, 1) m, (1, 0, 1) m], duration: 4 s)`");
      ok = false;
    } else {
      for (const auto& item : list->items) {
        auto p = vector3(item, Dim::length(), "a waypoint");
        if (!p) {
          ok = false;
          break;
        }
        spec->points_m.push_back(*p);
      }
    }
    duration();
  } else if (f == "polynomial") {
    spec->kind = TrajectorySpec::Kind::Polynomial;
    const Value* v = args.require("file", "\"figure8.csv\"");
    auto name = v ? text(*v, "`file`") : std::nullopt;
    if (!name) {
      ok = false;
    } else {
      bool absolute = !name->empty() && (*name)[0] == '/';
      std::string path = absolute ? *name : directory_of(diag_.file().name()) + *name;
      std::ifstream in(path, std::ios::binary);
      if (!in) {
        error(v->where, "cannot read the trajectory file `" + path + "`",
              "the path is relative to the scenario file");
        ok = false;
      } else if (std::string problem = check_poly_file(in); !problem.empty()) {
        error(v->where, "`" + *name + "`: " + problem,
              "each row is a duration and 8 coefficients for each of x, y, z and yaw");
        ok = false;
      }
      // The runtime resolves a relative path against the scenario's folder; a file named
      // in an imported file is given as the path from the working directory instead.
      spec->file = (absolute || diag_.file_ptr() == main_) ? *name : path;
    }
  }
  args.finish();
  if (!ok) return Value::invalid(where);
  Value out;
  out.kind = Value::Kind::Trajectory;
  out.trajectory = spec;
  out.where = where;
  return out;
}

}  // namespace crazysim::dsl
