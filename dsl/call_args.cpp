#include "dsl/call_args.h"

#include <algorithm>

#include "dsl/evaluator_state.h"
#include "dsl/names.h"

namespace crazysim::dsl {

CallArgs::CallArgs(Diagnostics& diag, std::string callee, const std::vector<Value::Field>& fields,
                   SourceRange where)
    : diag_(diag),
      callee_(std::move(callee)),
      fields_(fields),
      used_(fields.size(), false),
      where_(where) {}

const Value* CallArgs::get(const std::string& name) {
  if (std::find(known_.begin(), known_.end(), name) == known_.end()) known_.push_back(name);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (fields_[i].name == name) {
      used_[i] = true;
      return fields_[i].value.get();
    }
  }
  return nullptr;
}

const Value* CallArgs::require(const std::string& name, const std::string& example) {
  const Value* v = get(name);
  if (v || positional_reported_) return v;
  // An argument given without its name is most likely this one: one error says both.
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (used_[i] || !fields_[i].name.empty()) continue;
    SourceRange at = fields_[i].value->where;
    std::string_view line = diag_.file().line(at.line);
    std::string text = example;
    if (at.col >= 1 && at.end_col > at.col &&
        static_cast<std::size_t>(at.end_col - 1) <= line.size())
      text = std::string(line.substr(at.col - 1, at.end_col - at.col));
    diag_.error(at, "`" + callee_ + "` takes named arguments",
                "name it: `" + name + ": " + text + "`");
    positional_reported_ = true;  // the other unnamed arguments are part of the same mistake
    for (std::size_t k = 0; k < fields_.size(); ++k)
      if (fields_[k].name.empty()) used_[k] = true;
    return nullptr;
  }
  diag_.error(where_, "`" + callee_ + "` needs `" + name + "`",
              "add `" + name + ": " + example + "`");
  return nullptr;
}

const Value* CallArgs::positional(std::size_t i) {
  std::size_t seen = 0;
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    if (!fields_[k].name.empty()) continue;
    if (seen++ == i) {
      used_[k] = true;
      return fields_[k].value.get();
    }
  }
  return nullptr;
}

void CallArgs::finish() {
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (used_[i]) continue;
    const auto& f = fields_[i];
    if (f.name.empty()) {
      diag_.error(f.value->where, "`" + callee_ + "` takes named arguments",
                  known_.empty() ? "" : "name it: " + list_names(known_));
      continue;
    }
    std::string near = closest_name(f.name, known_);
    std::string help = near.empty()
                           ? (known_.empty() ? "`" + callee_ + "` takes no arguments"
                                             : "`" + callee_ + "` takes " + list_names(known_))
                           : "the closest known argument is `" + near + "`";
    diag_.error(f.name_where, "`" + callee_ + "` has no argument `" + f.name + "`", help);
  }
}

}  // namespace crazysim::dsl
