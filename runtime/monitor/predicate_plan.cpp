#include "runtime/monitor/predicate_plan.h"

namespace crazysim::rt {

namespace {

bool is_leaf(const dsl::Predicate& p) {
  return p.kind == dsl::Predicate::Kind::Compare || p.kind == dsl::Predicate::Kind::Bool;
}

std::string leaf_unit(const dsl::Predicate& p) {
  if (p.kind == dsl::Predicate::Kind::Compare) return p.unit;
  if (p.signal.kind == dsl::SignalKind::Inside || p.signal.kind == dsl::SignalKind::Outside)
    return "m";
  return "";
}

}  // namespace

PredicatePlan::PredicatePlan(const dsl::Predicate& root) {
  build(root, +1, -1);
  place_reductions();
}

void PredicatePlan::note_unit(const std::string& unit) {
  if (!unit_set_) {
    unit_ = unit;
    unit_set_ = true;
  } else if (unit_ != unit) {
    unit_.clear();
  }
}

// The variable a leaf stands for: one per (kind, set, quantifier); -1 for a leaf with a
// single value (one drone, `distance(a, b)`, an aggregate of the fleet's closest pair).
int PredicatePlan::variable_of(const dsl::Predicate& p) {
  PlanVariable v;
  v.set = p.signal.drones;
  v.quantifier = p.signal.quantifier;
  if (p.signal.kind == dsl::SignalKind::Distance) return -1;
  if (p.signal.kind == dsl::SignalKind::Separation) {
    if (p.aggregate != dsl::Aggregate::None) return -1;
    v.kind = PlanVariable::Kind::Pairs;
  } else if (v.set.size() <= 1) {
    return -1;
  }
  for (std::size_t i = 0; i < vars_.size(); ++i)
    if (vars_[i].kind == v.kind && vars_[i].set == v.set && vars_[i].quantifier == v.quantifier)
      return static_cast<int>(i);
  vars_.push_back(std::move(v));
  return static_cast<int>(vars_.size()) - 1;
}

int PredicatePlan::build(const dsl::Predicate& p, int polarity, int parent) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  parent_.push_back(parent);
  depth_.push_back(parent < 0 ? 0 : depth_[parent] + 1);
  nodes_[id].p = &p;
  nodes_[id].polarity = polarity;
  if (is_leaf(p)) {
    note_unit(leaf_unit(p));
    if (p.aggregate != dsl::Aggregate::None) nodes_[id].accumulator = aggregates_++;
    const int v = variable_of(p);
    nodes_[id].var = v;
    if (v >= 0) {
      PlanVariable& var = vars_[v];
      ++var.mentions;
      // The lowest common node of all mentions: climb from the old one to an ancestor of id.
      if (var.lca < 0) {
        var.lca = id;
      } else {
        while (!within(id, var.lca)) var.lca = parent_[var.lca];
      }
    }
    return id;
  }
  using K = dsl::Predicate::Kind;
  for (std::size_t k = 0; k < p.children.size(); ++k) {
    int child_polarity = polarity;
    if (p.kind == K::Not || (p.kind == K::Implies && k == 0)) child_polarity = -polarity;
    const int c = build(*p.children[k], child_polarity, id);
    nodes_[id].children.push_back(c);
  }
  return id;
}

bool PredicatePlan::within(int node, int ancestor) const {
  while (node >= 0 && depth_[node] > depth_[ancestor]) node = parent_[node];
  return node == ancestor;
}

// Children come after their parent in `nodes_`: walk backwards, so each node sees its
// children's final domains.
void PredicatePlan::place_reductions() {
  for (int n = static_cast<int>(nodes_.size()) - 1; n >= 0; --n) {
    PlanNode& node = nodes_[n];
    if (node.children.empty()) {
      node.domain = node.var;
    } else if (node.children.size() == 1) {
      node.domain = nodes_[node.children[0]].out_domain;
    } else {
      PlanNode& a = nodes_[node.children[0]];
      PlanNode& b = nodes_[node.children[1]];
      if (a.out_domain >= 0 && b.out_domain >= 0 && a.out_domain != b.out_domain) {
        // Two fleets meet: each is reduced at its side when all its mentions are there.
        for (PlanNode* side : {&a, &b}) {
          const int child = static_cast<int>(side - nodes_.data());
          if (within(vars_[side->out_domain].lca, child)) {
            side->reduce = true;
            side->out_domain = -1;
          }
        }
        if (a.out_domain >= 0 && b.out_domain >= 0 && problem_.empty())
          problem_ =
              "this expectation needs every drone of two fleets at once; state it per fleet "
              "(one expectation for each) or name single drones";
      }
      node.domain = a.out_domain >= 0 ? a.out_domain : b.out_domain;
    }
    node.out_domain = node.domain;
    // Pairs are reduced as low as possible (the closest pair, without listing every pair).
    if (node.domain >= 0 && vars_[node.domain].kind == PlanVariable::Kind::Pairs &&
        vars_[node.domain].lca == n) {
      node.reduce = true;
      node.out_domain = -1;
    }
  }
  // A pair variable mentioned more than once is judged pair by pair: list its pairs.
  for (PlanVariable& v : vars_) {
    if (v.kind != PlanVariable::Kind::Pairs) continue;
    if (nodes_[v.lca].children.empty()) continue;
    for (std::size_t i = 0; i < v.set.size(); ++i)
      for (std::size_t j = i + 1; j < v.set.size(); ++j) v.pairs.emplace_back(v.set[i], v.set[j]);
  }
}

}  // namespace crazysim::rt
