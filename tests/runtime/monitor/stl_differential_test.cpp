// The randomised differential test of issue 21: random STL expectations over recorded and
// hand-made traces, judged by the runtime's ExpectationMonitor (fed tick by tick) and by
// the direct reference evaluator (stl_reference.h); they must agree on the verdict, the
// robustness (r, s), the worst time and drones, and the no-value / vacuous flags. A
// disagreement is shrunk and printed with the seed and case index that reproduce it:
//   CRAZYSIM_STL_SEED=<seed> CRAZYSIM_STL_CASE=<index> runtime_tests
//   --gtest_filter='StlDifferential.*'
// CRAZYSIM_STL_CASES sets the number of cases (default 10000). CRAZYSIM_STL_AVOID steers
// clear of known disagreements to look for others: a comma-separated list of
//   past_end         no absolute window starts after the last tick
//   anchor_polarity  no anchored window under an odd number of negations
//   margin           margins are not compared
// CRAZYSIM_STL_READING makes the reference take the other reading where the semantics
// draft is ambiguous (ReferenceReadings in stl_reference.h), a comma-separated list of
//   empty_at_judged_tick, empty_aggregate_at_window_start, anchor_on_its_own,
//   margin_without_anchors, xfail_needs_a_value
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>

#include "runtime/monitor/expectation_monitor.h"
#include "tests/runtime/monitor/stl_formula_generator.h"
#include "tests/runtime/monitor/stl_formula_printer.h"
#include "tests/runtime/monitor/stl_reference.h"
#include "tests/runtime/monitor/stl_shrink.h"
#include "tests/runtime/monitor/stl_traces.h"

namespace crazysim::rt::stl_ref {
namespace {

constexpr std::uint64_t kDefaultSeed = 20261225;
constexpr long kDefaultCases = 10000;
constexpr int kRecordEvery = 12;     // ticks of the simulation per trace tick
constexpr int kShrinkBudget = 3000;  // still_fails calls per printed disagreement
constexpr int kPrintedClasses = 12;

struct Avoid {
  GeneratorOptions generator;
  bool margin = false;
  ReferenceReadings readings;
};

Avoid avoid_from_env() {
  Avoid a;
  const char* v = std::getenv("CRAZYSIM_STL_AVOID");
  const std::string list = v ? v : "";
  a.generator.avoid_absolute_windows_past_end = list.find("past_end") != std::string::npos;
  a.generator.avoid_anchors_under_negation = list.find("anchor_polarity") != std::string::npos;
  a.margin = list.find("margin") != std::string::npos;
  // Without it the reference reads the semantics as docs/verification.md states it.
  const char* r = std::getenv("CRAZYSIM_STL_READING");
  if (!r) return a;
  const std::string readings = r;
  const auto has = [&](const char* word) { return readings.find(word) != std::string::npos; };
  a.readings.empty_window_at_judged_tick = has("empty_at_judged_tick");
  a.readings.empty_aggregate_at_window_start = has("empty_aggregate_at_window_start");
  a.readings.anchor_judged_on_its_own = has("anchor_on_its_own");
  a.readings.margin_without_anchors = has("margin_without_anchors");
  a.readings.xfail_needs_a_value = has("xfail_needs_a_value");
  return a;
}

// An always / eventually / dwell / until or aggregate window with an absolute start after
// the last tick (the shrinker's shorter traces must not bring those back when avoided).
bool absolute_window_past_end(const dsl::Formula& f, long last_tick) {
  const bool windowed = f.kind == dsl::Formula::Kind::Always ||
                        f.kind == dsl::Formula::Kind::Eventually ||
                        f.kind == dsl::Formula::Kind::Until ||
                        f.kind == dsl::Formula::Kind::Dwell || f.aggregate != dsl::Aggregate::None;
  if (windowed && f.window.base == dsl::Window::Base::Absolute &&
      f.window.from / kTickUs > last_tick)
    return true;
  for (const auto& c : f.children)
    if (absolute_window_past_end(*c, last_tick)) return true;
  return f.anchor && absolute_window_past_end(*f.anchor, last_tick);
}

std::uint64_t env_number(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

// A well-mixed seed per case, so that one case can be rerun alone.
std::uint64_t case_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

struct Outcome {
  RefResult ref;
  ExpectationResult monitor;
  std::string problem;  // the monitor refused the expectation or threw
};

Outcome judge(const dsl::Expectation& e, const Trace& trace, const NamedTrace& t,
              const ReferenceReadings& readings) {
  Outcome out;
  ReferenceEvaluator reference(e, trace, t.drone_names, t.observed, readings);
  out.ref = reference.evaluate();
  try {
    const dsl::SimTime run_end = static_cast<dsl::SimTime>(trace.size() - 1) * kTickUs;
    ExpectationMonitor monitor(e, run_end, t.drone_names, t.observed);
    if (!monitor.problem().empty()) {
      out.problem = "refused: " + monitor.problem();
      return out;
    }
    for (std::size_t k = 0; k < trace.size(); ++k)
      monitor.observe(static_cast<dsl::SimTime>(k) * kTickUs, trace[k]);
    out.monitor = monitor.result();
  } catch (const std::exception& ex) {
    out.problem = std::string("threw: ") + ex.what();
  }
  return out;
}

bool same_number(double a, double b) {
  if (std::isinf(a) || std::isinf(b) || std::isnan(a) || std::isnan(b)) return a == b;
  return std::abs(a - b) <= 1e-12 + 1e-9 * std::max(std::abs(a), std::abs(b));
}

// The names of the fields that differ, "+"-joined ("" when they agree): the class of the
// disagreement.
std::string differences(const Outcome& o, bool must_fail, const Avoid& avoid) {
  if (!o.problem.empty()) return o.problem.substr(0, o.problem.find(':'));
  const RefResult& r = o.ref;
  const ExpectationResult& m = o.monitor;
  std::vector<std::string> diff;
  const Verdict expected = must_fail ? (r.passes ? Verdict::XFail : Verdict::Fail)
                                     : (r.passes ? Verdict::Pass : Verdict::Fail);
  if (m.verdict != expected) diff.push_back("verdict");
  if (!same_number(r.robustness, m.robustness)) diff.push_back("robustness");
  if (r.zero_holds != m.zero_holds) diff.push_back("zero_holds");
  if (r.worst_time_s.has_value() != m.worst_time_s.has_value() ||
      (r.worst_time_s && std::abs(*r.worst_time_s - *m.worst_time_s) > 1e-9))
    diff.push_back("worst_time");
  if (r.worst_drones != m.worst_drones) diff.push_back("worst_drones");
  if (r.no_value != m.no_value) diff.push_back("no_value");
  if (r.vacuous != m.vacuous) diff.push_back("vacuous");
  if (!avoid.margin && (r.margin.has_value() != m.margin.has_value() ||
                        (r.margin && !same_number(*r.margin, *m.margin))))
    diff.push_back("margin");
  std::string joined;
  for (const auto& d : diff) joined += (joined.empty() ? "" : "+") + d;
  return joined;
}

std::string optional_text(const std::optional<double>& x) {
  if (!x) return "none";
  std::ostringstream s;
  s.precision(17);
  s << *x;
  return s.str();
}

std::string drones_text(const std::vector<std::string>& d) {
  std::string out = "[";
  for (std::size_t i = 0; i < d.size(); ++i) out += (i ? "," : "") + d[i];
  return out + "]";
}

std::string describe(const Outcome& o) {
  std::ostringstream s;
  s.precision(17);
  s << "  reference: r=" << o.ref.robustness << " s=" << (o.ref.zero_holds ? "+" : "-")
    << " holds=" << o.ref.holds << " t=" << optional_text(o.ref.worst_time_s)
    << " drones=" << drones_text(o.ref.worst_drones) << " no_value=" << o.ref.no_value
    << " vacuous=" << o.ref.vacuous << " margin=" << optional_text(o.ref.margin) << "\n";
  if (!o.problem.empty()) {
    s << "  monitor:   " << o.problem << "\n";
  } else {
    const ExpectationResult& m = o.monitor;
    s << "  monitor:   r=" << m.robustness << " s=" << (m.zero_holds ? "+" : "-")
      << " verdict=" << verdict_name(m.verdict) << " t=" << optional_text(m.worst_time_s)
      << " drones=" << drones_text(m.worst_drones) << " no_value=" << m.no_value
      << " vacuous=" << m.vacuous << " margin=" << optional_text(m.margin) << "\n";
  }
  return s.str();
}

class StlDifferential : public ::testing::Test {
 protected:
  // Recorded once per test binary: flying the runs is the slow part.
  static void SetUpTestSuite() {
    traces_ = new std::vector<NamedTrace>(recorded_traces(kRecordEvery));
    traces_->push_back(with_filled_fields((*traces_)[0], 1));
    traces_->push_back(with_filled_fields((*traces_)[5], 2));
    traces_->push_back(with_filled_fields((*traces_)[2], 3));
    for (auto& t : synthetic_traces()) traces_->push_back(std::move(t));
  }
  static void TearDownTestSuite() {
    delete traces_;
    traces_ = nullptr;
  }
  static std::vector<NamedTrace>* traces_;
};
std::vector<NamedTrace>* StlDifferential::traces_ = nullptr;

TEST_F(StlDifferential, TracesAreRecorded) {
  for (const auto& t : *traces_) {
    ASSERT_GE(t.trace.size(), 2u) << t.name;
    EXPECT_EQ(t.trace.front().size(), t.drone_names.size()) << t.name;
  }
  // The scenarios did what they are named after.
  const auto any = [](const Trace& tr, int d, auto pred) {
    for (const auto& fleet : tr)
      if (pred(fleet[d])) return true;
    return false;
  };
  EXPECT_TRUE(any((*traces_)[0].trace, 1,
                  [](const DroneObservation& o) { return o.position_m.z() > 1.3; }));
  EXPECT_TRUE(any((*traces_)[2].trace, 0, [](const DroneObservation& o) { return o.crashed; }));
  EXPECT_TRUE(any((*traces_)[3].trace, 1, [](const DroneObservation& o) { return o.crashed; }));
  EXPECT_FALSE(any((*traces_)[4].trace, 2, [](const DroneObservation& o) { return o.flying; }));
  EXPECT_TRUE((*traces_)[1].trace.back()[0].landed);  // nominal: down again at the end
}

TEST_F(StlDifferential, MonitorAgreesWithTheReference) {
  const std::uint64_t seed = env_number("CRAZYSIM_STL_SEED", kDefaultSeed);
  const long cases = static_cast<long>(env_number("CRAZYSIM_STL_CASES", kDefaultCases));
  const long only = static_cast<long>(env_number("CRAZYSIM_STL_CASE", ~0ULL >> 1));
  const Avoid avoid = avoid_from_env();
  std::cout << "[ STL      ] seed " << seed << ", " << cases << " cases over " << traces_->size()
            << " traces" << (std::getenv("CRAZYSIM_STL_AVOID") ? ", avoiding " : "")
            << (std::getenv("CRAZYSIM_STL_AVOID") ? std::getenv("CRAZYSIM_STL_AVOID") : "")
            << (std::getenv("CRAZYSIM_STL_READING") ? ", reading " : "")
            << (std::getenv("CRAZYSIM_STL_READING") ? std::getenv("CRAZYSIM_STL_READING") : "")
            << "\n";
  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, long> classes;  // disagreement class -> count
  std::map<std::string, long> first_case;
  long judged = 0, held = 0, ties = 0, infinite = 0, no_value = 0, vacuous = 0;
  for (long i = 0; i < cases; ++i) {
    if (only != static_cast<long>(~0ULL >> 1) && i != only) continue;
    std::mt19937_64 pick_rng(case_seed(seed, static_cast<std::uint64_t>(i)));
    const NamedTrace& t = (*traces_)[pick_rng() % traces_->size()];
    FormulaGenerator generator(t.trace, t.observed, pick_rng(), avoid.generator);
    const dsl::Expectation e = generator.generate(4);
    const Outcome o = judge(e, t.trace, t, avoid.readings);
    ++judged;
    held += o.ref.holds;
    ties += o.ref.robustness == 0;
    infinite += std::isinf(o.ref.robustness);
    no_value += o.ref.no_value;
    vacuous += o.ref.vacuous;
    const std::string diff = differences(o, e.must_fail, avoid);
    if (diff.empty()) continue;
    if (classes[diff]++ > 0 || static_cast<int>(first_case.size()) >= kPrintedClasses) continue;
    first_case[diff] = i;
    // Shrink while it disagrees the same way, then print the smallest case.
    const ShrinkCase small = shrink(
        ShrinkCase{e, t.trace},
        [&](const ShrinkCase& c) {
          if (avoid.generator.avoid_absolute_windows_past_end &&
              absolute_window_past_end(*c.expectation.formula,
                                       static_cast<long>(c.trace.size()) - 1))
            return false;
          return differences(judge(c.expectation, c.trace, t, avoid.readings),
                             c.expectation.must_fail, avoid) == diff;
        },
        kShrinkBudget);
    const Outcome so = judge(small.expectation, small.trace, t, avoid.readings);
    ADD_FAILURE() << "monitor and reference disagree on " << diff << " (seed " << seed << ", case "
                  << i << ", trace " << t.name << ")\n"
                  << "  generated: " << print_formula(*e.formula, e, t.drone_names) << "\n"
                  << "  smallest:  "
                  << print_formula(*small.expectation.formula, small.expectation, t.drone_names)
                  << (small.expectation.must_fail ? "  fails" : "") << "\n"
                  << "  over the first " << small.trace.size() << " ticks of " << t.name << "\n"
                  << describe(so);
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ STL      ] " << judged << " cases (" << held << " hold, " << ties
            << " exact ties r = 0, " << infinite << " infinite, " << no_value << " no value, "
            << vacuous << " vacuous) in " << elapsed_s << " s\n";
  for (const auto& [name, count] : classes)
    std::cout << "[ STL      ] " << count << " x " << name << " (first: case "
              << (first_case.count(name) ? std::to_string(first_case[name]) : "?") << ")\n";
}

}  // namespace
}  // namespace crazysim::rt::stl_ref
