#include "runtime/report/json_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/runtime/report/sample_run.h"

namespace crazysim::rt::report {
namespace {

using testing::broken_run;
using testing::sample_run;
using Json = nlohmann::ordered_json;

TEST(JsonReport, HasTheSchemaOfIssue6InOrder) {
  Json j = Json::parse(json_report({sample_run()}));
  std::vector<std::string> top;
  for (auto& [k, v] : j.items()) top.push_back(k);
  EXPECT_EQ(top, (std::vector<std::string>{"schema", "crazysim", "scenarios", "statistics"}));
  EXPECT_TRUE(j["statistics"].empty());  // no expectation `in P % of seeds`
  EXPECT_EQ(j["schema"], 1);
  EXPECT_EQ(j["crazysim"], CRAZYSIM_VERSION);
  ASSERT_EQ(j["scenarios"].size(), 1u);
  const Json& s = j["scenarios"][0];
  std::vector<std::string> keys;
  for (auto& [k, v] : s.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"file", "title", "variant", "seed", "verdict", "drones",
                                            "sim_time_s", "expectations", "events", "diagnostics",
                                            "radio", "timing"}));
  EXPECT_EQ(s["verdict"], "fail");
  EXPECT_EQ(s["seed"], 7);
  EXPECT_EQ(s["drones"], 2);
  const Json& e = s["expectations"][0];
  keys.clear();
  for (auto& [k, v] : e.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "line", "text", "verdict", "margin", "unit",
                                            "worst_time_s", "worst_drones", "must_fail",
                                            "seed_share", "vacuous"}));
  EXPECT_EQ(e["vacuous"], false);
  EXPECT_TRUE(e["seed_share"].is_null());
  EXPECT_EQ(s["expectations"][2]["must_fail"], true);
  EXPECT_DOUBLE_EQ(e["margin"].get<double>(), -0.042123);  // rounded to 1e-6
  EXPECT_EQ(e["worst_drones"], Json({"cf1", "cf2"}));
  EXPECT_TRUE(s["expectations"][2]["margin"].is_null());  // not a single comparison
  EXPECT_EQ(s["expectations"][2]["verdict"], "xfail");
  EXPECT_EQ(s["events"][1]["detail"], "x < y & \"z\"");
  EXPECT_DOUBLE_EQ(s["timing"]["wall_s"].get<double>(), 1.235);
  EXPECT_EQ(s["timing"].size(), 2u);
  // The radio's counters per drone, both directions.
  ASSERT_EQ(s["radio"].size(), 2u);
  const Json& cf2 = s["radio"][1];
  keys.clear();
  for (auto& [k, v] : cf2.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"drone", "radio", "uplink", "downlink"}));
  EXPECT_EQ(cf2["drone"], "cf2");
  keys.clear();
  for (auto& [k, v] : cf2["downlink"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"sent", "delivered", "retried", "lost",
                                            "latency_histogram_ms"}));
  EXPECT_EQ(cf2["uplink"]["retried"], 25);
  EXPECT_EQ(cf2["downlink"]["lost"], 2);
  EXPECT_EQ(cf2["downlink"]["latency_histogram_ms"], Json({0, 0, 1000, 1500, 497}));
}

TEST(JsonReport, SortsRunsByFileThenVariant) {
  Json j = Json::parse(json_report({sample_run("z.scn"), sample_run("a.scn", "latency=100ms"),
                                    sample_run("a.scn", "latency=20ms")}));
  EXPECT_EQ(j["scenarios"][0]["variant"], "latency=20ms");
  EXPECT_EQ(j["scenarios"][1]["variant"], "latency=100ms");
  EXPECT_EQ(j["scenarios"][2]["file"], "z.scn");
}

TEST(JsonReport, LastBitNoiseDoesNotChangeTheBytes) {
  RunResult a = sample_run(), b = sample_run();
  *b.expectations[0].margin += 1e-12;
  b.sim_time_s += 1e-11;
  b.events[0].time_s -= 1e-12;
  EXPECT_EQ(json_report({a}), json_report({b}));
}

TEST(JsonReport, NonFiniteNumbersAreNull) {
  RunResult r = sample_run();
  r.expectations[0].margin = INFINITY;
  r.timing.rtf = NAN;
  Json j = Json::parse(json_report({r}));
  EXPECT_TRUE(j["scenarios"][0]["expectations"][0]["margin"].is_null());
  EXPECT_TRUE(j["scenarios"][0]["timing"]["rtf"].is_null());
}

TEST(JsonReport, ParseAndWriteAgainGivesTheSameBytes) {
  std::string text =
      json_report({sample_run("b.scn"), broken_run("a.scn"), sample_run("b.scn", "v=2")});
  ParsedJsonReport parsed = parse_json_report(text);
  ASSERT_EQ(parsed.error, "");
  ASSERT_EQ(parsed.runs.size(), 3u);
  EXPECT_EQ(parsed.version, CRAZYSIM_VERSION);
  EXPECT_EQ(parsed.runs[0].verdict, Verdict::Error);
  ASSERT_EQ(parsed.runs[0].diagnostics.size(), 1u);
  EXPECT_EQ(parsed.runs[0].diagnostics[0].where.col, 9);
  EXPECT_EQ(parsed.runs[0].diagnostics[0].help, "write a length in m, cm or mm");
  EXPECT_FALSE(parsed.runs[1].expectations[2].margin.has_value());
  ASSERT_EQ(parsed.runs[1].radio.size(), 2u);
  EXPECT_EQ(parsed.runs[1].radio[1].downlink.latency_histogram_ms,
            (std::vector<std::uint64_t>{0, 0, 1000, 1500, 497}));
  EXPECT_EQ(json_report(parsed.runs), text);
}

// A seed sweep's statistical expectation: the report judges it over the seeds, and a
// report read back (as `crazysim merge` does) gives the same statistics.
TEST(JsonReport, StatisticsOverSeedsSurviveParsing) {
  std::vector<RunResult> runs;
  for (int seed : {3, 1, 2}) {
    RunResult r = sample_run("s.scn", "seed=" + std::to_string(seed));
    r.seed = seed;
    r.expectations[1].seed_share = 0.5;
    r.expectations[1].margin = seed == 2 ? -0.1 : 0.1 * seed;
    r.expectations[1].verdict = seed == 2 ? Verdict::Fail : Verdict::Pass;
    runs.push_back(r);
  }
  std::string text = json_report(runs);
  Json j = Json::parse(text);
  ASSERT_EQ(j["statistics"].size(), 1u);
  const Json& st = j["statistics"][0];
  EXPECT_EQ(st["name"], "low");
  EXPECT_EQ(st["group"], "");
  EXPECT_EQ(st["verdict"], "pass");
  EXPECT_EQ(st["seeds"], 3);
  EXPECT_EQ(st["satisfied"], 2);
  EXPECT_EQ(st["required"], 2);
  EXPECT_DOUBLE_EQ(st["worst_margin"].get<double>(), -0.1);
  EXPECT_EQ(st["worst_seed"], 2);
  EXPECT_DOUBLE_EQ(st["median_margin"].get<double>(), 0.1);
  ASSERT_EQ(st["outcomes"].size(), 3u);
  EXPECT_EQ(st["outcomes"][0]["seed"], 1);  // report order, not input order
  EXPECT_EQ(st["outcomes"][1]["verdict"], "fail");
  EXPECT_DOUBLE_EQ(j["scenarios"][0]["expectations"][1]["seed_share"].get<double>(), 0.5);
  ParsedJsonReport parsed = parse_json_report(text);
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.runs[0].expectations[1].seed_share, 0.5);
  EXPECT_TRUE(parsed.runs[0].expectations[2].must_fail);
  EXPECT_EQ(json_report(parsed.runs), text);
}

// Reports written before "must_fail" and "seed_share" existed still parse.
TEST(JsonReport, ReadsReportsWithoutTheSeedFields) {
  Json j = Json::parse(json_report({sample_run()}));
  j.erase("statistics");
  for (auto& e : j["scenarios"][0]["expectations"]) {
    e.erase("must_fail");
    e.erase("seed_share");
  }
  ParsedJsonReport parsed = parse_json_report(j.dump());
  ASSERT_EQ(parsed.error, "");
  EXPECT_FALSE(parsed.runs[0].expectations[0].seed_share.has_value());
  EXPECT_FALSE(parsed.runs[0].expectations[2].must_fail);
}

TEST(JsonReport, BadReportsGiveAMessageNotACrash) {
  EXPECT_EQ(parse_json_report("{").error, "not valid JSON");
  EXPECT_NE(parse_json_report("[1, 2]").error.find("no \"schema\""), std::string::npos);
  EXPECT_NE(parse_json_report(R"({"schema": 2, "scenarios": []})").error.find("schema 2"),
            std::string::npos);
  std::string missing =
      parse_json_report(R"({"schema": 1, "crazysim": "0", "scenarios": [{"file": "a"}]})").error;
  EXPECT_NE(missing.find("scenarios[0]: missing \"title\""), std::string::npos) << missing;
  std::string verdict =
      parse_json_report(
          R"({"schema":1,"crazysim":"0","scenarios":[{"file":"a","title":"","variant":"","seed":1,
          "verdict":"maybe","drones":1,"sim_time_s":1,"expectations":[],"events":[],
          "diagnostics":[],"timing":{"wall_s":0,"rtf":0}}]})")
          .error;
  EXPECT_NE(verdict.find("unknown verdict \"maybe\""), std::string::npos) << verdict;
  EXPECT_TRUE(parse_json_report(R"({"schema":1,"crazysim":"0","scenarios":[]})").error.empty());
  std::string counts =
      parse_json_report(
          R"({"schema":1,"crazysim":"0","scenarios":[{"file":"a","title":"","variant":"","seed":1,
          "verdict":"pass","drones":1,"sim_time_s":1,"expectations":[],"events":[],
          "diagnostics":[],"radio":[{"drone":"cf1","radio":0,"uplink":{"sent":-1,"delivered":0,
          "retried":0,"lost":0,"latency_histogram_ms":[]},"downlink":{}}],
          "timing":{"wall_s":0,"rtf":0}}]})")
          .error;
  EXPECT_NE(counts.find("radio[0].uplink: \"sent\" is not a count"), std::string::npos) << counts;
}

// A run that judged nothing is "empty"; a vacuous expectation says so; both survive merge.
TEST(JsonReport, EmptyRunsAndVacuousExpectationsSurviveParsing) {
  RunResult r = sample_run();
  r.verdict = Verdict::Empty;
  for (auto& e : r.expectations) {
    e.verdict = Verdict::Pass;
    e.vacuous = true;
  }
  const std::string text = json_report({r});
  Json j = Json::parse(text);
  EXPECT_EQ(j["scenarios"][0]["verdict"], "empty");
  EXPECT_EQ(j["scenarios"][0]["expectations"][1]["vacuous"], true);
  ParsedJsonReport parsed = parse_json_report(text);
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.runs[0].verdict, Verdict::Empty);
  EXPECT_TRUE(parsed.runs[0].expectations[1].vacuous);
  EXPECT_EQ(json_report(parsed.runs), text);
  // Older reports, without "vacuous": nothing was vacuous.
  j["scenarios"][0]["expectations"][1].erase("vacuous");
  parsed = parse_json_report(j.dump());
  ASSERT_EQ(parsed.error, "");
  EXPECT_FALSE(parsed.runs[0].expectations[1].vacuous);
  // "empty" is a run's verdict only.
  j["scenarios"][0]["expectations"][1]["verdict"] = "empty";
  EXPECT_NE(parse_json_report(j.dump()).error.find("a run's verdict"), std::string::npos);
}

TEST(JsonReport, TheSyntaxLintHasAVerdictAndDiagnosticsPerFile) {
  SyntaxCheck good{"a.scn", true, 3, {}};
  SyntaxCheck bad{"b.scn", false, 0, {}};
  dsl::Diagnostic d;
  d.file = "b.scn";
  d.where.line = 2;
  d.where.col = 10;
  d.where.end_col = 14;
  d.message = "expected a time";
  d.help = "write `12 s`";
  d.source_line = "duration 12 m";
  bad.diagnostics.push_back(d);
  Json j = Json::parse(syntax_json_report({good, bad}));
  std::vector<std::string> top;
  for (auto& [k, v] : j.items()) top.push_back(k);
  EXPECT_EQ(top, (std::vector<std::string>{"schema", "crazysim", "mode", "files"}));
  EXPECT_EQ(j["mode"], "syntax");
  ASSERT_EQ(j["files"].size(), 2u);
  EXPECT_EQ(j["files"][0], Json::parse(R"({"file": "a.scn", "verdict": "ok", "variants": 3,
                                          "diagnostics": []})"));
  EXPECT_EQ(j["files"][1]["verdict"], "error");
  EXPECT_EQ(j["files"][1]["diagnostics"][0],
            Json::parse(R"({"severity": "error", "file": "b.scn", "line": 2, "col": 10,
                            "end_col": 14, "message": "expected a time", "help": "write `12 s`",
                            "source_line": "duration 12 m"})"));
}

}  // namespace
}  // namespace crazysim::rt::report
