#include "dsl/value.h"

namespace crazysim::dsl {

std::string describe_value(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Invalid:
      return "an invalid value";
    case Value::Kind::Number:
      return v.dim.dimensionless() ? "a plain number" : "a quantity in " + describe_dim(v.dim);
    case Value::Kind::Bool:
      return "a truth value";
    case Value::Kind::String:
      return "a string";
    case Value::Kind::Tuple:
      return "a vector of " + std::to_string(v.items.size());
    case Value::Kind::List:
      return "a list";
    case Value::Kind::Range:
      return "a range";
    case Value::Kind::Drones:
      return "a set of drones";
    case Value::Kind::Object:
      return "`" + v.str + "(...)`";
    case Value::Kind::Trajectory:
      return "a trajectory";
  }
  return "a value";
}

}  // namespace crazysim::dsl
