#include "runtime/radio/radio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>
#include <vector>

namespace crazysim::rt {
namespace {

using dsl::SimTime;
using Kind = dsl::LatencyModel::Kind;

dsl::RadioProfile profile(Kind kind = Kind::Constant, double a_s = 0, double b_s = 0) {
  dsl::RadioProfile p;
  p.uplink.kind = p.downlink.kind = kind;
  p.uplink.a_s = p.downlink.a_s = a_s;
  p.uplink.b_s = p.downlink.b_s = b_s;
  return p;
}

fw::CrtpPacket numbered(std::uint32_t n) {
  return fw::CrtpPacket::make(fw::CrtpPort::Console, 0, &n, sizeof n);
}
std::uint32_t number_of(const fw::CrtpPacket& p) {
  std::uint32_t n;
  std::memcpy(&n, p.data.data(), sizeof n);
  return n;
}

struct Delivery {
  int drone;
  std::uint32_t number;
  SimTime at;
};

// Sends through a radio and records, per packet number, when it was sent and delivered.
struct Rig {
  Radio radio;
  std::map<std::uint32_t, SimTime> sent_at;
  std::vector<Delivery> up, down;
  std::uint32_t next = 0;

  Rig(const std::vector<dsl::RadioProfile>& profiles, int drones, std::uint64_t seed = 1)
      : radio(profiles, std::vector<int>(drones, 0), seed) {}
  Rig(const std::vector<dsl::RadioProfile>& profiles, const std::vector<int>& of,
      std::uint64_t seed)
      : radio(profiles, of, seed) {}

  std::uint32_t up_send(SimTime now, int drone, bool* ok = nullptr, bool broadcast = false) {
    const std::uint32_t n = next++;
    sent_at[n] = now;
    const bool r = radio.send_uplink(now, drone, numbered(n), broadcast);
    if (ok) *ok = r;
    return n;
  }
  std::uint32_t down_send(SimTime now, int drone) {
    const std::uint32_t n = next++;
    sent_at[n] = now;
    radio.send_downlink(now, drone, numbered(n));
    return n;
  }
  void deliver(SimTime now) {
    radio.deliver_uplink(now, [&](int d, const fw::CrtpPacket& p) {
      up.push_back({d, number_of(p), now});
    });
    radio.deliver_downlink(now, [&](int d, const fw::CrtpPacket& p) {
      down.push_back({d, number_of(p), now});
    });
  }
  double latency_us(const Delivery& d) const { return double(d.at - sent_at.at(d.number)); }
};

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& xs) {
  double s = 0, s2 = 0;
  for (double x : xs) s += x;
  const double mean = s / xs.size();
  for (double x : xs) s2 += (x - mean) * (x - mean);
  return {mean, std::sqrt(s2 / xs.size())};
}

TEST(Radio, ZeroLatencyDeliversInTheSameTick) {
  Rig rig({profile()}, 3);
  for (SimTime t = 0; t < 5000; t += 1000) {
    rig.up_send(t, 1);
    rig.down_send(t, 2);
    rig.deliver(t);
    ASSERT_EQ(rig.up.size(), size_t(t / 1000 + 1));
    ASSERT_EQ(rig.down.size(), size_t(t / 1000 + 1));
    EXPECT_EQ(rig.up.back().at, t);
    EXPECT_EQ(rig.up.back().drone, 1);
    EXPECT_EQ(rig.down.back().drone, 2);
  }
  EXPECT_EQ(rig.radio.uplink_counters(1).sent, 5u);
  EXPECT_EQ(rig.radio.uplink_counters(1).delivered, 5u);
  EXPECT_EQ(rig.radio.uplink_counters(1).latency_histogram_ms.at(0), 5u);
  EXPECT_EQ(rig.radio.uplink_counters(0).sent, 0u);
  EXPECT_EQ(rig.radio.downlink_counters(2).delivered, 5u);
  EXPECT_EQ(rig.radio.in_flight(), 0u);
}

TEST(Radio, ConstantLatencyPerDirection) {
  auto p = profile(Kind::Constant, 3e-3);
  p.downlink.a_s = 7e-3;
  Rig rig({p}, 1);
  rig.up_send(1000, 0);
  rig.down_send(1000, 0);
  for (SimTime t = 1000; t <= 10000; t += 1000) rig.deliver(t);
  ASSERT_EQ(rig.up.size(), 1u);
  ASSERT_EQ(rig.down.size(), 1u);
  EXPECT_EQ(rig.up[0].at, 4000);
  EXPECT_EQ(rig.down[0].at, 8000);
  EXPECT_EQ(rig.radio.uplink_counters(0).latency_histogram_ms.size(), 4u);
  EXPECT_EQ(rig.radio.uplink_counters(0).latency_histogram_ms[3], 1u);
  EXPECT_EQ(rig.radio.downlink_counters(0).latency_histogram_ms[7], 1u);
}

TEST(Radio, DeliversInArrivalThenDroneThenSendingOrder) {
  auto p = profile(Kind::Constant, 2e-3);
  Rig rig({p}, 3);
  rig.up_send(0, 2);
  rig.up_send(0, 0);
  rig.up_send(0, 2);
  rig.up_send(1000, 1);  // arrives later
  rig.deliver(5000);
  ASSERT_EQ(rig.up.size(), 4u);
  EXPECT_EQ(rig.up[0].drone, 0);
  EXPECT_EQ(rig.up[1].number, 0u);
  EXPECT_EQ(rig.up[2].number, 2u);
  EXPECT_EQ(rig.up[3].drone, 1);
}

// Sparse traffic (one packet per 50 ms, far more than the latency spread): order
// preservation never holds a packet back, so the measured latencies have the profile's
// moments. Ticks of 10 us so that quantisation does not bias them.
TEST(Radio, SparseLatencyHasTheProfilesMoments) {
  for (auto [kind, a, b, mean, sd] :
       {std::make_tuple(Kind::Normal, 8e-3, 3e-3, 8000.0, 3000.0),
        std::make_tuple(Kind::Uniform, 2e-3, 12e-3, 7000.0, 10000.0 / std::sqrt(12.0))}) {
    Rig rig({profile(kind, a, b)}, 1, 5);
    for (SimTime t = 0; t < 3000 * 50000; t += 10) {
      if (t % 50000 == 0) rig.up_send(t, 0);
      rig.deliver(t);
    }
    std::vector<double> lat;
    for (const auto& d : rig.up) lat.push_back(rig.latency_us(d));
    ASSERT_GE(lat.size(), 2990u);
    const auto s = stats(lat);
    // standard error of the mean is sd / sqrt(3000) ~ 55 us; allow 4 of them + one tick.
    EXPECT_NEAR(s.mean, mean, 4 * sd / std::sqrt(3000.0) + 10) << int(kind);
    EXPECT_NEAR(s.sd, sd, 0.06 * sd) << int(kind);
  }
}

// Dense traffic (a packet every 1 ms, latency uniform 2..12 ms): a late packet holds
// back the ones behind it. The test replays the same seed on a sparse schedule to learn
// each packet's drawn latency, then checks that the dense run delivers every packet in
// order, exactly at max(sent + drawn, previous arrival), so its mean is higher and its
// spread lower than the profile's.
TEST(Radio, DenseTrafficKeepsOrderAndShiftsTheMean) {
  const auto p = profile(Kind::Uniform, 2e-3, 12e-3);
  const int n = 5000;
  std::vector<SimTime> drawn(n);
  {
    Rig sparse({p}, 1, 9);  // same draws (one per packet), never held back
    for (int i = 0; i < n; ++i) sparse.up_send(SimTime(i) * 100000, 0);
    for (SimTime t = 0; t <= SimTime(n) * 100000; t += 10) sparse.deliver(t);
    ASSERT_EQ(sparse.up.size(), size_t(n));
    for (const auto& d : sparse.up) drawn[d.number] = d.at - sparse.sent_at[d.number];
  }
  Rig dense({p}, 1, 9);
  for (int i = 0; i < n; ++i) dense.up_send(SimTime(i) * 1000, 0);
  for (SimTime t = 0; t <= SimTime(n) * 1000 + 20000; t += 10) dense.deliver(t);
  ASSERT_EQ(dense.up.size(), size_t(n));
  SimTime last = 0;
  std::vector<double> measured, nominal;
  for (int i = 0; i < n; ++i) {
    const SimTime arrival = std::max<SimTime>(SimTime(i) * 1000 + drawn[i], last);
    last = arrival;
    ASSERT_EQ(dense.up[i].number, std::uint32_t(i)) << "overtaken at " << i;
    ASSERT_EQ(dense.up[i].at, arrival) << i;
    measured.push_back(dense.latency_us(dense.up[i]));
    nominal.push_back(double(drawn[i]));
    ASSERT_GE(measured.back(), 2000);
  }
  EXPECT_NEAR(stats(nominal).mean, 7000, 150);
  EXPECT_GT(stats(measured).mean, stats(nominal).mean + 500);  // held back noticeably
  EXPECT_LT(stats(measured).sd, stats(nominal).sd);            // and less spread
}

TEST(Radio, RetriesAddLatencyInStepsOfTheRetryInterval) {
  auto p = profile(Kind::Constant, 2e-3);
  p.loss = 0.2;
  p.retries = 10;
  p.retry_interval_s = 0.5e-3;
  Rig rig({p}, 1, 3);
  const int n = 20000;
  int refused = 0;
  for (int i = 0; i < n; ++i) {
    bool ok = false;
    rig.up_send(SimTime(i) * 20000, 0, &ok);
    refused += !ok;
  }
  for (SimTime t = 0; t <= SimTime(n) * 20000; t += 100) rig.deliver(t);
  EXPECT_EQ(refused, 0);  // 0.2^11 per packet
  const auto& c = rig.radio.uplink_counters(0);
  EXPECT_EQ(c.sent, std::uint64_t(n));
  EXPECT_EQ(c.delivered, std::uint64_t(n));
  EXPECT_EQ(c.lost, 0u);
  // Retries per packet are geometric: mean p / (1 - p) = 0.25.
  EXPECT_NEAR(double(c.retried) / n, 0.25, 0.02);
  std::map<SimTime, int> by_latency;
  for (const auto& d : rig.up) ++by_latency[SimTime(rig.latency_us(d))];
  for (const auto& [lat, count] : by_latency) EXPECT_EQ((lat - 2000) % 500, 0) << lat;
  EXPECT_NEAR(by_latency[2000] / double(n), 0.8, 0.01);
  EXPECT_NEAR(by_latency[2500] / double(n), 0.16, 0.01);
}

TEST(Radio, DroppedAfterTheLastRetryAndTheSenderLearnsIt) {
  auto p = profile();
  p.loss = 0.9;
  p.retries = 2;
  Rig rig({p}, 2, 11);
  const int n = 10000;
  int refused = 0;
  for (int i = 0; i < n; ++i) {
    bool ok = false;
    rig.up_send(SimTime(i) * 10000, 0, &ok);
    refused += !ok;
    rig.radio.send_downlink(SimTime(i) * 10000, 1, numbered(0));
  }
  rig.deliver(SimTime(n) * 10000);
  const auto& c = rig.radio.uplink_counters(0);
  EXPECT_NEAR(refused / double(n), 0.729, 0.015);  // 0.9^3
  EXPECT_EQ(c.lost, std::uint64_t(refused));
  EXPECT_EQ(c.delivered + c.lost, c.sent);
  // Each lost packet made both retries.
  EXPECT_GE(c.retried, 2 * c.lost);
  const auto& dc = rig.radio.downlink_counters(1);
  EXPECT_NEAR(dc.lost / double(n), 0.729, 0.015);

  auto total = profile();
  total.loss = 1.0;
  total.retries = 4;
  Rig dead({total}, 1);
  bool ok = true;
  dead.up_send(0, 0, &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(dead.radio.uplink_counters(0).retried, 4u);
  EXPECT_EQ(dead.radio.uplink_counters(0).lost, 1u);
  dead.deliver(1000000);
  EXPECT_TRUE(dead.up.empty());
}

TEST(Radio, BroadcastIsLostOutrightWithoutRetries) {
  auto p = profile(Kind::Constant, 1e-3);
  p.loss = 0.3;
  Rig rig({p}, 4, 2);
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    bool ok = false;
    rig.up_send(SimTime(i) * 10000, i % 4, &ok, /*broadcast=*/true);
    EXPECT_TRUE(ok);  // no ack: the sender never knows
  }
  for (SimTime t = 0; t <= SimTime(n) * 10000 + 5000; t += 1000) rig.deliver(t);
  std::uint64_t lost = 0, delivered = 0;
  for (int d = 0; d < 4; ++d) {
    const auto& c = rig.radio.uplink_counters(d);
    EXPECT_EQ(c.retried, 0u);
    lost += c.lost;
    delivered += c.delivered;
  }
  EXPECT_NEAR(lost / double(n), 0.3, 0.02);
  EXPECT_EQ(lost + delivered, std::uint64_t(n));
  for (const auto& d : rig.up) EXPECT_EQ(rig.latency_us(d), 1000);  // never retried
}

TEST(Radio, BroadcastToManyDronesIsOneTransmission) {
  auto p = profile();
  p.bandwidth_pps = 1000;  // 1 ms per packet
  Rig rig({p}, 10);
  std::vector<int> all = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  rig.radio.send_broadcast(0, all, numbered(7));
  rig.deliver(1000);
  EXPECT_EQ(rig.up.size(), 10u);  // all arrive after one slot
  rig.up.clear();
  for (int d : all) rig.up_send(2000, d);  // unicast: one slot each
  for (SimTime t = 2000; t <= 20000; t += 1000) rig.deliver(t);
  ASSERT_EQ(rig.up.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(rig.up[i].at, 3000 + 1000 * i);
}

// A radio serves its drones in turn: a drone that floods it (a trajectory upload, say)
// delays each other drone by at most one of its packets, not by its whole backlog.
TEST(Radio, ASharedRadioServesItsDronesInTurn) {
  auto p = profile();
  p.bandwidth_pps = 1000;  // 1 ms per packet
  Rig rig({p}, 3);
  for (int k = 0; k < 50; ++k) rig.up_send(0, 0);
  const std::uint32_t one = rig.up_send(0, 1);
  rig.down_send(0, 2);  // either direction takes its turn
  const std::uint32_t later = rig.up_send(10000, 1);
  for (SimTime t = 0; t <= 100000; t += 1000) rig.deliver(t);
  ASSERT_EQ(rig.up.size(), 52u);
  ASSERT_EQ(rig.down.size(), 1u);
  std::map<std::uint32_t, SimTime> at;
  for (const auto& d : rig.up) at[d.number] = d.at;
  EXPECT_LE(at[one], 3000);            // served in the first turn, not after 50 ms
  EXPECT_LE(rig.down[0].at, 3000);     // so is drone 2's downlink packet
  EXPECT_LE(at[later], 10000 + 2000);  // a turn comes round every other packet
  SimTime last0 = 0;
  for (std::uint32_t n = 0; n < 50; ++n) last0 = std::max(last0, at[n]);
  EXPECT_EQ(last0, 53000);  // drone 0 still gets every free slot: 50 + 3 packets in 53 ms
  EXPECT_EQ(rig.radio.in_flight(), 0u);
}

// On a shared radio a packet's fate is decided when the radio serves it: the send cannot
// know, and a drop after the last retry shows in the counters once served.
TEST(Radio, ASharedRadioCountsDropsWhenItServesThePacket) {
  auto p = profile();
  p.bandwidth_pps = 1000;
  p.loss = 1.0;
  p.retries = 3;
  Rig rig({p}, 1);
  bool ok = false;
  rig.up_send(0, 0, &ok);
  EXPECT_TRUE(ok);
  EXPECT_EQ(rig.radio.uplink_counters(0).lost, 0u);
  EXPECT_EQ(rig.radio.in_flight(), 1u);
  rig.deliver(1000);
  EXPECT_EQ(rig.radio.uplink_counters(0).lost, 1u);
  EXPECT_EQ(rig.radio.uplink_counters(0).retried, 3u);
  EXPECT_EQ(rig.radio.in_flight(), 0u);
  EXPECT_TRUE(rig.up.empty());
}

// Each drone sends 50 packets a second, spread over the ticks. A radio moving 1000
// packets a second carries 20 drones; past that its queue, and the latency, grows.
double mean_latency_ms(int drones, double bandwidth_pps, int drones_per_radio,
                       double* late_ms = nullptr) {
  auto p = profile();
  p.bandwidth_pps = bandwidth_pps;
  p.drones_per_radio = drones_per_radio;
  Rig rig({p}, drones);
  const SimTime end = 2 * dsl::kUsPerSecond;
  for (SimTime t = 0; t < end; t += 1000) {
    for (int d = 0; d < drones; ++d)
      if ((t / 1000 + d) % 20 == 0) rig.up_send(t, d);
    rig.deliver(t);
  }
  for (SimTime t = end; rig.radio.in_flight() > 0; t += 1000) rig.deliver(t);  // drain
  double sum = 0, late = 0;
  int n_late = 0;
  for (const auto& d : rig.up) {
    sum += rig.latency_us(d);
    if (rig.sent_at[d.number] >= end - 200000) late += rig.latency_us(d), ++n_late;
  }
  if (late_ms) *late_ms = late / n_late / 1000;
  return sum / rig.up.size() / 1000;
}

TEST(Radio, SharedRadioSaturatesWithFleetSize) {
  // No bandwidth setting: no contention at any size.
  EXPECT_EQ(mean_latency_ms(40, 0, 0), 0);
  const double m10 = mean_latency_ms(10, 1000, 0);
  const double m20 = mean_latency_ms(20, 1000, 0);
  double late40 = 0, late60 = 0;
  const double m40 = mean_latency_ms(40, 1000, 0, &late40);
  const double m60 = mean_latency_ms(60, 1000, 0, &late60);
  EXPECT_LE(m10, 1.5);  // about one slot of airtime
  EXPECT_LE(m20, 2.0);
  EXPECT_GT(m40, 10 * m20);  // offered 2000 pps to a 1000 pps radio
  EXPECT_GT(m60, m40);
  EXPECT_GT(late40, 1.5 * m40);  // the queue keeps growing (linearly from 0)
  EXPECT_GT(late60, late40);
  std::printf(
      "mean latency ms: 10 drones %.2f, 20 %.2f, 40 %.1f (last 0.2 s %.1f), 60 %.1f (%.1f)\n", m10,
      m20, m40, late40, m60, late60);
  // The same 60 drones on radios of 15 drones each: 750 pps per radio, no saturation.
  EXPECT_LE(mean_latency_ms(60, 1000, 15), 2.0);
}

TEST(Radio, DronesAreGroupedIntoRadiosPerProfile) {
  auto a = profile();
  a.drones_per_radio = 2;
  auto b = profile();
  b.name = "b";
  Radio radio({a, b}, {0, 1, 0, 0, 1, 0, 0}, 1);
  EXPECT_EQ(radio.drone_count(), 7);
  EXPECT_EQ(radio.radio_of(0), radio.radio_of(2));
  EXPECT_EQ(radio.radio_of(3), radio.radio_of(5));
  EXPECT_NE(radio.radio_of(0), radio.radio_of(3));
  EXPECT_EQ(radio.radio_of(1), radio.radio_of(4));
  EXPECT_NE(radio.radio_of(1), radio.radio_of(0));
  EXPECT_EQ(radio.index_on_radio(0), 0);
  EXPECT_EQ(radio.index_on_radio(2), 1);
  EXPECT_EQ(radio.index_on_radio(6), 0);
  EXPECT_EQ(radio.index_on_radio(4), 1);
}

// Ids are a drone's place on its radio: unique per radio at any fleet size.
TEST(Radio, PlacesOnRadiosGiveIdsUniquePerRadio) {
  auto check_unique = [](const std::vector<RadioPlace>& places) {
    std::map<std::pair<int, int>, int> seen;
    for (std::size_t i = 0; i < places.size(); ++i) {
      EXPECT_GE(places[i].index_on_radio, 0);
      EXPECT_LT(places[i].index_on_radio, kMaxDronesPerRadio);
      EXPECT_EQ(seen.count({places[i].radio, places[i].index_on_radio}), 0u) << i;
      seen[{places[i].radio, places[i].index_on_radio}] = int(i);
    }
  };
  // 300 drones, no setting: the fewest radios that address them, evenly: 150 + 150.
  auto all = place_on_radios({profile()}, std::vector<int>(300, 0));
  check_unique(all);
  EXPECT_EQ(all[0].radio, 0);
  EXPECT_EQ(all[149].radio, 0);
  EXPECT_EQ(all[149].index_on_radio, 149);
  EXPECT_EQ(all[150].radio, 1);
  EXPECT_EQ(all[150].index_on_radio, 0);
  EXPECT_EQ(all[299].index_on_radio, 149);
  // 256 still fit one radio; 513 need three (171 + 171 + 171).
  EXPECT_EQ(place_on_radios({}, std::vector<int>(256, 0)).back().radio, 0);
  auto big = place_on_radios({}, std::vector<int>(513, 0));
  check_unique(big);
  EXPECT_EQ(big.back().radio, 2);
  EXPECT_EQ(big.back().index_on_radio, 170);
  // Radios of 16: ids 0..15 on each.
  auto p16 = profile();
  p16.drones_per_radio = 16;
  auto sixteen = place_on_radios({p16}, std::vector<int>(300, 0));
  check_unique(sixteen);
  EXPECT_EQ(sixteen[17].radio, 1);
  EXPECT_EQ(sixteen[17].index_on_radio, 1);
  EXPECT_EQ(sixteen.back().radio, 18);
  // A profile whose drones are far apart in the fleet (0..7 and 256..263): before, ids were
  // the drone index & 0xFF, and the two halves repeated 0..7 on one radio.
  std::vector<int> of(300, 0);
  for (int i = 0; i < 8; ++i) of[i] = of[256 + i] = 1;
  auto pair = profile();
  pair.drones_per_radio = 16;
  auto mixed = place_on_radios({p16, pair}, of);
  check_unique(mixed);
  EXPECT_EQ(mixed[0].radio, mixed[263].radio);
  EXPECT_EQ(mixed[256].index_on_radio, 8);
  // The radio model agrees.
  Radio radio({p16, pair}, of, 1);
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(radio.radio_of(i), mixed[i].radio);
    EXPECT_EQ(radio.index_on_radio(i), mixed[i].index_on_radio);
  }
}

TEST(Radio, OutagesDropUnicastAfterRetriesAndSpareOthers) {
  auto p = profile(Kind::Constant, 1e-3);
  p.retries = 10;
  p.retry_interval_s = 0.5e-3;
  Rig rig({p}, 2);
  rig.radio.add_outage(0, 1000000, 2000000);
  EXPECT_TRUE(rig.radio.in_outage(0, 1500000));
  EXPECT_FALSE(rig.radio.in_outage(0, 2000000));
  EXPECT_FALSE(rig.radio.in_outage(1, 1500000));
  bool ok = false;
  rig.up_send(500000, 0, &ok);
  EXPECT_TRUE(ok);
  rig.up_send(1500000, 0, &ok);
  EXPECT_FALSE(ok);  // all 11 attempts inside the outage
  rig.up_send(1500000, 1, &ok);
  EXPECT_TRUE(ok);  // the other drone is unaffected
  rig.up_send(1998000, 0, &ok);
  EXPECT_TRUE(ok);  // attempts 0..3 fail, attempt 4 at 2.000 s succeeds
  rig.up_send(3000000, 0, &ok, /*broadcast=*/true);
  rig.radio.add_outage(0, 3000000, 3001000);
  rig.up_send(3000500, 0, &ok, /*broadcast=*/true);
  EXPECT_TRUE(ok);
  for (SimTime t = 0; t <= 4000000; t += 100) rig.deliver(t);
  const auto& c = rig.radio.uplink_counters(0);
  EXPECT_EQ(c.lost, 2u);  // the unicast in the outage and the broadcast
  EXPECT_EQ(c.delivered, 3u);
  EXPECT_EQ(rig.latency_us(rig.up[2]), 2000 + 1000);  // 4 retries of 0.5 ms, then 1 ms
}

TEST(Radio, ProfileOutagesApplyToEveryDroneOfTheProfile) {
  auto p = profile();
  p.outages = {{dsl::Outage{100000, 200000}}};
  auto q = profile();
  Rig rig({p, q}, {0, 0, 1}, 1);
  for (int d = 0; d < 3; ++d) {
    bool ok = true;
    rig.up_send(150000, d, &ok);
    EXPECT_EQ(ok, d == 2) << d;
    EXPECT_EQ(rig.radio.send_downlink(150000, d, numbered(0)), d == 2) << d;
  }
}

std::vector<std::tuple<int, std::uint32_t, SimTime>> trace(std::uint64_t seed, bool extra_drone) {
  auto p = profile(Kind::Normal, 5e-3, 2e-3);
  p.loss = 0.1;
  p.retries = 3;
  Rig rig({p}, 3, seed);
  for (SimTime t = 0; t < 500000; t += 1000) {
    if (t % 3000 == 0) rig.up_send(t, 0);
    if (t % 7000 == 0) rig.down_send(t, 0);
    if (extra_drone) rig.up_send(t, 2), rig.down_send(t, 2);
    rig.deliver(t);
  }
  std::vector<std::tuple<int, std::uint32_t, SimTime>> out;
  // Drone 0 only, by send time rather than number (numbers shift with the extra drone).
  for (const auto& d : rig.up)
    if (d.drone == 0) out.emplace_back(0, std::uint32_t(rig.sent_at[d.number]), d.at);
  for (const auto& d : rig.down)
    if (d.drone == 0) out.emplace_back(1, std::uint32_t(rig.sent_at[d.number]), d.at);
  return out;
}

TEST(Radio, DeterministicFromTheSeedAndIndependentPerDrone) {
  const auto a = trace(17, false);
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, trace(17, false));
  EXPECT_NE(a, trace(18, false));
  // Another drone's traffic does not change this drone's draws (own link, own streams).
  EXPECT_EQ(a, trace(17, true));
}

}  // namespace
}  // namespace crazysim::rt
