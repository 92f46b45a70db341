// A robustness value as docs/verification.md ("What a verdict means") defines it: the pair
// (r, s) ordered by r then s, and where it was attained (tick, drones), with the tie rule
// that the smallest (tick, a, b) wins among equal values.
#pragma once

#include <cstdint>
#include <limits>

namespace crazysim::rt {

struct Robustness {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  double r = 0;
  std::int32_t tick = 0;        // where it was attained
  std::int16_t a = -1, b = -1;  // the drone(s) there, -1 none
  std::int16_t atom = -1;       // the atom node that gave it (for notes)
  std::int8_t s = 1;            // +1: r = 0 holds; -1: it does not
  std::uint8_t flags = 0;       // kNoValue, kVacuous

  static constexpr std::uint8_t kNoValue = 1;  // from a signal with no value
  static constexpr std::uint8_t kVacuous = 2;  // from an empty window

  bool holds() const { return r > 0 || (r == 0 && s > 0); }
  Robustness negated() const {
    Robustness n = *this;
    n.r = -r;
    n.s = static_cast<std::int8_t>(-s);
    return n;
  }
};

// Value order: by r, then s.
inline bool value_less(const Robustness& x, const Robustness& y) {
  return x.r < y.r || (x.r == y.r && x.s < y.s);
}
inline bool value_equal(const Robustness& x, const Robustness& y) {
  return x.r == y.r && x.s == y.s;
}
// Provenance order, for ties: (tick, a, b), then what it came from: a signal's value before
// a missing value before an empty window's default.
inline int origin(const Robustness& v) {
  return (v.flags & Robustness::kVacuous) ? 2 : (v.flags & Robustness::kNoValue) ? 1 : 0;
}
inline bool place_less(const Robustness& x, const Robustness& y) {
  if (x.tick != y.tick) return x.tick < y.tick;
  if (x.a != y.a) return x.a < y.a;
  if (x.b != y.b) return x.b < y.b;
  return origin(x) < origin(y);
}
// The minimum and maximum of two values; among equal values the smaller place.
inline const Robustness& min_of(const Robustness& x, const Robustness& y) {
  if (value_less(x, y)) return x;
  if (value_less(y, x)) return y;
  return place_less(y, x) ? y : x;
}
inline const Robustness& max_of(const Robustness& x, const Robustness& y) {
  if (value_less(y, x)) return x;
  if (value_less(x, y)) return y;
  return place_less(y, x) ? y : x;
}
// "x is a better minimum than y": smaller value, or equal value and smaller place.
inline bool min_before(const Robustness& x, const Robustness& y) {
  return value_less(x, y) || (value_equal(x, y) && place_less(x, y));
}
inline bool max_before(const Robustness& x, const Robustness& y) {
  return value_less(y, x) || (value_equal(x, y) && place_less(x, y));
}

}  // namespace crazysim::rt
