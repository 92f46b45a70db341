// Printing formulas in a form close to the scenario language, for humans reading failures.
#include "tests/runtime/monitor/stl_formula_printer.h"

#include <cstdio>

namespace crazysim::rt::stl_ref {

namespace {

using Kind = dsl::Formula::Kind;
using SK = dsl::SignalKind;

std::string number(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string ms(dsl::SimTime us) {
  char buf[64];
  if (us % 1000 == 0)
    std::snprintf(buf, sizeof buf, "%lld ms", static_cast<long long>(us / 1000));
  else
    std::snprintf(buf, sizeof buf, "%.3f ms", static_cast<double>(us) / 1000.0);
  return buf;
}

const char* signal_word(SK k) {
  switch (k) {
    case SK::Altitude:
      return "altitude";
    case SK::Speed:
      return "speed";
    case SK::VerticalSpeed:
      return "vertical_speed";
    case SK::HorizontalSpeed:
      return "horizontal_speed";
    case SK::Acceleration:
      return "acceleration";
    case SK::Tilt:
      return "tilt";
    case SK::Yaw:
      return "yaw";
    case SK::TrackingError:
      return "tracking_error";
    case SK::EstimatorError:
      return "estimator_error";
    case SK::Battery:
      return "battery";
    case SK::Distance:
      return "distance";
    case SK::DistanceTo:
      return "distance_to";
    case SK::Clearance:
      return "clearance";
    case SK::TouchdownSpeed:
      return "touchdown_speed";
    case SK::Log:
      return "log";
    case SK::Param:
      return "param";
    case SK::Latency:
      return "latency";
    case SK::Loss:
      return "loss";
    case SK::Separation:
      return "separation";
    case SK::HorizontalSeparation:
      return "horizontal_separation";
    case SK::VerticalSeparation:
      return "vertical_separation";
    case SK::Landed:
      return "landed";
    case SK::Crashed:
      return "crashed";
    case SK::Flying:
      return "flying";
    case SK::Inside:
      return "inside";
    case SK::Outside:
      return "outside";
  }
  return "?";
}

const char* op_word(dsl::CompareOp op) {
  switch (op) {
    case dsl::CompareOp::Less:
      return "<";
    case dsl::CompareOp::LessEqual:
      return "<=";
    case dsl::CompareOp::Greater:
      return ">";
    case dsl::CompareOp::GreaterEqual:
      return ">=";
  }
  return "?";
}

const char* aggregate_word(dsl::Aggregate a) {
  switch (a) {
    case dsl::Aggregate::Rms:
      return "rms ";
    case dsl::Aggregate::Max:
      return "max ";
    case dsl::Aggregate::Min:
      return "min ";
    case dsl::Aggregate::Mean:
      return "mean ";
    case dsl::Aggregate::None:
      return "";
  }
  return "";
}

struct Printer {
  const dsl::Expectation& e;
  const std::vector<std::string>& names;

  std::string drone(int d) const {
    return d >= 0 && d < static_cast<int>(names.size()) ? names[d] : "cf?" + std::to_string(d);
  }
  std::string term(const dsl::DroneTerm& t) const {
    if (t.drone >= 0) return drone(t.drone);
    return "x" + std::to_string(t.variable);
  }
  std::string set(const dsl::DroneSet& s) const {
    std::string out = "{";
    for (std::size_t i = 0; i < s.size(); ++i) out += (i ? "," : "") + drone(s[i]);
    return out + "}";
  }
  std::string vec(const dsl::Vec3& v) const {
    return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")";
  }
  std::string signal(const dsl::Signal& s) const {
    std::string out = signal_word(s.kind);
    switch (s.kind) {
      case SK::Separation:
      case SK::HorizontalSeparation:
      case SK::VerticalSeparation:
        return out + "(" + set(s.set) + (s.among_flying ? ", among: flying" : "") + ")";
      case SK::Distance:
        return out + "(" + term(s.drone) + ", " + term(s.other) + ")";
      case SK::DistanceTo:
        return out + "(" + term(s.drone) + ", " + vec(s.point_m) + ")";
      case SK::Log:
      case SK::Param:
        return out + "(" + term(s.drone) + ", \"" + s.name + "\")";
      case SK::Inside:
      case SK::Outside:
        return out + "(" + term(s.drone) + ", box " + vec(s.box.min_m) + " .. " + vec(s.box.max_m) +
               ")";
      default:
        return out + "(" + term(s.drone) + ")";
    }
  }
  std::string window(const dsl::Formula& f) const {
    std::string w = print_window(f.window);
    if (f.window.base == dsl::Window::Base::Anchored && f.anchor)
      w += " after (" + print(*f.anchor) + ")";
    return w;
  }
  std::string print(const dsl::Formula& f) const {
    const auto kid = [&](int i) { return "(" + print(*f.children[i]) + ")"; };
    switch (f.kind) {
      case Kind::Compare: {
        std::string out = std::string(aggregate_word(f.aggregate)) + signal(f.signal) + " " +
                          op_word(f.op) + " " + number(f.threshold) +
                          (f.unit.empty() ? "" : " " + f.unit);
        if (f.aggregate != dsl::Aggregate::None) out += " [over " + print_window(f.window) + "]";
        return out;
      }
      case Kind::Bool:
        return signal(f.signal);
      case Kind::Not:
        return "not " + kid(0);
      case Kind::And:
        return kid(0) + " and " + kid(1);
      case Kind::Or:
        return kid(0) + " or " + kid(1);
      case Kind::Implies:
        return kid(0) + " implies " + kid(1);
      case Kind::Always:
        return "always " + kid(0) + " " + window(f);
      case Kind::Eventually:
        return "eventually " + kid(0) + " " + window(f);
      case Kind::Until:
        return kid(0) + " until " + kid(1) + " " + window(f);
      case Kind::Dwell:
        return kid(0) + " for at least " + ms(f.dwell) + " " + window(f);
      case Kind::Quantified: {
        std::string q;
        switch (f.quantifier) {
          case dsl::Quantifier::All:
            q = "all";
            break;
          case dsl::Quantifier::Some:
            q = "some";
            break;
          case dsl::Quantifier::AtLeast:
            q = "at least " + std::to_string(f.count) + " of";
            break;
          case dsl::Quantifier::AtMost:
            q = "at most " + std::to_string(f.count) + " of";
            break;
        }
        const bool known = f.variable >= 0 && f.variable < static_cast<int>(e.variables.size());
        return q + " x" + std::to_string(f.variable) + " in " +
               (known ? set(e.variables[f.variable].set) : "{?}") + ": " + kid(0);
      }
    }
    return "?";
  }
};

}  // namespace

std::string print_window(const dsl::Window& w) {
  const std::string end = w.to_end ? "end" : ms(w.to);
  switch (w.base) {
    case dsl::Window::Base::Absolute:
      return "during " + ms(w.from) + " .. " + end;
    case dsl::Window::Base::Relative:
      return "within t+" + ms(w.from) + " .. " + (w.to_end ? "end" : "t+" + ms(w.to));
    case dsl::Window::Base::Anchored:
      return "from e+" + ms(w.from) + " .. " + (w.to_end ? "end" : "e+" + ms(w.to));
  }
  return "?";
}

std::string print_formula(const dsl::Formula& f, const dsl::Expectation& e,
                          const std::vector<std::string>& drone_names) {
  return Printer{e, drone_names}.print(f);
}

}  // namespace crazysim::rt::stl_ref
