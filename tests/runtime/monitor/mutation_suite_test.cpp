// The mutation suite: does the verifier catch one drone breaking a promise?
//
// Each case is a three-drone fleet (cf1, cf2, cf3 on a line 1 m apart) that takes off and
// hovers, and one expectation over the whole fleet. In its mutant, exactly one drone (the
// first, the middle one, then the last) misbehaves in the way that expectation forbids: the
// mutant must FAIL and name that drone in worst_drones (read back from the JSON report). In
// its twin nobody misbehaves and the same expectation must PASS. Scenarios are generated here as
// text, as a user would write them; the mutants are listed by the test names
// (MutationSuite/Mutant.Breaks/altitude_upper_cf1, ...).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "runtime/report/json_report.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

struct Kind {
  const char* name;
  double duration_s;
  // The misbehaviour of culprit C: {C} is its name, {P} its partner (the neighbour it may
  // approach: cf2, or cf3 for cf2), {D} the direction toward {P} along x (+1 for cf1 and
  // cf2, -1 for cf3). Several commands separated by '\n'.
  const char* mutation;
  // The expectation; {C} and {P} as above. Judged over the fleet `cf`.
  const char* expectation;
  // Commands every drone flies in both twins; {ALL} is each drone in turn, {OTHERS} each
  // drone but the culprit in the mutant (all of them in the twin).
  const char* plan = "";
  // Settings of the culprit's drone block (its cell, say); with them the drones are declared
  // one by one (cf1, cf2, cf3 where the line puts them) and `cf` reads `all`.
  const char* culprit_block = "";
  // Declarations before the drones (a radio profile the culprit's block names).
  const char* preamble = "";
};

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> k = {
      {"altitude_upper", 4,
       "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "altitude(cf) <= 1.3 m during 2 s .. 4 s"},
      {"altitude_lower", 4,
       "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "altitude(cf) >= 0.7 m during 2 s .. 4 s"},
      {"inside", 4, "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "inside(cf, box(min: (-0.5, -0.5, 0.5) m, max: (2.5, 0.5, 1.3) m)) during 2 s .. 4 s"},
      {"outside", 4, "at 2 s: {C}.go_to(position: (0, 0.6, 0) m, relative: true, duration: 1 s)",
       "outside(cf, box(min: (-0.5, 0.4, 0) m, max: (2.5, 1, 2) m))"},
      {"not_inside", 4, "at 2 s: {C}.go_to(position: (0, 0.6, 0) m, relative: true, duration: 1 s)",
       "not inside(cf, box(min: (-0.5, 0.4, 0) m, max: (2.5, 1, 2) m))"},
      {"separation", 4.5,
       "at 2 s: {C}.go_to(position: ({D} * 0.75, 0, 0) m, relative: true, duration: 1.5 s)",
       "separation(cf) >= 0.4 m"},
      {"distance", 4.5,
       "at 2 s: {C}.go_to(position: ({D} * 0.75, 0, 0) m, relative: true, duration: 1.5 s)",
       "distance({C}, {P}) >= 0.4 m"},
      {"tracking_error", 3.5,
       "at 2 s: {C}.go_to(position: (0, 0.8, 0) m, relative: true, duration: 0.25 s)",
       "tracking_error(cf) <= 0.2 m during 2 s .. 3.5 s"},
      {"rms", 3.5, "at 2 s: {C}.go_to(position: (0, 0.8, 0) m, relative: true, duration: 0.25 s)",
       "rms tracking_error(cf) <= 0.1 m during 2 s .. 3.5 s"},
      {"max", 3.5, "at 2 s: {C}.go_to(position: (0, 0.8, 0) m, relative: true, duration: 0.25 s)",
       "max tracking_error(cf) <= 0.2 m during 2 s .. 3.5 s"},
      {"mean", 4, "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "mean altitude(cf) >= 0.8 m during 2 s .. 4 s"},
      {"battery", 3.5, "at 2 s: {C}.battery(voltage: 3.2 V)",
       "battery(cf) >= 3.5 V during 2.5 s .. 3.5 s"},
      {"and", 4, "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "altitude(cf) >= 0.7 m and altitude(cf) <= 1.3 m during 2 s .. 4 s"},
      {"or", 4, "at 2 s: {C}.kill()", "flying(cf) or landed(cf)"},
      {"implies", 4, "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "flying(cf) implies altitude(cf) <= 1.3 m"},
      {"not", 4, "at 2 s: {C}.kill()", "not crashed(cf)"},
      {"eventually", 3.5,
       "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "eventually altitude(cf) >= 0.9 m during 2.9 s .. 3.5 s"},
      {"crashed_by_motor_fault", 4, "at 2 s: {C}.fault(motor: 1, thrust: 0 %)", "not crashed(cf)"},
      {"flying", 4, "at 2 s: {C}.land(duration: 1 s)", "flying(cf) during 3.5 s .. 4 s"},
      {"flying_after_kill", 4, "at 2 s: {C}.kill()", "flying(cf) during 3 s .. 4 s"},
      {"landed", 6, "", "landed(cf) during 5.5 s .. 6 s",
       "at 2.5 s: {OTHERS}.land(duration: 1.5 s)\nat 4.5 s: {OTHERS}.stop()"},
      {"landed_after_kill", 6, "at 2 s: {C}.kill()", "landed(cf) during 5.5 s .. 6 s",
       "at 2.5 s: {ALL}.land(duration: 1.5 s)\nat 4.5 s: {ALL}.stop()"},
      // The battery to the end: the culprit's cell is nearly empty.
      {"battery_empty_descends", 12, "", "altitude(cf) >= 0.7 m during 3 s .. 12 s", "",
       "battery { charge 2 % }"},
      {"battery_empty_brown_out", 12, "", "not crashed(cf)", "", "battery { charge 2 % }"},
      {"battery_low_voltage", 4, "", "battery(cf) >= 3.3 V during 2 s .. 4 s", "",
       "battery { capacity 250 mAh; charge 5 % }"},
      // Quantifiers, temporal operators and signals of the logic (docs/verification.md).
      {"at_most", 4, "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "at most 0 of cf: altitude(cf) > 1.3 m"},
      {"at_least", 4,
       "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "at least 3 of cf: altitude(cf) >= 0.7 m during 2 s .. 4 s"},
      {"at_most_crashed", 4, "at 2 s: {C}.kill()", "at most 0 of cf crashed"},
      {"until", 6, "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "altitude(cf) <= 1.3 m until landed(cf) during 3 s .. 6 s",
       "at 3 s: {ALL}.land(duration: 1.5 s)\nat 4.6 s: {ALL}.stop()"},
      {"dwell", 4, "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "altitude(cf) >= 0.9 m for at least 1.5 s during 2 s .. 4 s"},
      {"within_after_command", 6, "", "landed(cf) within 3 s after cf.land",
       "at 2.5 s: {OTHERS}.land(duration: 1.5 s)\nat 4.5 s: {OTHERS}.stop()"},
      {"after_fault", 4, "at 2 s: {C}.fault(motor: 1, thrust: 0 %)",
       "not crashed(cf) after fault(cf)", "at 1.9 s: {ALL}.battery(voltage: 3.8 V)"},
      {"after_event", 4,
       "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "altitude(cf) >= 0.7 m after altitude(cf) >= 0.9 m"},
      {"eventually_within", 4,
       "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "always (altitude(cf) >= 0.5 m implies eventually altitude(cf) >= 0.9 m within 1 s) "
       "during 1 s .. 3 s"},
      {"horizontal_separation", 4.5,
       "at 2 s: {C}.go_to(position: ({D} * 0.75, 0, 0) m, relative: true, duration: 1.5 s)",
       "horizontal_separation(cf) >= 0.4 m"},
      {"separation_among_flying", 4.5,
       "at 2 s: {C}.go_to(position: ({D} * 0.75, 0, 0) m, relative: true, duration: 1.5 s)",
       "separation(cf, among: flying) >= 0.4 m"},
      {"vertical_speed", 4,
       "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.4 s)",
       "vertical_speed(cf) >= -0.8 m/s during 2 s .. 4 s"},
      {"horizontal_speed", 4,
       "at 2 s: {C}.go_to(position: (0, 0.8, 0) m, relative: true, duration: 0.5 s)",
       "horizontal_speed(cf) <= 1 m/s during 2 s .. 4 s"},
      {"min", 4, "at 2 s: {C}.go_to(position: (0, 0, -0.6) m, relative: true, duration: 0.8 s)",
       "min altitude(cf) >= 0.7 m during 2 s .. 4 s"},
      {"yaw", 4,
       "at 2 s: {C}.go_to(position: (0, 0, 0) m, yaw: 60 deg, relative: true, duration: 1 s)",
       "yaw(cf) <= 20 deg and yaw(cf) >= -20 deg"},
      {"acceleration", 4,
       "at 2 s: {C}.go_to(position: (0, 0.8, 0) m, relative: true, duration: 0.4 s)",
       "acceleration(cf) <= 2 m/s^2 during 1.9 s .. 4 s"},
      {"log", 4, "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 0.8 s)",
       "log(cf, \"stateEstimate.z\") <= 1.3 during 2 s .. 4 s"},
      {"param", 4, "at 2 s: {C}.set \"stabilizer.controller\" = 2",
       "param(cf, \"stabilizer.controller\") == 1"},
      // A land from 1 m in 1.5 s touches down at about 1.5 m/s; a kill from 1 m at 4.4 m/s.
      {"latency", 4, "", "latency(cf) <= 30 ms from 1 s", "", "radio slow",
       "radio slow { latency constant(60 ms) }"},
      {"loss", 4, "", "loss(cf) <= 5 % from 2 s",
       "at 1 s: {ALL}.hover(velocity: (0, 0, 0) m/s, z: 1 m, rate: 50 Hz, until: 4 s)",
       "radio lossy", "radio lossy { loss 40 %; retries 0 }"},
      // Clearance: a wall of boxes, a row of posts, the room's ceiling 0.6 m away.
      {"clearance_box", 4,
       "at 2 s: {C}.go_to(position: (0, 0.4, 0) m, relative: true, duration: 1 s)",
       "clearance(cf) >= 0.35 m", "", "",
       "world { obstacle box(min: (-0.5, 0.6, 0) m, max: (2.5, 1, 2) m) }"},
      {"clearance_cylinder", 4,
       "at 2 s: {C}.go_to(position: (0, 0.4, 0) m, relative: true, duration: 1 s)",
       "min clearance(cf) >= 0.35 m", "", "",
       "for i in 0..2 {\n  world { obstacle cylinder(base: (i * 1 m, 0.8 m, 0 m), radius: 0.2 m, "
       "height: 2 m) }\n}"},
      {"clearance_room", 4,
       "at 2 s: {C}.go_to(position: (0, 0, 0.6) m, relative: true, duration: 1 s)",
       "clearance(cf) >= 0.6 m", "", "",
       "world { room box(min: (-1, -1, 0) m, max: (3, 1, 2) m) }"},
      {"touchdown_speed", 6, "at 2 s: {C}.kill()",
       "touchdown_speed(cf) <= 2.5 m/s during 5 s .. 6 s",
       "at 2.5 s: {ALL}.land(duration: 1.5 s)\nat 4.5 s: {ALL}.stop()"},
  };
  return k;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The neighbour a culprit may approach: cf2, or cf3 for cf2 itself.
std::string partner(const std::string& culprit) { return culprit == "cf2" ? "cf3" : "cf2"; }

// The scenario text of a kind: its mutant (culprit "cf1", "cf2" or "cf3") or its twin
// (culprit "").
std::string scenario(const Kind& k, const std::string& culprit, const std::string& named) {
  std::string s = "scenario \"mutation " + std::string(k.name) + "\"\n";
  s += "duration " + std::to_string(k.duration_s) + " s\n";
  s += "seed 3\npositioning perfect\n";
  if (*k.preamble) s += std::string(k.preamble) + "\n";
  const bool one_by_one = *k.culprit_block != 0;
  if (!one_by_one) {
    s += "fleet cf = line(count: 3, spacing: 1 m)\n";
  } else {
    for (int i = 1; i <= 3; ++i) {
      const std::string name = "cf" + std::to_string(i);
      s += "drone " + name + " at (" + std::to_string(i - 1) + ", 0, 0) m";
      if (name == culprit) s += " { " + std::string(k.culprit_block) + " }";
      s += "\n";
    }
  }
  s += "at 0.2 s: all.takeoff(height: 1 m, duration: 1.5 s)\n";
  const std::vector<std::string> drones = {"cf1", "cf2", "cf3"};
  std::string plan = k.plan;
  if (!plan.empty()) {
    // One line per drone for {ALL} and {OTHERS}.
    std::string lines;
    std::size_t start = 0;
    while (start <= plan.size()) {
      const std::size_t end = std::min(plan.find('\n', start), plan.size());
      const std::string line = plan.substr(start, end - start);
      for (const auto& d : drones) {
        if (line.find("{OTHERS}") != std::string::npos && d == culprit) continue;
        lines += replace_all(replace_all(line, "{ALL}", d), "{OTHERS}", d) + "\n";
      }
      start = end + 1;
    }
    s += lines;
  }
  if (!culprit.empty() && *k.mutation) {
    const std::string dir = culprit == "cf3" ? "-1" : "1";
    s += replace_all(replace_all(replace_all(k.mutation, "{C}", culprit), "{D}", dir), "{P}",
                     partner(culprit)) +
         "\n";
  }
  std::string expectation =
      replace_all(replace_all(k.expectation, "{C}", named), "{P}", partner(named));
  if (one_by_one) expectation = replace_all(expectation, "(cf)", "(all)");
  s += "expect " + expectation + "\n";
  return s;
}

struct Case {
  const Kind* kind;
  std::string culprit;  // "" for the twin
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.kind->name << " " << (c.culprit.empty() ? "twin" : c.culprit);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const Kind& k : kinds())
    for (const char* c : {"cf1", "cf2", "cf3", ""}) out.push_back({&k, c});
  return out;
}

class Mutant : public ::testing::TestWithParam<Case> {};

TEST_P(Mutant, Breaks) {
  const Case& c = GetParam();
  // The twin of `distance(C, cf2)` keeps the pair the mutant names (cf1's, say).
  const std::string named = c.culprit.empty() ? "cf1" : c.culprit;
  const std::string text = scenario(*c.kind, c.culprit, named);
  SCOPED_TRACE(text);
  const RunResult r = testing::fly(text);
  ASSERT_EQ(r.expectations.size(), 1u);
  // Read back as every consumer does: from the JSON report.
  const report::ParsedJsonReport parsed = report::parse_json_report(report::json_report({r}));
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  ASSERT_EQ(parsed.runs.size(), 1u);
  const ExpectationResult& e = parsed.runs[0].expectations.at(0);
  std::string events;
  for (const auto& ev : r.events) events += ev.drone + " " + ev.kind + " " + ev.detail + "\n";
  if (c.culprit.empty()) {
    EXPECT_EQ(e.verdict, Verdict::Pass) << e.note << "\n" << events;
    return;
  }
  EXPECT_EQ(e.verdict, Verdict::Fail) << events;
  ASSERT_FALSE(e.worst_drones.empty()) << e.note;
  EXPECT_NE(std::find(e.worst_drones.begin(), e.worst_drones.end(), c.culprit),
            e.worst_drones.end())
      << "worst_drones: " << e.worst_drones.front();
  // Nobody else is blamed, but for a pair the culprit's partner.
  for (const auto& d : e.worst_drones) EXPECT_TRUE(d == c.culprit || d == partner(c.culprit)) << d;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.kind->name) + "_" +
         (info.param.culprit.empty() ? std::string("twin") : info.param.culprit);
}

INSTANTIATE_TEST_SUITE_P(MutationSuite, Mutant, ::testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace crazysim::rt
