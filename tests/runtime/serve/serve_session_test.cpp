// `crazysim serve` end to end: the real binary, real UDP sockets, the C++ client.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "runtime/client/crazyflie.h"
#include "runtime/client/udp_link.h"
#include "tests/runtime/serve/server_process.h"

namespace crazysim {
namespace {

using client::Crazyflie;

std::string fleet_scenario(int drones, const std::string& duration = "60 s") {
  std::string s = "scenario \"served fleet\"\nduration " + duration + "\nseed 1\n";
  for (int k = 0; k < drones; ++k)
    s += "drone cf" + std::to_string(k + 1) + " at (" + std::to_string(k % 4) + ", " +
         std::to_string(k / 4) + ", 0) m\n";
  s += "expect altitude(cf1) <= 1.5 m\n";
  return s;
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// Position estimates of a fleet from log blocks, with the firmware's timestamps: the tests
// wait for simulated time (a loaded machine may run the server slower than real time).
class Telemetry {
 public:
  struct Sample {
    std::uint32_t ms = 0;  // firmware time of the latest sample
    double x = 0, y = 0, z = 0, z_max = -1;
  };
  explicit Telemetry(int drones) : samples_(drones) {}
  void start(Crazyflie& cf, int k) {
    cf.start_log_block({"stateEstimate.x", "stateEstimate.y", "stateEstimate.z"}, 50,
                       [this, k](std::uint32_t ms, const std::vector<double>& v) {
                         std::lock_guard<std::mutex> lock(mutex_);
                         Sample& s = samples_[k];
                         s.ms = ms;
                         s.x = v[0], s.y = v[1], s.z = v[2];
                         s.z_max = std::max(s.z_max, v[2]);
                         changed_.notify_all();
                       });
  }
  Sample get(int k) {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_[k];
  }
  // The latest firmware time every drone has reported (0 before all have).
  std::uint32_t now_ms() {
    std::lock_guard<std::mutex> lock(mutex_);
    return now_locked();
  }
  // Waits until every drone has reported firmware time >= ms; false after 60 s of wall time.
  bool wait_until_ms(std::uint32_t ms) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(60), [&] { return now_locked() >= ms; });
  }

 private:
  std::uint32_t now_locked() const {
    std::uint32_t t = UINT32_MAX;
    for (const auto& s : samples_) t = std::min(t, s.ms);
    return t;
  }
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Sample> samples_;
};

TEST(Serve, SixteenDronesConnectAtOnceTakeOffAndLand) {
  const int n = 16;
  testing::ServerProcess server(fleet_scenario(n), n);
  ASSERT_TRUE(server.ok()) << server.output();
  client::ClientOptions options;
  options.cache = std::make_shared<client::TocCache>();
  // Before the clients: their receive threads call into it until they are destroyed (an
  // early return destroys in reverse order; ThreadSanitizer saw the race the other way).
  Telemetry telemetry(n);
  std::vector<std::unique_ptr<Crazyflie>> fleet;
  for (int k = 0; k < n; ++k) fleet.push_back(std::make_unique<Crazyflie>(server.uri(k), options));
  // The first drone fills the TOC cache; the other 15 then connect all at once.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_NO_THROW(fleet[0]->connect());
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<std::future<void>> connecting;
  for (int k = 1; k < n; ++k)
    connecting.push_back(std::async(std::launch::async, [&fleet, k] { fleet[k]->connect(); }));
  for (auto& c : connecting) ASSERT_NO_THROW(c.get());
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("first connection %.2f s, the other 15 at once %.2f s\n",
              std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
  int from_cache = 0;
  for (auto& cf : fleet) {
    ASSERT_TRUE(cf->connected());
    EXPECT_EQ(cf->protocol_version(), 12);
    EXPECT_GT(cf->param_toc().elements.size(), 10u);
    from_cache += cf->param_toc_from_cache();
  }
  EXPECT_EQ(from_cache, n - 1);  // the same firmware: its TOC CRC is known after the first

  for (int k = 0; k < n; ++k) telemetry.start(*fleet[k], k);
  ASSERT_TRUE(telemetry.wait_until_ms(1));
  for (auto& cf : fleet) cf->takeoff(1.0, 2.0);
  const std::uint32_t t_takeoff = telemetry.now_ms();
  ASSERT_TRUE(telemetry.wait_until_ms(t_takeoff + 3500));
  for (int k = 0; k < n; ++k) EXPECT_NEAR(telemetry.get(k).z, 1.0, 0.15) << "drone " << k;
  for (auto& cf : fleet) cf->land(0.0, 2.0);
  const std::uint32_t t_land = telemetry.now_ms();
  ASSERT_TRUE(telemetry.wait_until_ms(t_land + 3500));
  for (int k = 0; k < n; ++k) {
    EXPECT_LT(telemetry.get(k).z, 0.15) << "drone " << k;
    EXPECT_GT(telemetry.get(k).z_max, 0.85) << "drone " << k;
  }
  EXPECT_TRUE(server.running());
  fleet.clear();
  const int code = server.interrupt();
  EXPECT_EQ(code, 0) << server.output();
  EXPECT_NE(server.output().find("pass"), std::string::npos) << server.output();
  EXPECT_NE(server.output().find(" s behind the wall clock (at "), std::string::npos)
      << server.output();
}

// Eight drones for 4 s at 10000x (0.4 ms of wall time) cannot keep the pace on any
// machine: serve says how far behind it fell, as a warning while it flies and in its
// summary, rather than only the whole run's real-time factor.
TEST(Serve, SaysHowFarBehindTheWallClockItFell) {
  testing::ServerProcess server(fleet_scenario(8, "4 s"), 8, {"--speed", "10000"});
  ASSERT_TRUE(server.ok()) << server.output();
  EXPECT_EQ(server.wait(60000), 0) << server.output();
  const std::string& out = server.output();
  EXPECT_NE(out.find(" s behind the wall clock at "), std::string::npos) << out;
  EXPECT_NE(out.find("this machine does not fly the scenario at 10000x"), std::string::npos) << out;
  const auto at = out.find("real-time factor ");
  ASSERT_NE(at, std::string::npos) << out;
  const auto most = out.find("; at most ", at);
  ASSERT_NE(most, std::string::npos) << out;
  EXPECT_GT(std::stod(out.substr(most + 10)), 0.05) << out;
  EXPECT_NE(out.find(": it did not keep the pace", most), std::string::npos) << out;
}

TEST(Serve, MalformedDatagramsAreDroppedCountedAndHarmless) {
  testing::ServerProcess server(fleet_scenario(2), 2);
  ASSERT_TRUE(server.ok()) << server.output();
  {
    client::UdpLink raw(server.uri(0));
    std::vector<std::uint8_t> too_long(32, 0x2C), huge(1200, 0xFF);
    raw.send_raw("", 0);
    raw.send_raw(too_long.data(), too_long.size());
    raw.send_raw(huge.data(), huge.size());
    // Well-formed packets with bad content go to the firmware, which must survive them.
    for (int i = 0; i < 200; ++i) {
      std::uint8_t junk[31];
      for (int b = 0; b < 31; ++b)
        junk[b] = static_cast<std::uint8_t>((i * 131 + b * 17) ^ (b << 3));
      junk[0] &= 0xF3;  // any port but the link's echo (so nothing floods back)
      raw.send_raw(junk, 1 + (i % 31));
    }
  }
  sleep_s(0.3);
  ASSERT_TRUE(server.running()) << server.output();
  Crazyflie cf0(server.uri(0)), cf1(server.uri(1));
  ASSERT_NO_THROW(cf0.connect());
  ASSERT_NO_THROW(cf1.connect());
  EXPECT_TRUE(cf0.param("stabilizer.controller").has_value());
  EXPECT_TRUE(server.running());
  server.interrupt();
  EXPECT_NE(server.output().find("cf1: 3 malformed"), std::string::npos) << server.output();
  EXPECT_NE(server.output().find("cf2: 0 malformed"), std::string::npos) << server.output();
}

// Issue 23: five datagrams that crashed the server (reset, create a log block, three appends
// of nine ops of type 0, which log.c sizes as 0 bytes). Every drone and client must live on.
TEST(Serve, TheFiveLogDatagramsOfIssue23LeaveTheServerAnswering) {
  testing::ServerProcess server(fleet_scenario(2), 2);
  ASSERT_TRUE(server.ok()) << server.output();
  {
    client::UdpLink raw(server.uri(0));
    const std::uint8_t log_control = 0x5C | 1;  // port 5, link bits, channel 1
    const std::uint8_t reset[] = {log_control, 5};
    const std::uint8_t create[] = {log_control, 6, 1};
    std::uint8_t append[1 + 2 + 27] = {log_control, 7, 1};  // 9 x {type 0, variable 3}
    for (int i = 0; i < 9; ++i) append[3 + 3 * i + 1] = 3;
    raw.send_raw(reset, sizeof reset);
    raw.send_raw(create, sizeof create);
    for (int k = 0; k < 3; ++k) raw.send_raw(append, sizeof append);
    // The refusals come back: [7, 1, EINVAL] for each append.
    int refused = 0;
    fw::CrtpPacket p;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (refused < 3 && std::chrono::steady_clock::now() < end) {
      if (!raw.receive(p, 200)) continue;
      if (p.port() == 5 && p.channel() == 1 && p.size == 3 && p.data[0] == 7)
        refused += p.data[2] == 22;
    }
    EXPECT_EQ(refused, 3);
  }
  ASSERT_TRUE(server.running()) << server.output();
  // A normal client on the same drone and on the other one: connected (TOCs, params) and
  // logging the drone's state.
  Telemetry telemetry(2);  // before the clients, whose threads call into it
  Crazyflie cf0(server.uri(0)), cf1(server.uri(1));
  ASSERT_NO_THROW(cf0.connect());
  ASSERT_NO_THROW(cf1.connect());
  EXPECT_TRUE(cf0.param("stabilizer.controller").has_value());
  telemetry.start(cf0, 0);
  telemetry.start(cf1, 1);
  const std::uint32_t t0 = telemetry.wait_until_ms(1) ? telemetry.now_ms() : 0;
  EXPECT_TRUE(telemetry.wait_until_ms(t0 + 500)) << server.output();
  EXPECT_TRUE(server.running()) << server.output();
  server.interrupt();
}

// Issue 23: an app fault (a null write in cf1's out-of-tree controller at 0.5 s) stopped the
// whole server as an "internal error". It ends that drone: its link goes silent, as a
// crashed Crazyflie's; the other drone connects, flies and answers, and the fault is the
// run's error (exit 3) at the `app` line when the server stops.
TEST(Serve, AnAppFaultEndsItsDroneAndTheServerFliesOn) {
  const std::string app =
      std::string(CRAZYSIM_SOURCE_DIR) + "/tests/runtime/apps/data/crash_controller";
  const std::string scenario =
      "scenario \"one faulty app\"\nduration 60 s\nseed 1\n"
      "drone cf1 at (0, 0, 0) m {\n  app \"" +
      app + "\"\n}\ndrone cf2 at (1, 0, 0) m\n";
  testing::ServerProcess server(scenario, 2);
  ASSERT_TRUE(server.ok()) << server.output();
  Telemetry telemetry(1);  // before the client, whose thread calls into it
  Crazyflie cf2(server.uri(1));
  ASSERT_NO_THROW(cf2.connect());
  telemetry.start(cf2, 0);
  ASSERT_TRUE(telemetry.wait_until_ms(1500)) << server.output();  // past the fault
  ASSERT_TRUE(server.running()) << server.output();
  cf2.takeoff(0.5, 1.0);
  const std::uint32_t t_takeoff = telemetry.now_ms();
  ASSERT_TRUE(telemetry.wait_until_ms(t_takeoff + 2000)) << server.output();
  EXPECT_NEAR(telemetry.get(0).z, 0.5, 0.1);
  // An echo to the dead drone first, then a param read of the live one: once that answers,
  // the echo has been through the simulation too, and it was not answered.
  client::UdpLink dead(server.uri(0));
  dead.send(fw::CrtpPacket::make(fw::CrtpPort::Link, 0, {7}));
  EXPECT_TRUE(cf2.param("stabilizer.controller").has_value());
  fw::CrtpPacket in;
  EXPECT_FALSE(dead.receive(in, 300));
  EXPECT_TRUE(server.running()) << server.output();
  const int code = server.interrupt();
  const std::string& out = server.output();
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find("app_fault"), std::string::npos) << out;
  EXPECT_NE(out.find("app fault: drone cf1"), std::string::npos) << out;
  EXPECT_NE(out.find("crash.c:16"), std::string::npos) << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
}

TEST(Serve, ScanFindsTheServedDrones) {
  testing::ServerProcess server(fleet_scenario(2), 2);
  ASSERT_TRUE(server.ok()) << server.output();
  // The third port scanned is held by a silent socket of this test, so that no other test's
  // server (or client) can answer there meanwhile.
  const int silent = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  at.sin_port = htons(static_cast<std::uint16_t>(server.base_port + 2));
  if (::bind(silent, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) {
    ::close(silent);
    GTEST_SKIP() << "port " << server.base_port + 2 << " is taken by another process";
  }
  const auto found = client::scan_udp("127.0.0.1", server.base_port, 3, 200);
  ::close(silent);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], server.uri(0));
  EXPECT_EQ(found[1], server.uri(1));
  server.interrupt();
}

TEST(Serve, EndsAtTheScenarioDurationWithTheVerdict) {
  testing::ServerProcess server(fleet_scenario(1, "1 s"), 1, {"--speed", "4"});
  ASSERT_TRUE(server.ok()) << server.output();
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(server.wait(20000), 0) << server.output();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(wall, 10.0);  // 0.25 s at 4x on an idle machine
  EXPECT_NE(server.output().find("pass"), std::string::npos) << server.output();
}

// A trajectory uploaded through the memory port and flown, then a position-setpoint
// stream, as a cflib script would do it.
TEST(Serve, UploadedTrajectoryAndSetpointStreamAreFlown) {
  testing::ServerProcess server(fleet_scenario(1), 1);
  ASSERT_TRUE(server.ok()) << server.output();
  Telemetry telemetry(1);  // before the client, whose thread calls into it
  Crazyflie cf(server.uri(0));
  ASSERT_NO_THROW(cf.connect());
  telemetry.start(cf, 0);
  // x from 0 to 0.5 m in 2 s with zero velocity and acceleration at both ends, at 1 m.
  client::Poly4dPiece piece;
  piece.duration_s = 2.0f;
  piece.x = {0, 0, 0, 0.625f, -0.46875f, 0.09375f, 0, 0};
  piece.z[0] = 1.0f;
  ASSERT_EQ(cf.upload_trajectory({piece}), 132u);
  cf.define_trajectory(1, 0, 1);
  ASSERT_TRUE(telemetry.wait_until_ms(1));
  cf.takeoff(1.0, 1.5);
  ASSERT_TRUE(telemetry.wait_until_ms(telemetry.now_ms() + 2000));
  cf.start_trajectory(1, 1.0);
  const std::uint32_t t_start = telemetry.now_ms();
  ASSERT_TRUE(telemetry.wait_until_ms(t_start + 1000));
  EXPECT_GT(telemetry.get(0).x, 0.02);  // on its way (the PID position loop lags the reference)
  EXPECT_LT(telemetry.get(0).x, 0.45);
  EXPECT_NEAR(telemetry.get(0).z, 1.0, 0.1);
  ASSERT_TRUE(telemetry.wait_until_ms(t_start + 2500));
  EXPECT_NEAR(telemetry.get(0).x, 0.5, 0.05);
  // Streamed setpoints take over from the high-level commander: 20 Hz for 2 s.
  const std::uint32_t t_stream = telemetry.now_ms();
  while (telemetry.now_ms() < t_stream + 2000) {
    cf.send_position_setpoint(0.5, 0.4, 0.7, 0);
    sleep_s(0.05);
  }
  EXPECT_NEAR(telemetry.get(0).y, 0.4, 0.08);
  EXPECT_NEAR(telemetry.get(0).z, 0.7, 0.08);
  cf.send_notify_setpoints_stop();
  cf.land(0.0, 1.5);
  ASSERT_TRUE(telemetry.wait_until_ms(telemetry.now_ms() + 2000));
  EXPECT_LT(telemetry.get(0).z, 0.1);
  server.interrupt();
}

TEST(Serve, PlaysTheTimelineOnlyWhenAsked) {
  const std::string scenario = R"(scenario "timeline"
duration 3 s
seed 2
drone cf1 at (0, 0, 0) m
at 0.2 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
expect eventually altitude(cf1) >= 0.8 m by 2.5 s
)";
  {
    testing::ServerProcess server(scenario, 1, {"--timeline", "--speed", "3"});
    ASSERT_TRUE(server.ok()) << server.output();
    EXPECT_EQ(server.wait(30000), 0) << server.output();
    EXPECT_NE(server.output().find("playing the timeline"), std::string::npos);
  }
  {
    testing::ServerProcess server(scenario, 1, {"--speed", "3"});
    ASSERT_TRUE(server.ok()) << server.output();
    EXPECT_EQ(server.wait(30000), 1) << server.output();  // nobody flew it
  }
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// At the end of a session serve judges the scenario's expectations over the flight the
// clients made and writes them as check's --json and --junit reports would (one run): the
// verdict, each expectation's name and margin. A failing session exits 1 as check does.
TEST(Serve, WritesTheSessionsVerdictsToJsonAndJunit) {
  const std::string scenario = R"(scenario "reports"
duration 3 s
seed 2
drone cf1 at (0, 0, 0) m
at 0.2 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
expect up: eventually altitude(cf1) >= 0.8 m by 2.5 s
expect low: altitude(cf1) <= 0.5 m
)";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("crazysim-serve-reports-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string json = (dir / "s.json").string(), junit = (dir / "s.xml").string();
  {
    testing::ServerProcess server(scenario, 1,
                                  {"--timeline", "--speed", "3", "--json", json, "--junit", junit});
    ASSERT_TRUE(server.ok()) << server.output();
    EXPECT_EQ(server.wait(30000), 1) << server.output();  // `low` fails: it took off
  }
  const std::string j = slurp(json), x = slurp(junit);
  EXPECT_NE(j.find("\"verdict\": \"fail\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"name\": \"up\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"sim_time_s\": 3.0"), std::string::npos) << j;
  EXPECT_NE(x.find("name=\"up\""), std::string::npos) << x;
  EXPECT_NE(x.find("<failure"), std::string::npos) << x;
  // A report that cannot be written fails before serving, as check's does.
  testing::ServerProcess bad(scenario, 1, {"--json", (dir / "no" / "s.json").string()});
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.wait(10000), 2) << bad.output();
  std::filesystem::remove_all(dir);
}

// The round trip is measured in simulated time, not wall time: a loaded machine runs the
// server slower than real time, and the paced loop then catches up faster than real time,
// so wall-clock bounds on a 50 ms round trip are flaky. A log block streams the firmware's
// clock (a sample every 10 ms) on the same downlink as the reply, which keeps its order:
// if the last sample seen before sending the request was taken at t0, the request left
// after t0 + 25 ms (that sample's own trip), reached the firmware 25 ms later, and the
// first sample after the reply was taken no earlier than that: t_after >= t0 + 50 ms.
// Without the radio's latency it would be t0 + 10 ms or so.
TEST(Serve, ClientPacketsCrossTheRadioModel) {
  const std::string scenario = R"(scenario "slow radio"
duration 120 s
seed 3
radio { latency constant(25 ms) }
drone cf1 at (0, 0, 0) m
)";
  testing::ServerProcess server(scenario, 1);
  ASSERT_TRUE(server.ok()) << server.output();
  client::UdpLink link(server.uri(0));
  constexpr int kWaitMs = 20000;  // wall time: only "not stuck", whatever the load
  auto timestamp = [](const fw::CrtpPacket& p) {
    return std::uint32_t(p.data[1] | (p.data[2] << 8) | (p.data[3] << 16));
  };
  auto is_log_data = [](const fw::CrtpPacket& p) {
    return p.port() == 5 && p.channel() == 2 && p.size >= 4 && p.data[0] == 1;
  };
  // Waits for a packet `accept` takes; log samples seen on the way update `last_ms`.
  auto await = [&](auto accept, std::uint32_t& last_ms) -> std::optional<fw::CrtpPacket> {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(kWaitMs);
    fw::CrtpPacket p;
    while (std::chrono::steady_clock::now() < end) {
      if (!link.receive(p, 100)) continue;
      const bool log = is_log_data(p);
      if (accept(p)) return p;
      if (log) last_ms = timestamp(p);
    }
    return std::nullopt;
  };
  std::uint32_t last_ms = 0;
  auto control_reply = [](std::uint8_t cmd) {
    return [cmd](const fw::CrtpPacket& p) {
      return p.port() == 5 && p.channel() == 1 && p.size >= 3 && p.data[0] == cmd;
    };
  };
  // Block 1: log variable 0 as a u8 (only the timestamps matter), every 10 ms.
  link.send(fw::CrtpPacket::make(fw::CrtpPort::Log, 1, {6, 1, 0x11, 0, 0}));
  auto created = await(control_reply(6), last_ms);
  ASSERT_TRUE(created) << server.output();
  ASSERT_EQ(created->data[2], 0) << "create failed";
  link.send(fw::CrtpPacket::make(fw::CrtpPort::Log, 1, {3, 1, 1}));
  ASSERT_TRUE(await(control_reply(3), last_ms));
  for (int i = 0; i < 5; ++i) {
    // A fresh sample, then at once cflib's first request (link source).
    std::uint32_t t0 = 0;
    auto sample = await(is_log_data, last_ms);
    ASSERT_TRUE(sample);
    t0 = timestamp(*sample);
    for (fw::CrtpPacket queued; link.receive(queued, 0);)  // the latest one already here
      if (is_log_data(queued)) t0 = timestamp(queued);
    link.send(fw::CrtpPacket::make(fw::CrtpPort::Link, 1, {0}));
    std::uint32_t before = t0;
    auto reply = await([](const fw::CrtpPacket& p) { return p.port() == 15; }, before);
    ASSERT_TRUE(reply) << "no link source reply";
    std::uint32_t unused = 0;
    auto after = await(is_log_data, unused);
    ASSERT_TRUE(after);
    const std::uint32_t t_after = timestamp(*after);
    EXPECT_GE(t_after, t0 + 50) << "round " << i << ": sample at " << t0 << " ms, reply before "
                                << t_after << " ms";
    EXPECT_LT(before, t0 + 1000) << "round " << i;  // and not stuck (simulated time)
  }
  server.interrupt();
  EXPECT_NE(server.output().find("radio uplink"), std::string::npos) << server.output();
}

}  // namespace
}  // namespace crazysim
