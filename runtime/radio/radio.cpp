#include "runtime/radio/radio.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <queue>

#include "runtime/radio/latency_sampler.h"
#include "runtime/radio/link_random.h"

namespace crazysim::rt {

std::uint8_t link_rssi_minus_dbm(double distance_m) {
  const double d = std::max(distance_m, 0.1);
  const double loss = 40.0 + 20.0 * std::log10(d);
  return static_cast<std::uint8_t>(std::clamp(std::lround(loss), 0L, 127L));
}

namespace {

using dsl::SimTime;

// Stream ids for LinkRandom: "uplink" and "dnlink" in ASCII.
constexpr std::uint64_t kUplinkStream = 0x75706c696e6bull;
constexpr std::uint64_t kDownlinkStream = 0x646e6c696e6bull;
constexpr std::size_t kMaxHistogramBuckets = 10000;  // 10 s; later arrivals go in the last

[[noreturn]] void fail(const char* what, int drone) {
  std::fprintf(stderr, "crazysim: radio: %s (drone %d)\n", what, drone);
  std::abort();
}

SimTime ceil_ns_to_us(std::int64_t ns) { return (ns + 999) / 1000; }

struct InFlight {
  SimTime arrival = 0;  // us
  SimTime sent = 0;     // us
  int drone = 0;
  std::uint64_t seq = 0;
  fw::CrtpPacket packet;
};

// Min-heap order: earliest arrival first, then drone, then sending order.
struct Later {
  bool operator()(const InFlight& a, const InFlight& b) const {
    if (a.arrival != b.arrival) return a.arrival > b.arrival;
    if (a.drone != b.drone) return a.drone > b.drone;
    return a.seq > b.seq;
  }
};

// Everything about one drone in one direction.
struct DirectionalLink {
  const LatencySampler* latency = nullptr;
  LinkRandom random;
  SimTime last_arrival = 0;
  LinkStats counters;
  explicit DirectionalLink(LinkRandom r) : random(r) {}
};

struct Direction {
  std::vector<DirectionalLink> links;  // per drone
  std::priority_queue<InFlight, std::vector<InFlight>, Later> queue;
  std::uint64_t next_seq = 0;
};

bool same_packet(const fw::CrtpPacket& a, const fw::CrtpPacket& b) {
  return a.header == b.header && a.size == b.size &&
         std::equal(a.data.begin(), a.data.begin() + a.size, b.data.begin());
}

// A packet waiting for its turn on a shared radio.
struct Waiting {
  bool uplink = true;
  SimTime sent = 0;  // us
  fw::CrtpPacket packet;
  std::vector<int> drones;  // a broadcast's receivers on this radio (empty: unicast)
};

// One physical radio shared by a group of drones. With a bandwidth it serves its drones in
// turn: each drone has a queue (both directions, in sending order) and so does the radio's
// broadcast traffic; whenever the radio is free it serves the head of the next queue, in
// cyclic order after the last one served, among those with a packet sent by then.
struct SharedRadio {
  std::int64_t slot_ns = 0;  // airtime of one packet; 0 = unlimited bandwidth
  std::int64_t free_at_ns = 0;
  std::vector<int> members;                 // drones, in drone order
  std::vector<std::deque<Waiting>> queues;  // per member, then one for broadcasts
  std::size_t waiting = 0;
  std::size_t last_served = 0;  // index into queues
};

struct DroneLink {
  int profile = 0;
  int radio = 0;
  int index_on_radio = 0;
  std::size_t member = 0;  // its queue on a shared radio
  std::vector<dsl::Outage> outages;
};

}  // namespace

struct Radio::Impl {
  std::vector<dsl::RadioProfile> profiles;
  std::vector<LatencySampler> uplink_latency, downlink_latency;  // per profile
  std::vector<std::int64_t> retry_ns;                            // per profile
  std::vector<DroneLink> drones;
  std::vector<SharedRadio> radios;
  Direction up, down;

  void check(int drone) const {
    if (drone < 0 || drone >= static_cast<int>(drones.size())) fail("no such drone", drone);
  }

  bool outage_at(int drone, SimTime t) const {
    for (const auto& o : drones[drone].outages)
      if (t >= o.from && t < o.to) return true;
    return false;
  }

  // One attempt at `t_ns`: fails in an outage or with the profile's loss probability.
  // The loss draw is taken whenever loss > 0, outage or not, so that an outage does not
  // shift the stream of later packets differently from a loss.
  bool attempt_ok(int drone, DirectionalLink& link, std::int64_t t_ns) {
    const double loss = profiles[drones[drone].profile].loss;
    bool ok = !outage_at(drone, t_ns / 1000);
    if (loss > 0 && link.random.uniform() < loss) ok = false;
    return ok;
  }

  void enqueue(Direction& dir, int drone, SimTime now, std::int64_t done_ns,
               const fw::CrtpPacket& packet) {
    DirectionalLink& link = dir.links[drone];
    SimTime arrival = ceil_ns_to_us(done_ns) + link.latency->draw(link.random);
    arrival = std::max(arrival, link.last_arrival);  // never overtake an earlier packet
    link.last_arrival = arrival;
    dir.queue.push(InFlight{arrival, now, drone, dir.next_seq++, packet});
  }

  // Attempts of a unicast packet from `start_ns`; enqueues it when one succeeds. Returns
  // false when it is dropped after its last retry, and when the radio is free again.
  bool transmit_unicast(Direction& dir, SimTime sent, int drone, const fw::CrtpPacket& packet,
                        std::int64_t start_ns, std::int64_t& done_ns) {
    DirectionalLink& link = dir.links[drone];
    const DroneLink& d = drones[drone];
    const SharedRadio& radio = radios[d.radio];
    const int attempts = 1 + std::max(0, profiles[d.profile].retries);
    const std::int64_t step_ns = radio.slot_ns + retry_ns[d.profile];
    int made = 0;
    bool ok = false;
    while (made < attempts && !ok) ok = attempt_ok(drone, link, start_ns + step_ns * made++);
    link.counters.retried += static_cast<std::uint64_t>(made - 1);
    done_ns = start_ns + step_ns * (made - 1) + radio.slot_ns;
    if (!ok) {
      ++link.counters.lost;
      return false;
    }
    enqueue(dir, drone, sent, done_ns, packet);
    return true;
  }

  // A broadcast reaches each drone or not (one attempt, no ack).
  void transmit_broadcast(SimTime sent, int drone, const fw::CrtpPacket& packet,
                          std::int64_t start_ns, std::int64_t slot_ns) {
    DirectionalLink& link = up.links[drone];
    if (!attempt_ok(drone, link, start_ns)) {
      ++link.counters.lost;
      return;
    }
    enqueue(up, drone, sent, start_ns + slot_ns, packet);
  }

  bool send_unicast(Direction& dir, SimTime now, int drone, const fw::CrtpPacket& packet) {
    check(drone);
    ++dir.links[drone].counters.sent;
    const DroneLink& d = drones[drone];
    SharedRadio& radio = radios[d.radio];
    if (radio.slot_ns > 0) {  // waits for its turn; its fate is known when served
      radio.queues[d.member].push_back(Waiting{&dir == &up, now, packet, {}});
      ++radio.waiting;
      return true;
    }
    std::int64_t done_ns = 0;
    return transmit_unicast(dir, now, drone, packet, now * 1000, done_ns);
  }

  void send_broadcast_one(SimTime now, int drone, const fw::CrtpPacket& packet) {
    check(drone);
    ++up.links[drone].counters.sent;
    SharedRadio& radio = radios[drones[drone].radio];
    if (radio.slot_ns == 0) {
      transmit_broadcast(now, drone, packet, now * 1000, 0);
      return;
    }
    // The same packet sent to several drones of the radio at one instant: one transmission.
    auto& q = radio.queues.back();
    if (!q.empty() && q.back().sent == now && same_packet(q.back().packet, packet)) {
      q.back().drones.push_back(drone);
      return;
    }
    q.push_back(Waiting{true, now, packet, {drone}});
    ++radio.waiting;
  }

  // Serves, in turn, every transmission of a shared radio that starts before `horizon` us
  // (every packet sent before then is known by the time deliver_*(horizon) runs).
  void advance(SharedRadio& radio, SimTime horizon) {
    const std::size_t n = radio.queues.size();
    while (radio.waiting > 0) {
      SimTime first = 0;
      bool any = false;
      for (const auto& q : radio.queues)
        if (!q.empty() && (!any || q.front().sent < first)) first = q.front().sent, any = true;
      const std::int64_t start_ns = std::max(radio.free_at_ns, first * 1000);
      if (start_ns >= horizon * 1000) return;
      // The next queue after the last one served with a packet sent by `start_ns`.
      std::size_t k = radio.last_served;
      for (std::size_t step = 1; step <= n; ++step) {
        const std::size_t c = (radio.last_served + step) % n;
        if (!radio.queues[c].empty() && radio.queues[c].front().sent * 1000 <= start_ns) {
          k = c;
          break;
        }
      }
      Waiting w = std::move(radio.queues[k].front());
      radio.queues[k].pop_front();
      --radio.waiting;
      radio.last_served = k;
      if (w.drones.empty()) {
        const int drone = radio.members[k];
        std::int64_t done_ns = 0;
        transmit_unicast(w.uplink ? up : down, w.sent, drone, w.packet, start_ns, done_ns);
        radio.free_at_ns = done_ns;
      } else {
        for (int drone : w.drones)
          transmit_broadcast(w.sent, drone, w.packet, start_ns, radio.slot_ns);
        radio.free_at_ns = start_ns + radio.slot_ns;
      }
    }
  }

  void advance_all(SimTime horizon) {
    for (auto& r : radios)
      if (r.waiting > 0) advance(r, horizon);
  }

  static void deliver(Direction& dir, SimTime now, const Sink& sink) {
    while (!dir.queue.empty() && dir.queue.top().arrival <= now) {
      const InFlight f = dir.queue.top();
      dir.queue.pop();
      LinkStats& c = dir.links[f.drone].counters;
      ++c.delivered;
      std::size_t bucket = static_cast<std::size_t>((f.arrival - f.sent) / 1000);
      bucket = std::min(bucket, kMaxHistogramBuckets - 1);
      if (c.latency_histogram_ms.size() <= bucket) c.latency_histogram_ms.resize(bucket + 1, 0);
      ++c.latency_histogram_ms[bucket];
      c.last_latency_us = f.arrival - f.sent;
      if (sink) sink(f.drone, f.packet);  // may send more packets: f is a copy
    }
  }
};

std::vector<RadioPlace> place_on_radios(const std::vector<dsl::RadioProfile>& profiles,
                                        const std::vector<int>& profile_of_drone) {
  const int n = static_cast<int>(profile_of_drone.size());
  std::vector<RadioPlace> out(n);
  int radios = 0;
  // The default profile when none is given: an ideal link (what Radio uses then).
  const int profile_count = std::max<int>(1, static_cast<int>(profiles.size()));
  for (int p = 0; p < profile_count; ++p) {
    std::vector<int> users;
    for (int i = 0; i < n; ++i)
      if (profile_of_drone[i] == p) users.push_back(i);
    if (users.empty()) continue;
    const int count = static_cast<int>(users.size());
    const int asked = p < static_cast<int>(profiles.size()) ? profiles[p].drones_per_radio : 0;
    // Radio r gets `size(r)` consecutive users: the first `larger` radios one more.
    int groups = 0, base = 0, larger = 0;
    if (asked > 0) {
      const int per = std::min(asked, kMaxDronesPerRadio);
      groups = (count + per - 1) / per;
      base = per;  // all full but the last
    } else {
      groups = (count + kMaxDronesPerRadio - 1) / kMaxDronesPerRadio;
      base = count / groups;
      larger = count % groups;
    }
    int k = 0;
    for (int g = 0; g < groups; ++g) {
      const int size = asked > 0 ? std::min(base, count - k) : base + (g < larger ? 1 : 0);
      for (int j = 0; j < size; ++j, ++k) out[users[k]] = RadioPlace{radios + g, j};
    }
    radios += groups;
  }
  return out;
}

Radio::Radio(const std::vector<dsl::RadioProfile>& profiles,
             const std::vector<int>& profile_of_drone, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  impl.profiles = profiles;
  if (impl.profiles.empty()) impl.profiles.emplace_back();  // an ideal link
  for (const auto& p : impl.profiles) {
    impl.uplink_latency.emplace_back(p.uplink);
    impl.downlink_latency.emplace_back(p.downlink);
    impl.retry_ns.push_back(std::max<std::int64_t>(0, std::llround(p.retry_interval_s * 1e9)));
  }
  const int n = static_cast<int>(profile_of_drone.size());
  impl.drones.resize(n);
  for (int i = 0; i < n; ++i) {
    const int p = profile_of_drone[i];
    if (p < 0 || p >= static_cast<int>(impl.profiles.size())) fail("radio profile out of range", i);
  }
  const std::vector<RadioPlace> places = place_on_radios(impl.profiles, profile_of_drone);
  for (int i = 0; i < n; ++i) {
    const RadioPlace& place = places[i];
    // Radios are numbered per profile, so they may first appear out of order.
    if (place.radio >= static_cast<int>(impl.radios.size())) impl.radios.resize(place.radio + 1);
    const auto& prof = impl.profiles[profile_of_drone[i]];
    impl.radios[place.radio].slot_ns =
        prof.bandwidth_pps > 0 ? std::max<std::int64_t>(1, std::llround(1e9 / prof.bandwidth_pps))
                               : 0;
    impl.drones[i].radio = place.radio;
    impl.drones[i].index_on_radio = place.index_on_radio;
    impl.drones[i].member = impl.radios[place.radio].members.size();
    impl.radios[place.radio].members.push_back(i);
  }
  for (auto& r : impl.radios) r.queues.resize(r.members.size() + 1);  // + broadcasts
  for (int i = 0; i < n; ++i) {
    const int p = profile_of_drone[i];
    impl.drones[i].profile = p;
    impl.drones[i].outages = impl.profiles[p].outages;
    impl.up.links.emplace_back(LinkRandom(seed, i, kUplinkStream));
    impl.up.links.back().latency = &impl.uplink_latency[p];
    impl.down.links.emplace_back(LinkRandom(seed, i, kDownlinkStream));
    impl.down.links.back().latency = &impl.downlink_latency[p];
  }
}

Radio::~Radio() = default;

bool Radio::send_uplink(dsl::SimTime now, int drone, const fw::CrtpPacket& packet, bool broadcast) {
  if (broadcast) {
    impl_->send_broadcast_one(now, drone, packet);
    return true;
  }
  return impl_->send_unicast(impl_->up, now, drone, packet);
}

bool Radio::send_downlink(dsl::SimTime now, int drone, const fw::CrtpPacket& packet) {
  return impl_->send_unicast(impl_->down, now, drone, packet);
}

void Radio::send_broadcast(dsl::SimTime now, const std::vector<int>& drones,
                           const fw::CrtpPacket& packet) {
  for (int d : drones) impl_->send_broadcast_one(now, d, packet);
}

void Radio::deliver_uplink(dsl::SimTime now, const Sink& sink) {
  impl_->advance_all(now);
  Impl::deliver(impl_->up, now, sink);
}

void Radio::deliver_downlink(dsl::SimTime now, const Sink& sink) {
  impl_->advance_all(now);
  Impl::deliver(impl_->down, now, sink);
}

void Radio::add_outage(int drone, dsl::SimTime from, dsl::SimTime to) {
  impl_->check(drone);
  if (to > from) impl_->drones[drone].outages.push_back(dsl::Outage{from, to});
}

bool Radio::in_outage(int drone, dsl::SimTime t) const {
  impl_->check(drone);
  return impl_->outage_at(drone, t);
}

const LinkStats& Radio::uplink_counters(int drone) const {
  impl_->check(drone);
  return impl_->up.links[drone].counters;
}

const LinkStats& Radio::downlink_counters(int drone) const {
  impl_->check(drone);
  return impl_->down.links[drone].counters;
}

int Radio::drone_count() const { return static_cast<int>(impl_->drones.size()); }

int Radio::radio_of(int drone) const {
  impl_->check(drone);
  return impl_->drones[drone].radio;
}

int Radio::index_on_radio(int drone) const {
  impl_->check(drone);
  return impl_->drones[drone].index_on_radio;
}

std::size_t Radio::in_flight() const {
  std::size_t waiting = 0;
  for (const auto& r : impl_->radios) waiting += r.waiting;
  return waiting + impl_->up.queue.size() + impl_->down.queue.size();
}

}  // namespace crazysim::rt
