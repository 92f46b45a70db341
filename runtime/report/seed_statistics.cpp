#include "runtime/report/seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "runtime/report/markup.h"
#include "runtime/report/run_order.h"

namespace crazysim::rt::report {
namespace {

bool is_digits(const std::string& s, std::size_t from, std::size_t to) {
  if (from >= to) return false;
  for (std::size_t i = from; i < to; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

bool satisfied(Verdict v) { return v == Verdict::Pass || v == Verdict::XFail; }

}  // namespace

std::string seed_group(const std::string& variant) {
  // Components are "name=value" joined by ','; a seed is a whole number.
  std::size_t start = 0;
  while (start <= variant.size()) {
    std::size_t end = variant.find(',', start);
    if (end == std::string::npos) end = variant.size();
    if (variant.compare(start, 5, "seed=") == 0 && is_digits(variant, start + 5, end)) {
      std::string out = variant;
      if (end < variant.size())
        out.erase(start, end + 1 - start);  // "seed=3," at the front or in the middle
      else if (start > 0)
        out.erase(start - 1);  // ",seed=3" at the end
      else
        out.clear();
      return out;
    }
    start = end + 1;
  }
  return variant;
}

std::string share_text(double share) {
  return "in " + short_number(share * 100, 3) + " % of seeds";
}

std::string margin_phrase(const std::optional<double>& margin, const std::string& unit,
                          int decimals) {
  if (!margin) return "no margin";
  return "margin " + short_number(*margin, decimals) + (unit.empty() ? "" : " " + unit);
}

std::string statistic_summary(const SeedStatistic& s) {
  std::string m = std::to_string(s.satisfied) + " of " + std::to_string(s.seeds) + " seed" +
                  (s.seeds == 1 ? "" : "s") + (s.satisfied == 1 ? " satisfies" : " satisfy") +
                  " it (" + std::to_string(s.required) + " needed, " + share_text(s.share) + ")";
  if (s.worst_margin)
    m += "; worst " + margin_phrase(s.worst_margin, s.unit) + " (seed " +
         std::to_string(*s.worst_seed) + "), median " + margin_phrase(s.median_margin, s.unit);
  return m;
}

std::vector<SeedStatistic> seed_statistics(const std::vector<RunResult>& runs) {
  std::vector<SeedStatistic> out;
  // (file, group, expectation name) -> index into out; groups appear in report order.
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> index;
  for (std::size_t i : report_order(runs)) {
    const RunResult& r = runs[i];
    const std::string group = seed_group(r.variant);
    for (const auto& e : r.expectations) {
      if (!e.seed_share) continue;
      auto key = std::make_tuple(r.file, group, e.name);
      auto [it, fresh] = index.emplace(key, out.size());
      if (fresh) {
        SeedStatistic s;
        s.file = r.file;
        s.group = group;
        s.name = e.name;
        s.line = e.line;
        s.text = e.text;
        s.unit = e.unit;
        s.share = *e.seed_share;
        out.push_back(std::move(s));
      }
      SeedStatistic& s = out[it->second];
      SeedOutcome o;
      o.seed = r.seed;
      o.variant = r.variant;
      o.verdict = r.verdict == Verdict::Error ? Verdict::Error : e.verdict;
      o.margin = e.margin;
      s.outcomes.push_back(std::move(o));
      s.must_fail = s.must_fail || e.must_fail;
    }
  }
  // A run with errors may have no expectations at all: its seed still counts, unsatisfied.
  for (auto& s : out) {
    for (std::size_t i : report_order(runs)) {
      const RunResult& r = runs[i];
      if (r.verdict != Verdict::Error || r.file != s.file || seed_group(r.variant) != s.group)
        continue;
      bool listed = std::any_of(s.outcomes.begin(), s.outcomes.end(),
                                [&](const SeedOutcome& o) { return o.variant == r.variant; });
      if (listed) continue;
      SeedOutcome o;
      o.seed = r.seed;
      o.variant = r.variant;
      o.verdict = Verdict::Error;
      // Keep report order: insert before the first outcome whose run comes later.
      auto at = std::find_if(s.outcomes.begin(), s.outcomes.end(), [&](const SeedOutcome& x) {
        int c = natural_compare(x.variant, r.variant);
        return c > 0 || (c == 0 && x.seed > r.seed);
      });
      s.outcomes.insert(at, std::move(o));
    }
  }
  for (auto& s : out) {
    const bool must_fail = s.must_fail;
    s.seeds = static_cast<int>(s.outcomes.size());
    s.required = static_cast<int>(std::ceil(s.share * s.seeds - 1e-9));
    std::vector<double> margins;
    for (const auto& o : s.outcomes) {
      if (satisfied(o.verdict)) ++s.satisfied;
      if (!o.margin || o.verdict == Verdict::Error) continue;
      // As the JSON report prints it (6 decimals), so that a median computed by `merge` from
      // shard reports is the same number as one computed from the runs themselves.
      margins.push_back(std::round(*o.margin * 1e6) / 1e6);
      // The worst seed is the one closest to breaking the rule: the smallest margin, or
      // for `... fails` (which wants a negative margin) the largest.
      bool worse = !s.worst_margin ||
                   (must_fail ? *o.margin > *s.worst_margin : *o.margin < *s.worst_margin);
      if (worse) {
        s.worst_margin = o.margin;
        s.worst_seed = o.seed;
      }
    }
    if (!margins.empty()) {
      std::sort(margins.begin(), margins.end());
      std::size_t n = margins.size();
      s.median_margin = n % 2 ? margins[n / 2] : 0.5 * (margins[n / 2 - 1] + margins[n / 2]);
    }
    const bool holds = s.seeds > 0 && s.satisfied >= s.required;
    s.verdict = holds ? (must_fail ? Verdict::XFail : Verdict::Pass) : Verdict::Fail;
  }
  return out;
}

}  // namespace crazysim::rt::report
