// The front end end to end: the walking-skeleton scenario and the file-level errors.
#include "dsl/frontend.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>

#include "tests/dsl/formula_access.h"

namespace crazysim::dsl {
namespace {

const char* kShow = R"(scenario "one drone, up, across and down"
duration 12 s
seed 3
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
at 5 s: cf1.go_to(position: (0.5, 0, 1) m, duration: 2 s)
at 9 s: cf1.land(duration: 2 s)
expect altitude(cf1) <= 1.2 m
expect altitude(cf1) >= 0.97 m during 5 s .. 9 s
expect eventually altitude(cf1) >= 0.95 m by 4 s
expect eventually landed(cf1) by 12 s
)";

std::string all_text(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format_diagnostic(d);
  return s;
}

// At most 50 errors are shown, and the user is told that later ones are not: the front end
// stops at the limit, so the note comes with the 50th error.
TEST(Frontend, FiftyErrorsEndWithANote) {
  std::string text = "scenario \"many\"\nduration 10 s\ndrone cf1 at (0, 0, 0) m\n";
  for (int i = 1; i <= 60; ++i) text += "let x" + std::to_string(i) + " = 1 m + 1 s\n";
  LoadResult r = load_scenario_text(text, "many.scn");
  ASSERT_EQ(r.diagnostics.size(), 51u) << all_text(r);
  EXPECT_EQ(r.diagnostics.back().severity, Diagnostic::Severity::Note);
  EXPECT_EQ(format_diagnostic(r.diagnostics.back()),
            "many.scn: note: stopping after 50 errors; later errors, if any, are not shown\n");
}

TEST(Frontend, LoadsTheWalkingSkeleton) {
  LoadResult r = load_scenario_text(kShow, "show.scn");
  ASSERT_TRUE(r.ok()) << all_text(r);
  ASSERT_EQ(r.variants.size(), 1u);
  const Scenario& s = r.variants[0];
  EXPECT_EQ(s.file, "show.scn");
  EXPECT_EQ(s.title, "one drone, up, across and down");
  EXPECT_EQ(s.variant, "");
  EXPECT_EQ(s.duration, 12 * kUsPerSecond);
  EXPECT_EQ(s.seed, 3u);
  ASSERT_EQ(s.drones.size(), 1u);
  EXPECT_EQ(s.drones[0].name, "cf1");
  EXPECT_EQ(s.drones[0].position_m.z, 0);
  ASSERT_EQ(s.radios.size(), 1u);
  EXPECT_EQ(s.radios[0].name, "");

  ASSERT_EQ(s.timeline.size(), 3u);
  EXPECT_EQ(s.timeline[0].time, 1 * kUsPerSecond);
  EXPECT_EQ(s.timeline[0].targets, DroneSet{0});
  const auto& takeoff = std::get<Takeoff>(s.timeline[0].body);
  EXPECT_DOUBLE_EQ(takeoff.height_m, 1);
  EXPECT_DOUBLE_EQ(takeoff.duration_s, 2);
  const auto& go = std::get<GoTo>(s.timeline[1].body);
  EXPECT_EQ(s.timeline[1].time, 5 * kUsPerSecond);
  EXPECT_DOUBLE_EQ(go.position_m.x, 0.5);
  EXPECT_DOUBLE_EQ(go.position_m.z, 1);
  EXPECT_DOUBLE_EQ(go.duration_s, 2);
  EXPECT_FALSE(go.relative);
  const auto& land = std::get<Land>(s.timeline[2].body);
  EXPECT_EQ(s.timeline[2].time, 9 * kUsPerSecond);
  EXPECT_DOUBLE_EQ(land.duration_s, 2);
  EXPECT_DOUBLE_EQ(land.height_m, 0);

  ASSERT_EQ(s.expectations.size(), 4u);
  const Expectation& e0 = s.expectations[0];
  EXPECT_EQ(e0.name, "line8");
  EXPECT_EQ(e0.text, "altitude(cf1) <= 1.2 m");
  using testing::body;
  using testing::clause;
  ASSERT_TRUE(e0.formula);
  EXPECT_EQ(clause(e0).kind, Formula::Kind::Always);
  EXPECT_EQ(clause(e0).window.from, 0);
  EXPECT_TRUE(clause(e0).window.to_end);
  EXPECT_EQ(e0.where.line, 8);
  EXPECT_EQ(body(e0).kind, Formula::Kind::Compare);
  EXPECT_EQ(body(e0).signal.kind, SignalKind::Altitude);
  EXPECT_EQ(body(e0).signal.drone.drone, 0);
  EXPECT_EQ(body(e0).op, CompareOp::LessEqual);
  EXPECT_DOUBLE_EQ(body(e0).threshold, 1.2);
  EXPECT_EQ(body(e0).unit, "m");

  const Expectation& e1 = s.expectations[1];
  EXPECT_EQ(e1.name, "line9");
  // The text in reports keeps the window and the temporal form as written.
  EXPECT_EQ(e1.text, "altitude(cf1) >= 0.97 m during 5 s .. 9 s");
  EXPECT_EQ(clause(e1).kind, Formula::Kind::Always);
  EXPECT_EQ(clause(e1).window.from, 5 * kUsPerSecond);
  EXPECT_EQ(clause(e1).window.to, 9 * kUsPerSecond);
  EXPECT_EQ(body(e1).op, CompareOp::GreaterEqual);
  EXPECT_DOUBLE_EQ(body(e1).threshold, 0.97);

  const Expectation& e2 = s.expectations[2];
  EXPECT_EQ(clause(e2).kind, Formula::Kind::Eventually);
  EXPECT_EQ(clause(e2).window.from, 0);
  EXPECT_EQ(clause(e2).window.to, 4 * kUsPerSecond);
  EXPECT_DOUBLE_EQ(body(e2).threshold, 0.95);

  const Expectation& e3 = s.expectations[3];
  EXPECT_EQ(e3.name, "line11");
  EXPECT_EQ(e3.text, "eventually landed(cf1) by 12 s");
  EXPECT_EQ(clause(e3).kind, Formula::Kind::Eventually);
  EXPECT_EQ(clause(e3).window.to, 12 * kUsPerSecond);
  EXPECT_EQ(body(e3).kind, Formula::Kind::Bool);
  EXPECT_EQ(body(e3).signal.kind, SignalKind::Landed);
  EXPECT_TRUE(signal_is_bool(body(e3).signal.kind));
  EXPECT_FALSE(signal_is_bool(SignalKind::Altitude));
}

TEST(Frontend, DurationInMetresIsTheSkeletonDiagnostic) {
  std::string text = kShow;
  text.replace(text.find("duration 12 s"), 13, "duration 12 m");
  LoadResult r = load_scenario_text(text, "show.scn");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.variants.empty());
  EXPECT_EQ(all_text(r),
            "show.scn:2:10: error: a duration needs time units, got metres\n"
            "duration 12 m\n"
            "         ^~~~\n"
            "help: write a time such as `12 s`\n");
}

TEST(Frontend, EmptyFileIsAnError) {
  LoadResult r = load_scenario_text("# nothing here\n\n", "empty.scn");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(all_text(r),
            "empty.scn: error: the file is empty\n"
            "help: a scenario needs at least `scenario \"title\"`, a drone and a command\n");
}

TEST(Frontend, UnreadableFileIsADiagnostic) {
  LoadResult r = load_scenario_file("/nonexistent/dir/x.scn");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].where.line, 0);
  EXPECT_NE(r.diagnostics[0].message.find("cannot read"), std::string::npos);
}

TEST(Frontend, LoadsAFileFromDisk) {
  std::string path = ::testing::TempDir() + "frontend_show.scn";
  {
    std::ofstream out(path);
    out << kShow;
  }
  LoadResult r = load_scenario_file(path);
  ASSERT_TRUE(r.ok()) << all_text(r);
  EXPECT_EQ(r.variants.at(0).file, path);
}

// Hostile input: each must give errors, never a crash, a stack overflow or a hang. The
// work is bounded by counts (a token per byte at most, the step and depth budgets), not by
// a clock, so a loaded machine or a sanitizer build cannot fail it.
void expect_rejected(const std::string& text, const char* what) {
  LoadResult r = load_scenario_text(text, "bad.scn");
  const Limits limits;
  EXPECT_FALSE(r.ok()) << what;
  EXPECT_TRUE(r.variants.empty()) << what;
  EXPECT_FALSE(r.diagnostics.empty()) << what;
  EXPECT_LE(r.diagnostics.size(), 51u) << what;
  EXPECT_GE(r.work.bytes, text.size()) << what;
  EXPECT_LE(r.work.tokens, r.work.bytes + 2) << what;
  EXPECT_LE(r.work.eval_steps, limits.max_eval_steps + 1) << what;
  EXPECT_LE(r.work.eval_depth, limits.max_eval_depth + 1) << what;
  for (const auto& d : r.diagnostics) EXPECT_FALSE(format_diagnostic(d).empty());
}

TEST(Frontend, WithstandsHostileBytes) {
  expect_rejected(std::string(1000, '\0'), "NUL bytes");
  expect_rejected(std::string(kShow) + std::string("\0", 1), "a trailing NUL");
  expect_rejected("\xff\xfe\xfd scenario", "invalid UTF-8");
  expect_rejected("scenario \"\xc3\x28\"\n", "invalid UTF-8 in a string");
  expect_rejected(std::string(200000, 'a') + "\n", "a 200 kB name");
  expect_rejected("let x = " + std::string(200000, '1') + "\n", "a 200 kB number");
  expect_rejected("scenario \"" + std::string(200000, 'x'), "a 200 kB unterminated string");
  expect_rejected(std::string(kShow) + "let x = " + std::string(200000, '+') + "\n",
                  "200 kB of operators");
  expect_rejected(std::string(20000, '(') + std::string(20000, ')'), "20000 parentheses");
  expect_rejected("let x = " + std::string(20000, '(') + "1", "20000 unclosed parentheses");
  expect_rejected("let x = " + std::string(20000, '['), "20000 brackets");
  expect_rejected(std::string(20000, '{'), "20000 braces");
  // Long chains build trees as deep as they are long: bounded, not a stack overflow.
  auto repeat = [](const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
  };
  expect_rejected(std::string(kShow) + "let x = 1" + repeat(" + 1", 50000) + "\n", "a 200 kB sum");
  expect_rejected(std::string(kShow) + "let x = 1" + repeat(" * 1", 50000) + "\n",
                  "a 200 kB product");
  expect_rejected(std::string(kShow) + "let x = cf1" + repeat(".x", 50000) + "\n", "50000 members");
  expect_rejected(std::string(kShow) + "let x = cf1" + repeat("[1]", 50000) + "\n",
                  "50000 indices");
  expect_rejected(std::string(kShow) + "let x = f" + repeat("()", 50000) + "\n", "50000 calls");
  expect_rejected(
      std::string(kShow) + "expect landed(cf1)" + repeat(" and landed(cf1)", 20000) + "\n",
      "20000 `and`s");
  expect_rejected(std::string(kShow) + "if false {}" + repeat(" else if false {}", 30000) + "\n",
                  "30000 `else if`s");
  std::string ifs;
  for (int i = 0; i < 20000; ++i) ifs += "if true {\n";
  expect_rejected(ifs, "20000 nested ifs");
  std::string lines;
  for (int i = 0; i < 20000; ++i) lines += "duration 1 m\n";
  expect_rejected(lines, "20000 errors");
  expect_rejected(std::string(kShow) + "for i in 1..10000 { for j in 1..10000 { let x = i } }\n",
                  "a runaway loop");
  expect_rejected(std::string(kShow) + "sweep a in 1..1000\nsweep b in 1..1000\n",
                  "a runaway sweep");
}

// A file that never ends (a device) is read up to the 16 MB limit, then refused.
TEST(Frontend, AFileThatNeverEndsIsAnError) {
  expect_rejected(std::string(kShow) + "import \"/dev/zero\"\n", "importing /dev/zero");
  expect_rejected(std::string(kShow) + "at 1 s: cf1.follow(polynomial(file: \"/dev/zero\"))\n",
                  "a trajectory from /dev/zero");
  LoadResult r = load_scenario_file("/dev/zero");
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].message.find("larger than 16 MB"), std::string::npos)
      << r.diagnostics[0].message;
}

TEST(Frontend, ALongButBoundedChainIsFine) {
  std::string sum = "let n = 0";
  for (int i = 0; i < 999; ++i) sum += " + 1";
  LoadResult r = load_scenario_text(std::string(kShow) + sum + "\n", "ok.scn");
  EXPECT_TRUE(r.ok()) << all_text(r);
}

// A chain is folded in a loop: evaluating one as long as the parser takes recurses no
// deeper than a single link, so a depth budget of 8 is plenty for each of them.
TEST(Frontend, ChainsAreEvaluatedWithoutRecursion) {
  auto repeat = [](const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
  };
  Limits tight;
  tight.max_eval_depth = 8;
  for (const std::string& line :
       {"let n = 0" + repeat(" + 1", 999), "let n = 2" + repeat(" * 1", 999),
        "let n = 1" + repeat(" - 1 + 1", 499), "let b = true" + repeat(" and true", 999),
        "let b = false" + repeat(" or false", 999),
        "let x = [[[(1, 2, 3)]]]" + repeat("[1]", 3) + ".x" + repeat(" + 0", 990),
        "expect altitude(cf1) <= 2 m" + repeat(" and altitude(cf1) <= 2 m", 999),
        "expect landed(cf1)" + repeat(" or landed(cf1)", 999)}) {
    LoadResult r = load_scenario_text(std::string(kShow) + line + "\n", "chain.scn", tight);
    EXPECT_TRUE(r.ok()) << line.substr(0, 40) << "...: " << all_text(r);
    EXPECT_LE(r.work.eval_depth, 8) << line.substr(0, 40);
  }
}

// The deepest expression the parser accepts: every level of precedence in turn (each a
// right operand, which recurses) until the nesting limit; the evaluator's depth budget
// holds it, and a smaller budget is a located error with a hint, not a stack overflow.
TEST(Frontend, TheDeepestAcceptedNestingIsWithinTheDepthBudget) {
  std::string e = "1";
  int levels = 0;
  for (;; ++levels) {
    std::string deeper = "false or true and 1 < 1 .. 1 + 1 * -(" + e + ")";
    LoadResult r = load_scenario_text(std::string(kShow) + "let x = " + deeper + "\n", "d.scn");
    bool nesting = all_text(r).find("nesting too deep (more than") != std::string::npos;
    if (nesting) break;
    e = deeper;
  }
  EXPECT_GE(levels, 45);
  LoadResult r = load_scenario_text(std::string(kShow) + "let x = " + e + "\n", "d.scn");
  EXPECT_EQ(all_text(r).find("too deep"), std::string::npos) << all_text(r);
  EXPECT_GT(r.work.eval_depth, 8 * levels);
  EXPECT_LE(r.work.eval_depth, Limits{}.max_eval_depth);

  Limits small;
  small.max_eval_depth = 100;
  r = load_scenario_text(std::string(kShow) + "let x = " + e + "\n", "d.scn", small);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_text(r);
  EXPECT_NE(format_diagnostic(r.diagnostics[0])
                .find("error: nesting too deep to evaluate (more than 100 levels)\n"),
            std::string::npos)
      << all_text(r);
  EXPECT_NE(all_text(r).find("help: split the expression with `let`"), std::string::npos);
  EXPECT_EQ(r.work.eval_depth, 101);
}

TEST(Frontend, WithstandsRandomGarbage) {
  std::mt19937 gen(12345);
  const std::string alphabet = "abcdefgimnostz0123456789 ().,:;[]{}+-*/^%=<>!\"#\n\t\x01\xff\xc3";
  for (int round = 0; round < 300; ++round) {
    std::string text;
    std::size_t n = gen() % 400;
    for (std::size_t i = 0; i < n; ++i) {
      if (gen() % 4 == 0)
        text += static_cast<char>(gen() % 256);
      else
        text += alphabet[gen() % alphabet.size()];
    }
    LoadResult r = load_scenario_text(text, "garbage.scn");
    EXPECT_EQ(r.ok(), !r.variants.empty());
    for (const auto& d : r.diagnostics) format_diagnostic(d);
  }
}

TEST(Frontend, MutatedShowcaseNeverCrashes) {
  std::mt19937 gen(777);
  std::string base = kShow;
  for (int round = 0; round < 500; ++round) {
    std::string text = base;
    int edits = 1 + gen() % 4;
    for (int e = 0; e < edits; ++e) {
      std::size_t at = gen() % text.size();
      switch (gen() % 3) {
        case 0:
          text.erase(at, 1 + gen() % 5);
          break;
        case 1:
          text.insert(at, 1, "()[]{}.,:;\"#0m s-"[gen() % 17]);
          break;
        default:
          text[at] = static_cast<char>(gen() % 128);
          break;
      }
      if (text.empty()) text = "x";
    }
    LoadResult r = load_scenario_text(text, "mutated.scn");
    EXPECT_EQ(r.ok(), !r.variants.empty());
    for (const auto& d : r.diagnostics) format_diagnostic(d);
  }
}

}  // namespace
}  // namespace crazysim::dsl
