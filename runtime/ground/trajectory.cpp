#include "runtime/ground/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace crazysim::rt {
namespace {

Eigen::Vector3d to_eigen(const dsl::Vec3& v) { return {v.x, v.y, v.z}; }

// ln(cosh(x)) without overflow for large |x|.
double log_cosh(double x) {
  const double ax = std::abs(x);
  return ax + std::log1p(std::exp(-2 * ax)) - std::log(2.0);
}

// A closed curve S(angle) about its centre and its first two derivatives in the angle.
struct ShapeSample {
  Eigen::Vector3d s, ds, dds;
};

ShapeSample shape(const dsl::TrajectorySpec& spec, double th) {
  const double r = spec.radius_m, c = std::cos(th), s = std::sin(th);
  using K = dsl::TrajectorySpec::Kind;
  switch (spec.kind) {
    case K::TiltedCircle: {
      const double h = spec.rise_m;
      return {{r * c, r * s, h * s}, {-r * s, r * c, h * c}, {-r * c, -r * s, -h * s}};
    }
    case K::Lemniscate: {
      // x = r sin, y = r sin cos = r/2 sin(2 angle): eq. (3) of the paper.
      const double s2 = std::sin(2 * th), c2 = std::cos(2 * th);
      return {{r * s, 0.5 * r * s2, 0}, {r * c, r * c2, 0}, {-r * s, -2 * r * s2, 0}};
    }
    case K::Helix: {
      const double climb = spec.rise_m / (2 * M_PI);  // m per rad
      return {{r * c, r * s, climb * th}, {-r * s, r * c, climb}, {-r * c, -r * s, 0}};
    }
    case K::Circle:
    default:
      return {{r * c, r * s, 0}, {-r * s, r * c, 0}, {-r * c, -r * s, 0}};
  }
}

// Minimum-jerk blend on [0, 1]: value, first and second derivative.
void min_jerk(double u, double* b, double* db, double* ddb) {
  u = std::clamp(u, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  *b = u3 * (10 - 15 * u + 6 * u2);
  *db = 30 * u2 * (1 - 2 * u + u2);
  *ddb = 60 * u * (1 - 3 * u + 2 * u2);
}

double horner(const double c[8], double s, int derivative) {
  double v = 0;
  for (int i = 7; i >= derivative; --i) {
    double k = 1;
    for (int j = 0; j < derivative; ++j) k *= (i - j);
    v = v * s + k * c[i];
  }
  return v;
}

std::string read_file(const std::string& path, const std::string& shown) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrajectoryError("cannot open polynomial trajectory file '" + shown + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::vector<PolyPiece> parse_poly_csv(const std::string& text, const std::string& name) {
  std::vector<PolyPiece> pieces;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t,");
    if (first == std::string::npos || line[first] == '#') continue;  // blank or comment
    std::vector<double> values;
    std::string cell;
    std::istringstream cells(line);
    bool numeric = true;
    while (std::getline(cells, cell, ',')) {
      const char* b = cell.c_str();
      char* e = nullptr;
      const double v = std::strtod(b, &e);
      while (*e == ' ' || *e == '\t') ++e;
      if (e == b || *e != '\0' || !std::isfinite(v)) {
        numeric = false;
        break;
      }
      values.push_back(v);
    }
    const std::string where = name + ":" + std::to_string(line_no) + ": ";
    if (!numeric) {
      if (pieces.empty()) continue;  // header lines before the first piece
      throw TrajectoryError(where + "expected numbers, found '" + line.substr(0, 40) + "'");
    }
    if (values.size() != 33) {
      throw TrajectoryError(where + "expected 33 numbers (duration, then 8 coefficients for each" +
                            " of x, y, z, yaw), found " + std::to_string(values.size()));
    }
    PolyPiece p;
    p.duration_s = values[0];
    if (!(p.duration_s > 0)) throw TrajectoryError(where + "a piece's duration must be positive");
    for (int i = 0; i < 8; ++i) {
      p.x[i] = values[1 + i];
      p.y[i] = values[9 + i];
      p.z[i] = values[17 + i];
      p.yaw[i] = values[25 + i];
    }
    pieces.push_back(p);
  }
  if (pieces.empty()) throw TrajectoryError(name + ": no trajectory pieces");
  return pieces;
}

TrajectoryPoint eval_piece(const PolyPiece& piece, double s) {
  s = std::clamp(s, 0.0, piece.duration_s);
  TrajectoryPoint p;
  const double* axes[3] = {piece.x, piece.y, piece.z};
  for (int a = 0; a < 3; ++a) {
    p.position_m[a] = horner(axes[a], s, 0);
    p.velocity_mps[a] = horner(axes[a], s, 1);
    p.acceleration_mps2[a] = horner(axes[a], s, 2);
  }
  p.yaw_rad = horner(piece.yaw, s, 0);
  return p;
}

Trajectory::Trajectory(const dsl::TrajectorySpec& spec, const std::string& base_dir) : spec_(spec) {
  build(base_dir);
  if (spec.start_m) {
    // `from P`: the same shape, moved so that it starts at P.
    const Eigen::Vector3d shift = to_eigen(*spec.start_m) - at(0).position_m;
    spec_.offset_m.x += shift.x();
    spec_.offset_m.y += shift.y();
    spec_.offset_m.z += shift.z();
    points_m_.clear();
    segment_end_s_.clear();
    pieces_.clear();
    duration_s_ = 0;
    build(base_dir);
  }
}

void Trajectory::build(const std::string& base_dir) {
  using K = dsl::TrajectorySpec::Kind;
  const dsl::TrajectorySpec& spec = spec_;
  const Eigen::Vector3d offset = to_eigen(spec.offset_m);
  switch (spec.kind) {
    case K::Line:
    case K::Waypoints: {
      if (spec.points_m.empty())
        throw TrajectoryError(spec.kind == K::Line ? "a line needs an end point"
                                                   : "waypoints need at least one point");
      if (!(spec.duration_s > 0))
        throw TrajectoryError("a line or waypoint trajectory needs a positive duration");
      // A line with one point runs from the offset to offset + point; otherwise the path
      // starts at the first point.
      if (spec.kind == K::Line && spec.points_m.size() == 1) points_m_.push_back(offset);
      for (const auto& p : spec.points_m) points_m_.push_back(offset + to_eigen(p));
      if (points_m_.size() == 1) points_m_.push_back(points_m_[0]);
      std::vector<double> len;
      double total = 0;
      for (size_t i = 1; i < points_m_.size(); ++i) {
        len.push_back((points_m_[i] - points_m_[i - 1]).norm());
        total += len.back();
      }
      double t = 0;
      for (double l : len) {
        t += total > 0 ? spec.duration_s * l / total : spec.duration_s / len.size();
        segment_end_s_.push_back(t);
      }
      segment_end_s_.back() = spec.duration_s;
      duration_s_ = spec.duration_s;
      break;
    }
    case K::Polynomial: {
      std::string path = spec.file;
      if (!base_dir.empty() && !path.empty() && path[0] != '/') path = base_dir + "/" + path;
      pieces_ = parse_poly_csv(read_file(path, spec.file), spec.file);
      for (auto& p : pieces_) {
        p.x[0] += offset.x();
        p.y[0] += offset.y();
        p.z[0] += offset.z();
        duration_s_ += p.duration_s;
      }
      break;
    }
    default:
      duration_s_ = spec.duration_s > 0 ? spec.duration_s : 0;
      break;
  }
}

TrajectoryPoint Trajectory::at(double t_s) const {
  t_s = std::max(0.0, t_s);
  using K = dsl::TrajectorySpec::Kind;
  bool held = duration_s_ > 0 && t_s > duration_s_;
  if (held) t_s = duration_s_;
  TrajectoryPoint p;
  switch (spec_.kind) {
    case K::Line:
    case K::Waypoints:
      p = segments(t_s);
      break;
    case K::Polynomial:
      p = polynomial(t_s);
      break;
    default:
      p = periodic(t_s);
      break;
  }
  if (held) {
    p.velocity_mps.setZero();
    p.acceleration_mps2.setZero();
  }
  return p;
}

TrajectoryPoint Trajectory::periodic(double t) const {
  const double w = spec_.omega_rps, a = spec_.ramp_per_s;
  double angle, rate, accel;
  if (a > 0) {
    const double th = std::tanh(a * t);
    angle = w * log_cosh(a * t) / a;
    rate = w * th;
    accel = w * a * (1 - th * th);
  } else {
    angle = w * t;
    rate = w;
    accel = 0;
  }
  const ShapeSample s = shape(spec_, angle + spec_.phase_rad);
  TrajectoryPoint p;
  p.position_m = to_eigen(spec_.offset_m) + s.s;
  p.velocity_mps = s.ds * rate;
  p.acceleration_mps2 = s.dds * rate * rate + s.ds * accel;
  return p;
}

TrajectoryPoint Trajectory::segments(double t) const {
  size_t i = 0;
  while (i + 1 < segment_end_s_.size() && t > segment_end_s_[i]) ++i;
  const double t0 = i == 0 ? 0 : segment_end_s_[i - 1];
  const double T = segment_end_s_[i] - t0;
  double b = 1, db = 0, ddb = 0;
  if (T > 0) min_jerk((t - t0) / T, &b, &db, &ddb);
  const Eigen::Vector3d d = points_m_[i + 1] - points_m_[i];
  TrajectoryPoint p;
  p.position_m = points_m_[i] + d * b;
  if (T > 0) {
    p.velocity_mps = d * db / T;
    p.acceleration_mps2 = d * ddb / (T * T);
  }
  return p;
}

TrajectoryPoint Trajectory::polynomial(double t) const {
  for (const auto& piece : pieces_) {
    if (t <= piece.duration_s) return eval_piece(piece, t);
    t -= piece.duration_s;
  }
  return eval_piece(pieces_.back(), pieces_.back().duration_s);
}

std::vector<PolyPiece> sample_to_pieces(const Trajectory& traj, double duration_s, double piece_s) {
  std::vector<PolyPiece> out;
  if (!(duration_s > 0) || !(piece_s > 0)) return out;
  const int n = std::max(1, static_cast<int>(std::ceil(duration_s / piece_s - 1e-9)));
  const double T = duration_s / n, h = 1e-4;
  auto jerk = [&](double t) {
    return ((traj.at(t + h).acceleration_mps2 - traj.at(std::max(0.0, t - h)).acceleration_mps2) /
            (t + h - std::max(0.0, t - h)))
        .eval();
  };
  // End conditions c4..c7 of a 7th-order piece from p, v, a, j at s = T.
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const int i = c + 4;  // power
      double k = 1;
      for (int j = 0; j < r; ++j) k *= (i - j);
      M(r, c) = k * std::pow(T, i - r);
    }
  }
  const Eigen::PartialPivLU<Eigen::Matrix4d> lu(M);
  for (int k = 0; k < n; ++k) {
    const double t0 = k * T, t1 = (k + 1) * T;
    const TrajectoryPoint a = traj.at(t0), b = traj.at(t1);
    const Eigen::Vector3d ja = jerk(t0), jb = jerk(t1);
    PolyPiece piece;
    piece.duration_s = T;
    double* axes[3] = {piece.x, piece.y, piece.z};
    for (int ax = 0; ax < 3; ++ax) {
      double* c = axes[ax];
      c[0] = a.position_m[ax];
      c[1] = a.velocity_mps[ax];
      c[2] = a.acceleration_mps2[ax] / 2;
      c[3] = ja[ax] / 6;
      // What the first four terms leave to the last four at s = T.
      const double rhs0 = b.position_m[ax] - (c[0] + c[1] * T + c[2] * T * T + c[3] * T * T * T);
      const double rhs1 = b.velocity_mps[ax] - (c[1] + 2 * c[2] * T + 3 * c[3] * T * T);
      const double rhs2 = b.acceleration_mps2[ax] - (2 * c[2] + 6 * c[3] * T);
      const double rhs3 = jb[ax] - 6 * c[3];
      const Eigen::Vector4d sol = lu.solve(Eigen::Vector4d(rhs0, rhs1, rhs2, rhs3));
      for (int i = 0; i < 4; ++i) c[4 + i] = sol[i];
    }
    piece.yaw[0] = a.yaw_rad;
    piece.yaw[1] = (b.yaw_rad - a.yaw_rad) / T;
    out.push_back(piece);
  }
  return out;
}

}  // namespace crazysim::rt
