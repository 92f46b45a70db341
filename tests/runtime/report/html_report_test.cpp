#include "runtime/report/html_report.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/runtime/report/sample_run.h"

namespace crazysim::rt::report {
namespace {

using testing::broken_run;
using testing::sample_run;

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

TEST(HtmlReport, ShowsEveryPartOfARun) {
  std::string h = html_report({sample_run()});
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* part :
       {"Top view (x, y)", "Side view (x, z)", "Altitude", "Closest separation", "threshold 0.3 m",
        "Tracking error", "Radio uplink latency", "Margins over time", "apart (line 12)",
        "low (line 13)", "Replay", "class=\"replay-play\"", "class=\"replay-scrub\"",
        "window.onerror", "v-fail", "v-xfail", "hit the ground"})
    EXPECT_NE(h.find(part), std::string::npos) << part;
  EXPECT_GE(count(h, "<svg "), 8);
  EXPECT_EQ(count(h, "<svg "), count(h, "</svg>"));
}

RunResult run_in_a_room() {
  RunResult r = sample_run("b.scn", "latency=20ms");
  r.room = dsl::Box{{-3, -2, 0}, {3, 2, 3}};
  r.obstacles = {dsl::Obstacle::of(dsl::Cylinder{{1, 0.5, 0}, 0.2, 2}),
                 dsl::Obstacle::of(dsl::Box{{-1, -1, 0}, {-0.5, 1, 1}})};
  return r;
}

// The replay draws the room's walls and the obstacles under the drones, seen from above.
TEST(HtmlReport, TheReplayCarriesTheRoomAndTheObstacles) {
  const std::string h = html_report({run_in_a_room()});
  EXPECT_NE(h.find("\"room\":[-3.0,3.0,-2.0,2.0]"), std::string::npos);
  EXPECT_NE(h.find("\"boxes\":[[-1.0,-0.5,-1.0,1.0]]"), std::string::npos);
  EXPECT_NE(h.find("\"posts\":[[1.0,0.5,0.2]]"), std::string::npos);
  EXPECT_NE(h.find("grey: the obstacles"), std::string::npos);
  const std::string bare = html_report({sample_run()});
  EXPECT_NE(bare.find("\"room\":[]"), std::string::npos);
  EXPECT_EQ(bare.find("grey: the obstacles"), std::string::npos);
}

TEST(HtmlReport, ShowsStatisticsOverSeeds) {
  std::string html = html_report(testing::seed_sweep_runs());
  EXPECT_NE(html.find("<h2 id=\"seed-statistics\">Seed statistics</h2>"), std::string::npos);
  EXPECT_NE(html.find("1 statistical expectation over seed sweeps: 0 hold, 1 fail."),
            std::string::npos);
  EXPECT_NE(html.find("3 runs: 3 pass, 0 fail, 0 error; 1 over seeds: 0 pass, 1 fail."),
            std::string::npos);
  EXPECT_NE(html.find("<code>scenarios/gust.scn:13</code> <b>low</b>: <code>altitude(cf) &lt;= 2 "
                      "m</code> in 95 % of seeds</td><td>2 of 3 (3 needed)</td><td>-0.05 m (seed "
                      "2)</td><td>0.1 m</td>"),
            std::string::npos)
      << html;
  // Each seed's outcome, linked to its run.
  EXPECT_NE(html.find("<a href=\"#run-1\"><span class=\"v v-fail\" title=\"seed 2: fail, margin "
                      "-0.05 m\">2</span></a>"),
            std::string::npos);
  EXPECT_NE(html.find("this seed's outcome"), std::string::npos);
  EXPECT_EQ(html_report({testing::sample_run()}).find("Seed statistics"), std::string::npos);
}

// The radio's counters, both directions, per drone and summed over the fleet.
TEST(HtmlReport, RadioCountersPerDroneAndFleet) {
  std::string h = html_report({sample_run()});
  EXPECT_NE(h.find("Radio downlink latency"), std::string::npos);
  // cf1: uplink 1000 sent, 990 delivered, 25 retried, 10 lost, median in the 3 ms bucket,
  // p99 in the 6 ms one; downlink 3000, 2997, 40, 2, median 3 ms, p99 4 ms.
  EXPECT_NE(h.find("<tr><td>cf1</td><td>0</td><td>1000</td><td>990</td><td>25</td><td>10</td>"
                   "<td>3</td><td>6</td><td>3000</td><td>2997</td><td>40</td><td>2</td>"
                   "<td>3</td><td>4</td></tr>"),
            std::string::npos);
  EXPECT_NE(h.find("<tr class=\"fleet\"><th>all 2</th><th>1</th><td>2000</td><td>1980</td>"
                   "<td>50</td><td>20</td>"),
            std::string::npos);
}

TEST(HtmlReport, IsSelfContained) {
  std::string h = html_report({sample_run(), broken_run()});
  std::string no_ns = std::regex_replace(h, std::regex("xmlns=\"http://www.w3.org/2000/svg\""), "");
  no_ns = std::regex_replace(no_ns, std::regex("'http://www.w3.org/2000/svg'"), "");
  EXPECT_EQ(no_ns.find("http:"), std::string::npos);
  EXPECT_EQ(no_ns.find("https:"), std::string::npos);
  EXPECT_EQ(no_ns.find("<link"), std::string::npos);
  EXPECT_EQ(no_ns.find(" src="), std::string::npos);
  EXPECT_EQ(no_ns.find("@import"), std::string::npos);
  EXPECT_NE(h.find("unknown unit &#39;mx&#39;"), std::string::npos);
}

TEST(HtmlReport, DecimatesLargeFleets) {
  RunResult r = sample_run();
  for (int k = 2; k < 100; ++k) {
    DroneTrace d = r.traces[0];
    d.name = "cf" + std::to_string(k + 1);
    r.traces.push_back(d);
  }
  std::string h = html_report({r});
  EXPECT_NE(h.find("first 32 of 100 drones"), std::string::npos);
  for (int k = 2; k < 100; ++k) r.radio.push_back(r.radio[1]);
  h = html_report({r});
  EXPECT_NE(h.find("Radio counters of the first 32 of 100 drones"), std::string::npos);
  EXPECT_NE(h.find("<th>all 100</th>"), std::string::npos);
  EXPECT_LT(h.size(), 3'000'000u);
}

TEST(HtmlReport, ScriptDataCannotCloseItsElement) {
  RunResult r = sample_run();
  r.traces[0].name = "</script><b>x";
  std::string h = html_report({r});
  EXPECT_EQ(h.find("</script><b>x"), std::string::npos);
  EXPECT_NE(h.find("<\\/script><b>x"), std::string::npos);
}

// --- the report in a real browser -------------------------------------------------

std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::string cmd = std::string("command -v ") + name + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return name;
  }
  return "";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Loads the page headless and returns the DOM after its scripts ran.
std::string dump_dom(const std::string& chromium, const std::string& url, const std::string& dir) {
  std::string profile = dir + "/profile";
  std::string out = dir + "/dom.html", err = dir + "/chromium.log";
  std::string cmd = "rm -rf '" + profile + "' && mkdir -p '" + profile + "' && timeout 90 " +
                    chromium +
                    " --headless=new --no-sandbox --disable-dev-shm-usage --disable-gpu"
                    " --disable-background-networking --disable-component-update --disable-sync"
                    " --disable-quic --no-first-run --user-data-dir='" +
                    profile + "' --dump-dom '" + url + "' > '" + out + "' 2> '" + err + "'";
  int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd << "\n" << read_file(err);
  return read_file(out);
}

TEST(HtmlReportInChromium, RendersWithoutScriptErrorsAndTheReplayWorks) {
  std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (bash .ci/setup installs it)";
  char tmpl[] = "/tmp/crazysim-html-XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  std::string dir = tmpl;
  std::string page = dir + "/report.html";
  {
    std::ofstream f(page, std::ios::binary);
    f << html_report({sample_run("a.scn"), run_in_a_room(), broken_run()});
  }
  std::string dom = dump_dom(chromium, "file://" + page + "#selftest", dir);
  ASSERT_FALSE(dom.empty());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("<pre id=\"script-errors\"[^>]*>([^<]*)</pre>")))
      << dom.substr(0, 2000);
  EXPECT_EQ(m[1].str(), "") << "script errors in the report";
  EXPECT_NE(dom.find("data-replays=\"2\""), std::string::npos) << "the replay script did not run";
  EXPECT_NE(dom.find("selftest ok: 2 replays"), std::string::npos)
      << std::regex_replace(dom, std::regex("[\\s\\S]*<pre id=\"selftest\">"), "").substr(0, 500);
  // The replay drew its drones at finite positions.
  EXPECT_GE(count(dom, "<circle "), 4);
  EXPECT_EQ(dom.find("cx=\"NaN\""), std::string::npos);
  // The room's outline, its box and its post, drawn.
  EXPECT_EQ(count(dom, "fill=\"#d9d9d9\""), 2);
  EXPECT_EQ(count(dom, "fill=\"none\" stroke=\"#555\""), 1);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(HtmlReportInChromium, TheErrorHookCatchesABrokenScript) {
  // Guards the test above: a page whose script throws must show up as an error.
  std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (bash .ci/setup installs it)";
  char tmpl[] = "/tmp/crazysim-html-XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  std::string dir = tmpl;
  std::string h = html_report({sample_run()});
  h.replace(h.rfind("</body>"), 7, "<script>undefined_function_of_the_test();</script></body>");
  {
    std::ofstream f(dir + "/broken.html", std::ios::binary);
    f << h;
  }
  std::string dom = dump_dom(chromium, "file://" + dir + "/broken.html", dir);
  EXPECT_NE(dom.find("script error:"), std::string::npos);
  EXPECT_NE(dom.find("undefined_function_of_the_test"), std::string::npos);
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace crazysim::rt::report
