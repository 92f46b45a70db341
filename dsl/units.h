// Physical dimensions and the unit names of the scenario language. A quantity is a
// double in SI plus a Dim; `12 m` and `12 s` differ in Dim, so mixing them is caught.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crazysim::dsl {

constexpr double kPi = 3.14159265358979323846;

// Exponents of the base dimensions the language knows. Angles and voltages are
// their own bases: a yaw in metres or a battery in seconds is then an error. Current is
// there for a cell's capacity (`250 mAh`: current times time).
struct Dim {
  enum Base { Length, Time, Mass, Angle, Voltage, Current, kBaseCount };
  std::array<int, kBaseCount> exp{};

  static Dim none() { return Dim{}; }
  static Dim base(Base b, int e = 1) {
    Dim d;
    d.exp[b] = e;
    return d;
  }
  static Dim length() { return base(Length); }
  static Dim time() { return base(Time); }
  static Dim mass() { return base(Mass); }
  static Dim angle() { return base(Angle); }
  static Dim voltage() { return base(Voltage); }
  static Dim current() { return base(Current); }
  static Dim charge() { return current() * time(); }
  static Dim speed() { return length() / time(); }
  static Dim acceleration() { return length() / time().pow(2); }
  static Dim rate() { return none() / time(); }
  static Dim angular_rate() { return angle() / time(); }

  bool dimensionless() const { return *this == none(); }
  Dim operator*(const Dim& o) const;
  Dim operator/(const Dim& o) const;
  Dim pow(int n) const;
  bool operator==(const Dim& o) const { return exp == o.exp; }
  bool operator!=(const Dim& o) const { return exp != o.exp; }
};

// How a dimension reads in a message: "metres", "seconds", "metres per second",
// "a plain number", or a unit formula such as "m^2/s".
std::string describe_dim(const Dim& d);

// The kind of quantity, for "needs time units": "time", "length", "speed", ...
std::string dim_kind(const Dim& d);

// "a length", "an angle": a kind with its article.
std::string with_article(const std::string& kind);

// The SI symbol of a dimension: "m", "s", "m/s", "rad/s", "" for none.
std::string si_symbol(const Dim& d);

// An example of a quantity of this dimension, for help lines: "1 m", "2 s".
std::string example_quantity(const Dim& d, double value = 1);

// One unit name: its dimension and its factor to SI (`ms` -> Time, 1e-3).
struct UnitInfo {
  Dim dim;
  double to_si = 1;
};

// Looks a unit name up ("m", "ms", "deg", "Hz", "%", "packets"); nullopt if unknown.
std::optional<UnitInfo> find_unit(std::string_view name);

// True when `name` is a unit name and so cannot name a variable.
bool is_unit_name(std::string_view name);

// The known unit names, for "closest known name" hints.
const std::vector<std::string>& unit_names();

}  // namespace crazysim::dsl
