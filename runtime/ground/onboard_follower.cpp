#include "runtime/ground/onboard_follower.h"

#include <algorithm>
#include <cstring>

#include "runtime/client/packets.h"

namespace crazysim::rt {
namespace {

constexpr std::uint8_t kTrajectoryMemoryType = 0x12;
constexpr int kWriteChunk = 25;                // 30 - id - address
constexpr dsl::SimTime kResendAfter = 100000;  // us without a reply
constexpr int kMaxPieces = 31;                 // 4096 bytes / 132

void put_f32(std::vector<std::uint8_t>& out, double v) {
  const float f = static_cast<float>(v);
  std::uint8_t b[4];
  std::memcpy(b, &f, 4);
  out.insert(out.end(), b, b + 4);
}

}  // namespace

std::vector<PolyPiece> pieces_for_onboard(const Trajectory& traj, double duration_s) {
  if (!traj.pieces().empty()) return traj.pieces();
  const double piece_s = std::max(0.25, duration_s / kMaxPieces + 1e-9);
  return sample_to_pieces(traj, duration_s, piece_s);
}

OnboardFollower::OnboardFollower(std::shared_ptr<const Trajectory> trajectory,
                                 std::vector<PolyPiece> pieces, std::uint8_t trajectory_id,
                                 std::uint32_t memory_offset, dsl::SimTime now)
    : trajectory_(std::move(trajectory)),
      trajectory_id_(trajectory_id),
      memory_offset_(memory_offset),
      pieces_(static_cast<int>(pieces.size())),
      start_(now) {
  for (const PolyPiece& p : pieces) {
    for (const double* axis : {p.x, p.y, p.z, p.yaw})
      for (int i = 0; i < 8; ++i) put_f32(bytes_, axis[i]);
    put_f32(bytes_, p.duration_s);
    total_s_ += p.duration_s;
  }
}

fw::CrtpPacket OnboardFollower::request() const {
  namespace cflib = client::packets;
  switch (phase_) {
    case Phase::Count:
      return fw::CrtpPacket::make(fw::CrtpPort::Mem, 0, {1});
    case Phase::Details:
      return fw::CrtpPacket::make(fw::CrtpPort::Mem, 0,
                                  {2, static_cast<std::uint8_t>(memory_probe_)});
    case Phase::Write: {
      std::uint8_t b[fw::kCrtpMaxPayload];
      const std::uint32_t addr = memory_offset_ + static_cast<std::uint32_t>(written_);
      const std::size_t n = std::min<std::size_t>(kWriteChunk, bytes_.size() - written_);
      b[0] = static_cast<std::uint8_t>(memory_id_);
      std::memcpy(b + 1, &addr, 4);
      std::memcpy(b + 5, bytes_.data() + written_, n);
      return fw::CrtpPacket::make(fw::CrtpPort::Mem, 2, b, 5 + n);
    }
    case Phase::Define:
    default:
      return cflib::hl_define_trajectory(trajectory_id_, memory_offset_,
                                         static_cast<std::uint8_t>(pieces_));
  }
}

void OnboardFollower::receive(dsl::SimTime now, const fw::CrtpPacket& p) {
  if (answered_ || done_) return;
  const std::uint8_t* d = p.data.data();
  switch (phase_) {
    case Phase::Count:
      if (p.port() == 4 && p.channel() == 0 && p.size >= 2 && d[0] == 1) {
        memory_count_ = d[1];
        phase_ = Phase::Details;
        answered_ = true;
        if (memory_count_ == 0) failed_ = done_ = true;
      }
      break;
    case Phase::Details:
      if (p.port() == 4 && p.channel() == 0 && p.size >= 3 && d[0] == 2 && d[1] == memory_probe_) {
        answered_ = true;
        if (d[2] == kTrajectoryMemoryType) {
          memory_id_ = memory_probe_;
          phase_ = Phase::Write;
        } else if (++memory_probe_ >= memory_count_) {
          failed_ = done_ = true;  // no trajectory memory
        }
      }
      break;
    case Phase::Write: {
      std::uint32_t addr = 0;
      if (p.size >= 6) std::memcpy(&addr, d + 1, 4);
      if (p.port() == 4 && p.channel() == 2 && p.size >= 6 && d[0] == memory_id_ &&
          addr == memory_offset_ + written_) {
        answered_ = true;
        if (d[5] != 0) {
          failed_ = done_ = true;
          break;
        }
        written_ += std::min<std::size_t>(kWriteChunk, bytes_.size() - written_);
        if (written_ >= bytes_.size()) phase_ = Phase::Define;
      }
      break;
    }
    case Phase::Define:
      if (p.port() == 8 && p.size >= 4 && d[0] == 6 && d[1] == trajectory_id_) {
        answered_ = true;
        if (d[3] != 0) {
          failed_ = done_ = true;
          break;
        }
        phase_ = Phase::Running;
        start_ = -1;  // set when START goes out at the next tick
      }
      break;
    case Phase::Running:
      break;
  }
  (void)now;
}

std::vector<fw::CrtpPacket> OnboardFollower::tick(dsl::SimTime now) {
  std::vector<fw::CrtpPacket> out;
  if (done_) return out;
  if (phase_ == Phase::Running) {
    if (start_ < 0) {
      start_ = now;
      out.push_back(client::packets::hl_start_trajectory(trajectory_id_));
    }
    if (now >= start_ + dsl::seconds_to_time(total_s_)) done_ = true;
    return out;
  }
  if (answered_ || now - sent_at_ >= kResendAfter) {
    out.push_back(request());
    answered_ = false;
    sent_at_ = now;
  }
  return out;
}

TrajectoryPoint OnboardFollower::reference(dsl::SimTime now) const {
  const dsl::SimTime since = phase_ == Phase::Running && start_ >= 0 ? now - start_ : 0;
  return trajectory_->at(std::min(total_s_, dsl::time_to_seconds(since)));
}

}  // namespace crazysim::rt
