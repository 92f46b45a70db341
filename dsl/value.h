// The values the evaluator computes with: quantities carry their dimension.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dsl/scenario.h"
#include "dsl/units.h"

namespace crazysim::dsl {

struct Value {
  enum class Kind {
    Invalid,  // an error was already reported: stay silent (no cascades)
    Number,   // num in SI, dim
    Bool,
    String,
    Tuple,       // (x, y, z): items are Numbers
    List,        // [a, b]
    Range,       // a .. b: items[0], items[1]
    Drones,      // a set of drones
    Object,      // a constructor call kept for its consumer: normal(..), grid(..), mpc(..)
    Trajectory,  // a trajectory value
  };
  Kind kind = Kind::Invalid;
  double num = 0;
  Dim dim;
  bool boolean = false;
  std::string str;        // String: text; Object: constructor name; Drones: how it was written
  std::string unit_text;  // Number: the unit as written ("ms"), for variant names
  std::vector<Value> items;
  DroneSet drones;
  struct Field {
    std::string name;  // "" = positional
    SourceRange name_where;
    std::shared_ptr<Value> value;
  };
  std::vector<Field> fields;  // Object arguments
  std::shared_ptr<TrajectorySpec> trajectory;
  SourceRange where;  // where the value was written

  bool ok() const { return kind != Kind::Invalid; }
  static Value invalid(SourceRange where = {}) {
    Value v;
    v.where = where;
    return v;
  }
  static Value number(double si, Dim d, SourceRange where = {}) {
    Value v;
    v.kind = Kind::Number;
    v.num = si;
    v.dim = d;
    v.where = where;
    return v;
  }
  static Value boolean_value(bool b, SourceRange where = {}) {
    Value v;
    v.kind = Kind::Bool;
    v.boolean = b;
    v.where = where;
    return v;
  }
};

// How a value kind reads in a message: "a number", "a list", "a set of drones".
std::string describe_value(const Value& v);

}  // namespace crazysim::dsl
