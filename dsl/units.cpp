#include "dsl/units.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace crazysim::dsl {

Dim Dim::operator*(const Dim& o) const {
  Dim r;
  for (int i = 0; i < kBaseCount; ++i) r.exp[i] = exp[i] + o.exp[i];
  return r;
}

Dim Dim::operator/(const Dim& o) const {
  Dim r;
  for (int i = 0; i < kBaseCount; ++i) r.exp[i] = exp[i] - o.exp[i];
  return r;
}

Dim Dim::pow(int n) const {
  Dim r;
  for (int i = 0; i < kBaseCount; ++i) r.exp[i] = exp[i] * n;
  return r;
}

namespace {

struct Named {
  Dim dim;
  const char* description;
  const char* kind;
  const char* symbol;
  const char* example_unit;
};

const std::vector<Named>& named_dims() {
  static const std::vector<Named> table = {
      {Dim::none(), "a plain number", "no", "", ""},
      {Dim::length(), "metres", "length", "m", "m"},
      {Dim::time(), "seconds", "time", "s", "s"},
      {Dim::mass(), "kilograms", "mass", "kg", "g"},
      {Dim::angle(), "an angle", "angle", "rad", "deg"},
      {Dim::voltage(), "volts", "voltage", "V", "V"},
      {Dim::current(), "amperes", "current", "A", "mA"},
      {Dim::charge(), "an electric charge", "charge", "A*s", "mAh"},
      {Dim::speed(), "metres per second", "speed", "m/s", "m/s"},
      {Dim::acceleration(), "metres per second squared", "acceleration", "m/s^2", "m/s^2"},
      {Dim::rate(), "a rate (per second)", "rate", "Hz", "Hz"},
      {Dim::angular_rate(), "an angular rate", "angular rate", "rad/s", "rad/s"},
      {Dim::length().pow(2), "square metres", "area", "m^2", "m^2"},
  };
  return table;
}

const Named* find_named(const Dim& d) {
  for (const auto& n : named_dims())
    if (n.dim == d) return &n;
  return nullptr;
}

std::string formula(const Dim& d) {
  static const char* const base_symbols[Dim::kBaseCount] = {"m", "s", "kg", "rad", "V", "A"};
  std::string num, den;
  for (int i = 0; i < Dim::kBaseCount; ++i) {
    int e = d.exp[i];
    if (e == 0) continue;
    std::string& side = e > 0 ? num : den;
    if (!side.empty()) side += "*";
    side += base_symbols[i];
    int a = e > 0 ? e : -e;
    if (a != 1) side += "^" + std::to_string(a);
  }
  if (num.empty() && den.empty()) return "";
  if (den.empty()) return num;
  return (num.empty() ? "1" : num) + "/" + den;
}

struct UnitRow {
  const char* name;
  UnitInfo info;
};

const std::vector<UnitRow>& unit_table() {
  static const std::vector<UnitRow> table = {
      {"m", {Dim::length(), 1}},      {"cm", {Dim::length(), 1e-2}},
      {"mm", {Dim::length(), 1e-3}},  {"km", {Dim::length(), 1e3}},
      {"s", {Dim::time(), 1}},        {"ms", {Dim::time(), 1e-3}},
      {"us", {Dim::time(), 1e-6}},    {"min", {Dim::time(), 60}},
      {"kg", {Dim::mass(), 1}},       {"g", {Dim::mass(), 1e-3}},
      {"rad", {Dim::angle(), 1}},     {"deg", {Dim::angle(), kPi / 180}},
      {"Hz", {Dim::rate(), 1}},       {"kHz", {Dim::rate(), 1e3}},
      {"V", {Dim::voltage(), 1}},     {"mV", {Dim::voltage(), 1e-3}},
      {"mA", {Dim::current(), 1e-3}}, {"mAh", {Dim::charge(), 3.6}},
      {"Ah", {Dim::charge(), 3600}},  {"%", {Dim::none(), 1e-2}},
      {"packets", {Dim::none(), 1}},
  };
  return table;
}

}  // namespace

std::string describe_dim(const Dim& d) {
  if (const Named* n = find_named(d)) return n->description;
  return formula(d);
}

std::string dim_kind(const Dim& d) {
  if (const Named* n = find_named(d)) return n->kind;
  return formula(d);
}

std::string with_article(const std::string& kind) {
  if (kind.empty()) return kind;
  char c = kind[0];
  bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
  return (vowel ? "an " : "a ") + kind;
}

std::string si_symbol(const Dim& d) {
  if (const Named* n = find_named(d)) return n->symbol;
  return formula(d);
}

std::string example_quantity(const Dim& d, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", value);
  std::string unit;
  if (const Named* n = find_named(d))
    unit = n->example_unit;
  else
    unit = formula(d);
  return unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

std::optional<UnitInfo> find_unit(std::string_view name) {
  for (const auto& row : unit_table())
    if (name == row.name) return row.info;
  return std::nullopt;
}

bool is_unit_name(std::string_view name) { return find_unit(name).has_value(); }

const std::vector<std::string>& unit_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& row : unit_table()) v.push_back(row.name);
    return v;
  }();
  return names;
}

}  // namespace crazysim::dsl
