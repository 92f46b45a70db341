// The stabilizer's rate divisions on the integer 1 kHz tick (RATE_DO_EXECUTE).
#pragma once

#include <cstdint>

namespace crazysim::fw {

constexpr int kRateMainLoopHz = 1000;
constexpr int kRate500Hz = 500;  // attitude loops
constexpr int kRate250Hz = 250;  // complementary estimator
constexpr int kRate100Hz = 100;  // position loop, high-level commander, Kalman prediction
constexpr int kRate50Hz = 50;
constexpr int kRate25Hz = 25;  // supervisor

constexpr int kAttitudeRateHz = kRate500Hz;
constexpr int kPositionRateHz = kRate100Hz;
constexpr int kHighLevelCommanderRateHz = kRate100Hz;
constexpr int kSupervisorRateHz = kRate25Hz;

// True on the ticks where a `rate_hz` task runs: tick % (1000 / rate_hz) == 0.
constexpr bool rate_do_execute(int rate_hz, std::uint32_t tick) {
  return tick % static_cast<std::uint32_t>(kRateMainLoopHz / rate_hz) == 0;
}

}  // namespace crazysim::fw
