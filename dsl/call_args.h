// Reads the arguments of a call by name, for the statement that consumes the call;
// unknown, missing and doubly given arguments become diagnostics.
#pragma once

#include <string>
#include <vector>

#include "dsl/value.h"

namespace crazysim::dsl {

class Diagnostics;

class CallArgs {
 public:
  // `callee` names the call in messages ("takeoff"); `fields` are its evaluated arguments.
  CallArgs(Diagnostics& diag, std::string callee, const std::vector<Value::Field>& fields,
           SourceRange where);

  // The argument called `name`, or nullptr when it is not given.
  const Value* get(const std::string& name);
  // The argument called `name`; reports its absence (once, as unnamed, when the call has
  // an argument without a name: `go_to((1, 0, 1) m)`).
  const Value* require(const std::string& name, const std::string& example);
  // The i-th positional argument (0-based), or nullptr.
  const Value* positional(std::size_t i);
  // Reports every argument nobody asked for, with the closest known name.
  void finish();
  SourceRange where() const { return where_; }

 private:
  Diagnostics& diag_;
  std::string callee_;
  const std::vector<Value::Field>& fields_;
  std::vector<bool> used_;
  std::vector<std::string> known_;
  SourceRange where_;
  bool positional_reported_ = false;
};

}  // namespace crazysim::dsl
