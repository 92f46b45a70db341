// Measurements queued for the estimator (estimator.h's measurement types), in SI.
// A fixed ring buffer: pushing from a CRTP handler allocates nothing.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/stats_counter.h"

namespace crazysim::fw {

enum class MeasurementType : std::uint8_t { Position, Pose, Tof, Flow, Height, Yaw, Barometer };

struct Measurement {
  MeasurementType type = MeasurementType::Position;
  float pos[3] = {0, 0, 0};      // m (Position, Pose)
  float quat[4] = {0, 0, 0, 1};  // x, y, z, w (Pose)
  float std_dev = 0;             // m (Position/Pose position, Tof, Height)
  float std_dev_quat = 0;        // rad (Pose)
  float distance = 0;            // m (Tof), height (Height) or sea-level altitude (Barometer)
  float dpixel_x = 0, dpixel_y = 0, dt = 0, std_dev_flow = 0;  // Flow: pixels, s
  std::uint32_t timestamp_ms = 0;
};

class MeasurementQueue {
 public:
  static constexpr int kCapacity = 20;
  // Adds a measurement; a full queue drops it (as the real queue does without blocking).
  bool push(const Measurement& m) {
    if (count_ == kCapacity) {
      rejected.event();
      return false;
    }
    items_[static_cast<std::size_t>((head_ + count_) % kCapacity)] = m;
    ++count_;
    appended.event();
    return true;
  }
  bool pop(Measurement* m) {
    if (count_ == 0) return false;
    *m = items_[static_cast<std::size_t>(head_)];
    head_ = (head_ + 1) % kCapacity;
    --count_;
    return true;
  }
  void clear() { head_ = count_ = 0; }
  int size() const { return count_; }

  // estimatorEnqueue's counters (estimator.rtApnd, estimator.rtRej): measurements taken and
  // refused, as rates over 1 s.
  RateCounter appended{1000}, rejected{1000};

 private:
  std::array<Measurement, kCapacity> items_{};
  int head_ = 0, count_ = 0;
};

}  // namespace crazysim::fw
