// The client against a scripted stand-in for the firmware's CRTP services, so that the
// connection sequence, caching, retries and log decoding are tested without a server.
// (tests/runtime/serve/ flies real drones through `crazysim serve`.)
#include "runtime/client/crazyflie.h"

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "firmware/crazyflie.h"

namespace crazysim::client {
namespace {

using fw::CrtpPacket;
using fw::CrtpPort;

struct FakeVar {
  std::uint8_t type;
  std::string group, name;
  std::vector<std::uint8_t> value;  // params only
};

// Answers like the firmware; drops every `drop_every`-th reply to exercise retries.
class FakeDrone {
 public:
  std::vector<FakeVar> logs = {{7, "stateEstimate", "z", {}}, {2, "pm", "vbatMV", {}}};
  std::vector<FakeVar> params = {{0x06, "pid_rate", "roll_kp", {0, 0, 0x7A, 0x43}},  // 250.0f
                                 {0x08, "stabilizer", "estimator", {2}},
                                 {0x4A, "firmware", "revision", {7, 0, 0, 0}}};
  std::vector<std::uint8_t> trajectory_mem = std::vector<std::uint8_t>(4096, 0);
  std::map<std::string, int> requests;
  int drop_every = 0;
  int replies = 0;

  void handle(const CrtpPacket& p, std::deque<CrtpPacket>& out) {
    const auto d = p.data;
    auto reply = [&](CrtpPort port, int ch, std::vector<std::uint8_t> b) {
      if (drop_every && ++replies % drop_every == 0) return;
      out.push_back(CrtpPacket::make(port, static_cast<std::uint8_t>(ch), b.data(), b.size()));
    };
    const int port = p.port(), ch = p.channel();
    if (port == 15 && ch == 1) {
      ++requests["source"];
      std::vector<std::uint8_t> text(30, 0);
      std::memcpy(text.data(), "Bitcraze Crazyflie", 18);
      reply(CrtpPort::Link, 1, text);
    } else if (port == 13 && ch == 1 && d[0] == 0) {
      reply(CrtpPort::Platform, 1, {0, 12, 0, 0, 0});
    } else if ((port == 5 || port == 2) && ch == 0) {
      auto& vars = port == 5 ? logs : params;
      const CrtpPort cp = port == 5 ? CrtpPort::Log : CrtpPort::Param;
      if (d[0] == 3) {
        ++requests[port == 5 ? "log info" : "param info"];
        reply(cp, 0,
              {3, std::uint8_t(vars.size()), 0, 0x78, 0x56, 0x34, std::uint8_t(0x12 + port), 16,
               128});
      } else if (d[0] == 2) {
        ++requests[port == 5 ? "log item" : "param item"];
        const int id = d[1] | (d[2] << 8);
        if (id >= int(vars.size())) return reply(cp, 0, {2});
        std::vector<std::uint8_t> b = {2, d[1], d[2], vars[id].type};
        for (char c : vars[id].group) b.push_back(c);
        b.push_back(0);
        for (char c : vars[id].name) b.push_back(c);
        b.push_back(0);
        reply(cp, 0, b);
      }
    } else if (port == 5 && ch == 1) {
      if (d[0] == 5) reply(CrtpPort::Log, 1, {5, 0, 0});
      if (d[0] == 6) {
        created_types.assign(d.begin() + 2, d.begin() + p.size);
        reply(CrtpPort::Log, 1, {6, d[1], 0});
      }
      if (d[0] == 3) {
        period = d[2];
        reply(CrtpPort::Log, 1, {3, d[1], 0});
        // Two samples: z = 1.25 m, vbat = 3700 mV, timestamps 10 and 20 ms.
        for (std::uint8_t ts : {10, 20}) {
          std::vector<std::uint8_t> b = {d[1], ts, 0, 0, 0, 0, 0xA0, 0x3F, 0x74, 0x0E};
          out.push_back(CrtpPacket::make(CrtpPort::Log, 2, b.data(), b.size()));
        }
      }
    } else if (port == 4 && ch == 0) {
      if (d[0] == 1) reply(CrtpPort::Mem, 0, {1, 1});
      if (d[0] == 2)
        reply(CrtpPort::Mem, 0, {2, d[1], 0x12, 0, 0x10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    } else if (port == 4 && ch == 2) {
      ++requests["mem write"];
      std::uint32_t addr;
      std::memcpy(&addr, &d[1], 4);
      std::copy(d.begin() + 5, d.begin() + p.size, trajectory_mem.begin() + addr);
      reply(CrtpPort::Mem, 2, {d[0], d[1], d[2], d[3], d[4], 0});
    } else if (port == 4 && ch == 1) {
      std::uint32_t addr;
      std::memcpy(&addr, &d[1], 4);
      std::vector<std::uint8_t> b = {d[0], d[1], d[2], d[3], d[4], 0};
      b.insert(b.end(), trajectory_mem.begin() + addr, trajectory_mem.begin() + addr + d[5]);
      reply(CrtpPort::Mem, 1, b);
    } else if (port == 2 && ch == 1) {
      ++requests["param read"];
      const int id = d[0] | (d[1] << 8);
      std::vector<std::uint8_t> b = {d[0], d[1], 0};
      b.insert(b.end(), params[id].value.begin(), params[id].value.end());
      reply(CrtpPort::Param, 1, b);
    } else if (port == 2 && ch == 2) {
      const int id = d[0] | (d[1] << 8);
      params[id].value.assign(d.begin() + 2, d.begin() + p.size);
      reply(CrtpPort::Param, 2, std::vector<std::uint8_t>(d.begin(), d.begin() + p.size));
    } else if (port == 8) {
      hl.push_back(p);
    }
  }
  std::vector<std::uint8_t> created_types;
  int period = 0;
  std::vector<CrtpPacket> hl;
};

class FakeLink : public Link {
 public:
  explicit FakeLink(FakeDrone& drone) : drone_(drone) {}
  void send(const CrtpPacket& p) override {
    std::lock_guard<std::mutex> lock(mutex_);
    drone_.handle(p, queue_);
    ready_.notify_all();
  }
  bool receive(CrtpPacket& out, int timeout_ms) override {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                         [&] { return !queue_.empty(); }))
      return false;
    out = queue_.front();
    queue_.pop_front();
    return true;
  }

 private:
  FakeDrone& drone_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<CrtpPacket> queue_;
};

// The fake drone answers inside send(), so a reply is always waiting when the client
// starts to wait for it; only the client's receiver thread has to be scheduled. A short
// timeout would then resend under load (2 busy cores), and the exact request counts the
// tests assert would count the resends. So: patient options for the tests that count,
// short timeouts only where replies are dropped on purpose.
ClientOptions patient(std::shared_ptr<TocCache> cache = nullptr) {
  ClientOptions o;
  o.request_timeout_ms = 5000;
  o.attempts = 2;
  o.cache = std::move(cache);
  return o;
}
// For dropped replies: each drop costs one timeout.
ClientOptions fast() {
  ClientOptions o;
  o.request_timeout_ms = 50;
  o.attempts = 10;
  return o;
}

TEST(ClientCrazyflie, ConnectsAsCflibDoes) {
  FakeDrone drone;
  Crazyflie cf(std::make_unique<FakeLink>(drone), patient());
  cf.connect();
  EXPECT_TRUE(cf.connected());
  EXPECT_EQ(cf.protocol_version(), 12);
  ASSERT_EQ(cf.log_toc().elements.size(), 2u);
  EXPECT_EQ(cf.log_toc().elements[0].full_name(), "stateEstimate.z");
  EXPECT_EQ(cf.log_toc().crc, 0x17345678u);
  ASSERT_EQ(cf.param_toc().elements.size(), 3u);
  ASSERT_EQ(cf.memories().size(), 1u);
  EXPECT_EQ(cf.memories()[0].type, 0x12);
  EXPECT_EQ(cf.memories()[0].size, 4096u);
  EXPECT_EQ(cf.param("pid_rate.roll_kp"), 250.0);
  EXPECT_EQ(cf.param("stabilizer.estimator"), 2.0);
  EXPECT_EQ(cf.param("firmware.revision"), 7.0);
  EXPECT_EQ(drone.requests["param read"], 3);  // every param is read on connect
  EXPECT_FALSE(cf.log_toc_from_cache());
}

TEST(ClientCrazyflie, SecondConnectionTakesTheTocsFromTheCache) {
  auto cache = std::make_shared<TocCache>();
  FakeDrone a, b;
  Crazyflie first(std::make_unique<FakeLink>(a), patient(cache));
  first.connect();
  Crazyflie second(std::make_unique<FakeLink>(b), patient(cache));
  second.connect();
  EXPECT_EQ(a.requests["param item"], 3);
  EXPECT_EQ(b.requests["param item"], 0);
  EXPECT_EQ(b.requests["log item"], 0);
  EXPECT_EQ(b.requests["param info"], 1);  // the CRC is still asked for
  EXPECT_TRUE(second.param_toc_from_cache());
  EXPECT_EQ(second.param_toc().elements[1].full_name(), "stabilizer.estimator");
}

TEST(ClientCrazyflie, RetriesLostReplies) {
  FakeDrone drone;
  drone.drop_every = 3;
  Crazyflie cf(std::make_unique<FakeLink>(drone), fast());
  cf.connect();
  EXPECT_EQ(cf.param("pid_rate.roll_kp"), 250.0);
  EXPECT_GT(drone.requests["source"] + drone.requests["log item"] + drone.requests["param read"],
            8);
}

TEST(ClientCrazyflie, NamesTheStepThatGetsNoAnswer) {
  FakeDrone drone;
  drone.drop_every = 1;  // silent
  Crazyflie cf(std::make_unique<FakeLink>(drone), fast());
  try {
    cf.connect();
    FAIL() << "connected to a silent drone";
  } catch (const ClientError& e) {
    EXPECT_NE(std::string(e.what()).find("link source"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(cf.connected());
}

TEST(ClientCrazyflie, ParamsByName) {
  FakeDrone drone;
  Crazyflie cf(std::make_unique<FakeLink>(drone), patient());
  cf.connect();
  cf.set_param("pid_rate.roll_kp", 300);
  EXPECT_EQ(cf.param("pid_rate.roll_kp"), 300.0);
  float f;
  std::memcpy(&f, drone.params[0].value.data(), 4);
  EXPECT_EQ(f, 300.0f);
  EXPECT_EQ(cf.read_param("pid_rate.roll_kp"), 300.0);
  EXPECT_THROW(cf.set_param("firmware.revision", 1), ClientError);  // read-only
  EXPECT_THROW(cf.set_param("no.such", 1), ClientError);
  EXPECT_FALSE(cf.param("no.such"));
}

TEST(ClientCrazyflie, LogBlocksDecodeIntoCallbacks) {
  FakeDrone drone;
  Crazyflie cf(std::make_unique<FakeLink>(drone), patient());
  cf.connect();
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::pair<std::uint32_t, std::vector<double>>> got;
  const int id = cf.start_log_block({"stateEstimate.z", "pm.vbatMV"}, 100,
                                    [&](std::uint32_t ts, const std::vector<double>& v) {
                                      std::lock_guard<std::mutex> lock(m);
                                      got.emplace_back(ts, v);
                                      cv.notify_all();
                                    });
  EXPECT_EQ(id, 1);
  EXPECT_EQ(drone.period, 10);  // 100 ms in 10 ms units
  EXPECT_EQ(drone.created_types, (std::vector<std::uint8_t>{0x77, 0, 0, 0x22, 1, 0}));
  std::unique_lock<std::mutex> lock(m);
  ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(2), [&] { return got.size() == 2; }));
  EXPECT_EQ(got[0].first, 10u);
  EXPECT_EQ(got[1].first, 20u);
  EXPECT_EQ(got[0].second, (std::vector<double>{1.25, 3700}));
  EXPECT_THROW(cf.start_log_block({"no.such"}, 100, nullptr), ClientError);
}

TEST(ClientCrazyflie, TrajectoryUploadThroughTheMemoryPort) {
  FakeDrone drone;
  Crazyflie cf(std::make_unique<FakeLink>(drone), patient());
  cf.connect();
  Poly4dPiece piece;
  piece.x[0] = 1.0f;
  piece.z[1] = 0.5f;
  piece.yaw[7] = -2.0f;
  piece.duration_s = 3.0f;
  const std::uint32_t n = cf.upload_trajectory({piece, piece}, 132);
  EXPECT_EQ(n, 264u);
  EXPECT_EQ(drone.requests["mem write"], 11);  // 264 bytes in chunks of 25
  float f;
  std::memcpy(&f, &drone.trajectory_mem[132], 4);
  EXPECT_EQ(f, 1.0f);
  std::memcpy(&f, &drone.trajectory_mem[132 + 4 * 17], 4);
  EXPECT_EQ(f, 0.5f);
  std::memcpy(&f, &drone.trajectory_mem[132 + 4 * 31], 4);
  EXPECT_EQ(f, -2.0f);
  std::memcpy(&f, &drone.trajectory_mem[132 + 132 + 4 * 32], 4);
  EXPECT_EQ(f, 3.0f);
  const auto back = cf.read_memory(0, 132, 264);
  EXPECT_TRUE(std::equal(back.begin(), back.end(), drone.trajectory_mem.begin() + 132));
  EXPECT_THROW(cf.upload_trajectory(std::vector<Poly4dPiece>(40), 0), ClientError);  // > 4096 B
  cf.define_trajectory(1, 132, 2);
  cf.start_trajectory(1, 1.0);
  ASSERT_EQ(drone.hl.size(), 2u);
  EXPECT_EQ(drone.hl[0].data[0], 6);
  EXPECT_EQ(drone.hl[1].data[0], 13);
}

// The simulated firmware itself behind an in-process link, ticked 1 ms per 100 us of
// wall time on its own thread (no radio, no physics: it rests on the ground).
class FirmwareLink : public Link {
 public:
  FirmwareLink() : cf_(fw::PlatformConfig{}) {
    thread_ = std::thread([this] {
      while (running_) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& p : inbox_) cf_.receive(p);
          inbox_.clear();
          cf_.tick(fw::SensorInput{});
          for (const auto& p : cf_.outbox()) outbox_.push_back(p);
          cf_.outbox().clear();
          if (!outbox_.empty()) ready_.notify_all();
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
  }
  ~FirmwareLink() override {
    running_ = false;
    thread_.join();
  }
  void send(const CrtpPacket& p) override {
    std::lock_guard<std::mutex> lock(mutex_);
    inbox_.push_back(p);
  }
  bool receive(CrtpPacket& out, int timeout_ms) override {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                         [&] { return !outbox_.empty(); }))
      return false;
    out = outbox_.front();
    outbox_.pop_front();
    return true;
  }
  double firmware_param(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    return cf_.param(name).value_or(-1);
  }

 private:
  fw::Crazyflie cf_;
  std::atomic<bool> running_{true};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<CrtpPacket> inbox_;
  std::deque<CrtpPacket> outbox_;
};

TEST(ClientWithFirmware, ConnectsReadsAndWritesParamsLogsAndUploads) {
  auto link = std::make_unique<FirmwareLink>();
  FirmwareLink& fwl = *link;
  Crazyflie cf(std::move(link));
  cf.connect();
  EXPECT_EQ(cf.protocol_version(), 12);
  EXPECT_GT(cf.log_toc().elements.size(), 10u);
  EXPECT_GT(cf.param_toc().elements.size(), 10u);
  ASSERT_TRUE(cf.log_toc().find("stateEstimate.z"));
  ASSERT_TRUE(cf.param("stabilizer.controller").has_value());
  // Every value read over CRTP is the firmware's own.
  for (const auto& name : {"pid_rate.roll_kp", "posCtlPid.thrustBase", "stabilizer.estimator"}) {
    ASSERT_TRUE(cf.param(name).has_value()) << name;
    EXPECT_NEAR(*cf.param(name), fwl.firmware_param(name), 1e-6) << name;
  }
  cf.set_param("pid_rate.roll_kp", 260.5);
  EXPECT_NEAR(fwl.firmware_param("pid_rate.roll_kp"), 260.5, 1e-4);
  EXPECT_NEAR(cf.read_param("pid_rate.roll_kp"), 260.5, 1e-4);

  std::mutex m;
  std::condition_variable cv;
  std::vector<std::uint32_t> stamps;
  cf.start_log_block({"stateEstimate.z", "pm.vbat"}, 20,
                     [&](std::uint32_t ts, const std::vector<double>& v) {
                       std::lock_guard<std::mutex> lock(m);
                       stamps.push_back(ts);
                       cv.notify_all();
                     });
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(5), [&] { return stamps.size() >= 3; }));
    EXPECT_EQ(stamps[1] - stamps[0], 20u);  // firmware ms between samples
  }

  ASSERT_FALSE(cf.memories().empty());
  Poly4dPiece piece;
  piece.z[0] = 1.0f;
  piece.duration_s = 2.0f;
  EXPECT_EQ(cf.upload_trajectory({piece, piece, piece}), 3u * 132u);
  std::uint8_t traj_mem = 0;
  for (const auto& mem : cf.memories())
    if (mem.type == 0x12) traj_mem = mem.id;
  // Piece 1 starts at 132; its z c0 is the 17th float.
  const auto back = cf.read_memory(traj_mem, 132 + 16 * 4, 8);
  float z0, z1;
  std::memcpy(&z0, back.data(), 4);
  std::memcpy(&z1, back.data() + 4, 4);
  EXPECT_EQ(z0, 1.0f);
  EXPECT_EQ(z1, 0.0f);
}

}  // namespace
}  // namespace crazysim::client
