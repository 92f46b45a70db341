#include "dsl/evaluator_state.h"

#include <cstdio>

namespace crazysim::dsl {

std::string format_quantity(double si, Dim dim) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", si);
  std::string unit = si_symbol(dim);
  return unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

void Diagnostics::error(SourceRange where, const std::string& message, const std::string& help) {
  if (muted_) {
    ++muted_errors_;
    return;
  }
  if (variant_index_ == 0 || reporter_.has(file_->name(), where, message)) {
    reporter_.error(*file_, where, message, help);
    return;
  }
  reporter_.error(*file_, where, message + " (in variant " + variant_name_ + ")", help);
}

void Diagnostics::warning(SourceRange where, const std::string& message, const std::string& help) {
  if (muted_) return;
  if (variant_index_ == 0 || reporter_.has(file_->name(), where, message)) {
    reporter_.warning(*file_, where, message, help);
    return;
  }
  reporter_.warning(*file_, where, message + " (in variant " + variant_name_ + ")", help);
}

bool Diagnostics::step(SourceRange where) {
  if (out_of_steps_) return false;
  if (++steps_ > limits_.max_eval_steps) {
    out_of_steps_ = true;
    muted_ = false;  // the end of evaluation is always reported
    error(where,
          "the scenario takes too many evaluation steps (more than " +
              std::to_string(limits_.max_eval_steps) + ")",
          "shrink the loops or the sweeps");
    return false;
  }
  return true;
}

bool Diagnostics::within_depth(SourceRange where) {
  if (depth_ > max_depth_) max_depth_ = depth_;
  if (too_deep_) return false;
  if (depth_ > limits_.max_eval_depth) {
    too_deep_ = true;
    muted_ = false;  // as the end of the steps, always reported
    error(where,
          "nesting too deep to evaluate (more than " + std::to_string(limits_.max_eval_depth) +
              " levels)",
          "split the expression with `let`");
    return false;
  }
  return true;
}

const Value* Scopes::lookup(const std::string& name) const {
  for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope)
    if (const Binding* b = scope->find(name)) return &b->value;
  return nullptr;
}

void Scopes::bind(const std::string& name, Value v) {
  if (scopes_.empty()) scopes_.emplace_back();
  scopes_.back().push_back({name, std::move(v)});
}

std::vector<std::string> Scopes::names() const {
  std::vector<std::string> out;
  for (const auto& scope : scopes_)
    for (const auto& b : scope.items) out.push_back(b.name);
  return out;
}

}  // namespace crazysim::dsl
