#include "runtime/ground/mocap.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "firmware/quatcompress.h"
#include "runtime/client/packets.h"

namespace crazysim::rt {

namespace {
constexpr double kMarkerSpreadM = 0.05;

std::int16_t to_mm(float m) {
  const float mm = std::round(m * 1000.0f);
  return static_cast<std::int16_t>(std::clamp(mm, -32767.0f, 32767.0f));
}

void put16(std::uint8_t*& p, std::int16_t v) {
  std::memcpy(p, &v, 2);  // little-endian host, as the wire
  p += 2;
}
}  // namespace

MotionCapture::MotionCapture(const std::vector<MocapTarget>& targets, std::uint64_t seed,
                             MocapSending sending) {
  auto group_size = [&](int group) {
    return std::count_if(targets.begin(), targets.end(),
                         [&](const MocapTarget& t) { return t.group == group; });
  };
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const MocapTarget& t = targets[k];
    const auto size = sending == MocapSending::Auto ? group_size(t.group) : 0;
    const bool packed = sending == MocapSending::PackedBroadcast ||
                        (sending == MocapSending::Auto && size >= 2 && size <= kMaxBroadcastGroup);
    noise_.emplace_back(seed, t.drone, rt::Stream::Mocap);
    const double rate = t.spec.rate_hz > 0 ? t.spec.rate_hz : 100;
    Stream key;
    key.period = std::max<dsl::SimTime>(1000, dsl::seconds_to_time(1.0 / rate));
    key.latency = std::max<dsl::SimTime>(0, dsl::seconds_to_time(t.spec.latency_s));
    key.noise_m = std::max(0.0, t.spec.noise_m);
    key.pose = t.spec.send_pose;
    key.packed = packed;
    key.group = t.group;
    auto same = std::find_if(streams_.begin(), streams_.end(), [&](const Stream& s) {
      return s.period == key.period && s.latency == key.latency && s.noise_m == key.noise_m &&
             s.pose == key.pose && s.group == key.group;
    });
    if (same == streams_.end()) same = streams_.insert(streams_.end(), key);
    same->members.push_back(static_cast<int>(k));
    same->targets.push_back(t);
  }
}

void MotionCapture::capture(dsl::SimTime now, const World& world) {
  for (const Stream& s : streams_) {
    // A frame is due at the first tick (1 ms) at or after each multiple of the period, so that
    // a rate whose period is no whole number of ticks (30 Hz: 33.333 ms) still sends its frames
    // (on average at the rate): `now % period == 0` held only every 33 s there.
    if (now % s.period >= 1000) continue;
    seen_.clear();
    for (std::size_t m = 0; m < s.members.size(); ++m) {
      const MocapTarget& t = s.targets[m];
      RandomStream& rng = noise_[s.members[m]];
      const DroneTruth& truth = world.truth(t.drone);
      Eigen::Vector3d p = truth.position_m;
      Eigen::Quaterniond q = truth.attitude;
      if (s.noise_m > 0) {
        for (int a = 0; a < 3; ++a) p[a] += s.noise_m * rng.normal();
        const double ang = s.noise_m / kMarkerSpreadM;
        Eigen::Vector3d e(ang * rng.normal(), ang * rng.normal(), ang * rng.normal());
        if (e.norm() > 0) q = Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.normalized())) * q;
      }
      q.normalize();
      Seen seen{t.radio_id,
                t.drone,
                {float(p.x()), float(p.y()), float(p.z())},
                {float(q.x()), float(q.y()), float(q.z()), float(q.w())}};
      seen_.push_back(seen);
    }
    emit(s, now + s.latency, seen_);
  }
}

void MotionCapture::emit(const Stream& s, dsl::SimTime send_time, const std::vector<Seen>& seen) {
  if (!s.packed) {
    for (const Seen& d : seen) {
      MocapPacket out;
      out.send_time = send_time;
      out.drone = d.drone;
      out.packet = s.pose ? client::packets::ext_pose(d.pos[0], d.pos[1], d.pos[2],
                                                      {d.quat[0], d.quat[1], d.quat[2], d.quat[3]})
                          : client::packets::ext_position(d.pos[0], d.pos[1], d.pos[2]);
      pending_.push_back(out);
    }
    return;
  }
  const int per_packet = s.pose ? 2 : 4;
  for (std::size_t i = 0; i < seen.size(); i += per_packet) {
    const int n = static_cast<int>(std::min<std::size_t>(per_packet, seen.size() - i));
    std::uint8_t ids[4];
    float pos[4][3];
    float quat[4][4];
    for (int k = 0; k < n; ++k) {
      ids[k] = seen[i + k].id;
      std::memcpy(pos[k], seen[i + k].pos, sizeof pos[k]);
      std::memcpy(quat[k], seen[i + k].quat, sizeof quat[k]);
    }
    MocapPacket out;
    out.send_time = send_time;
    out.group = s.group;
    out.packet = s.pose ? ext_pose_packed(ids, pos, quat, n) : ext_position_packed(ids, pos, n);
    pending_.push_back(out);
  }
}

void MotionCapture::take_due(dsl::SimTime now, std::vector<MocapPacket>& out) {
  // Stable: packets of the same send time keep their capture order.
  auto split = std::stable_partition(pending_.begin(), pending_.end(),
                                     [now](const MocapPacket& p) { return p.send_time <= now; });
  const std::size_t first = out.size();
  out.insert(out.end(), pending_.begin(), split);
  pending_.erase(pending_.begin(), split);
  std::stable_sort(
      out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
      [](const MocapPacket& a, const MocapPacket& b) { return a.send_time < b.send_time; });
}

fw::CrtpPacket MotionCapture::ext_pose_packed(const std::uint8_t ids[], const float pos_m[][3],
                                              const float quat_xyzw[][4], int count) {
  std::uint8_t buf[fw::kCrtpMaxPayload] = {};
  std::uint8_t* p = buf;
  *p++ = 9;  // EXT_POSE_PACKED
  for (int k = 0; k < count && k < 2; ++k) {
    *p++ = ids[k];
    for (int a = 0; a < 3; ++a) put16(p, to_mm(pos_m[k][a]));
    const std::uint32_t q = fw::quat_compress(quat_xyzw[k]);
    std::memcpy(p, &q, 4);
    p += 4;
  }
  return fw::CrtpPacket::make(fw::CrtpPort::Localization, 1, buf,
                              static_cast<std::size_t>(p - buf));
}

fw::CrtpPacket MotionCapture::ext_position_packed(const std::uint8_t ids[], const float pos_m[][3],
                                                  int count) {
  std::uint8_t buf[fw::kCrtpMaxPayload] = {};
  std::uint8_t* p = buf;
  for (int k = 0; k < count && k < 4; ++k) {
    *p++ = ids[k];
    for (int a = 0; a < 3; ++a) put16(p, to_mm(pos_m[k][a]));
  }
  return fw::CrtpPacket::make(fw::CrtpPort::Localization, 2, buf,
                              static_cast<std::size_t>(p - buf));
}

}  // namespace crazysim::rt
