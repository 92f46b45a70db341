// The front end end to end: the walking-skeleton scenario and the file-level errors.
#include "dsl/frontend.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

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
  EXPECT_EQ(e0.temporal, Temporal::Always);
  EXPECT_EQ(e0.from, 0);
  EXPECT_FALSE(e0.to.has_value());
  EXPECT_EQ(e0.where.line, 8);
  ASSERT_TRUE(e0.predicate);
  EXPECT_EQ(e0.predicate->kind, Predicate::Kind::Compare);
  EXPECT_EQ(e0.predicate->signal.kind, SignalKind::Altitude);
  EXPECT_EQ(e0.predicate->signal.drones, DroneSet{0});
  EXPECT_EQ(e0.predicate->op, CompareOp::LessEqual);
  EXPECT_DOUBLE_EQ(e0.predicate->threshold, 1.2);
  EXPECT_EQ(e0.predicate->unit, "m");

  const Expectation& e1 = s.expectations[1];
  EXPECT_EQ(e1.name, "line9");
  EXPECT_EQ(e1.text, "altitude(cf1) >= 0.97 m");
  EXPECT_EQ(e1.temporal, Temporal::Always);
  EXPECT_EQ(e1.from, 5 * kUsPerSecond);
  EXPECT_EQ(e1.to, 9 * kUsPerSecond);
  EXPECT_EQ(e1.predicate->op, CompareOp::GreaterEqual);
  EXPECT_DOUBLE_EQ(e1.predicate->threshold, 0.97);

  const Expectation& e2 = s.expectations[2];
  EXPECT_EQ(e2.temporal, Temporal::Eventually);
  EXPECT_EQ(e2.from, 0);
  EXPECT_EQ(e2.to, 4 * kUsPerSecond);
  EXPECT_DOUBLE_EQ(e2.predicate->threshold, 0.95);

  const Expectation& e3 = s.expectations[3];
  EXPECT_EQ(e3.name, "line11");
  EXPECT_EQ(e3.text, "landed(cf1)");
  EXPECT_EQ(e3.temporal, Temporal::Eventually);
  EXPECT_EQ(e3.to, 12 * kUsPerSecond);
  EXPECT_EQ(e3.predicate->kind, Predicate::Kind::Bool);
  EXPECT_EQ(e3.predicate->signal.kind, SignalKind::Landed);
  EXPECT_TRUE(signal_is_bool(e3.predicate->signal.kind));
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

}  // namespace
}  // namespace crazysim::dsl
