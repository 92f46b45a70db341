// CRTP port 6 (localization): EXT_POSITION (ch 0), the generic channel (ch 1: EXT_POSE,
// EXT_POSE_PACKED, emergency stop and its watchdog) and EXT_POSITION_PACKED (ch 2).
// Positions go to the estimator's measurement queue.
#pragma once

#include <cstdint>

#include "firmware/crtp.h"
#include "firmware/estimator/measurements.h"

namespace crazysim::fw {

class Registry;
class Supervisor;

class LocalizationService {
 public:
  enum Channel : std::uint8_t { kExtPosition = 0, kGeneric = 1, kExtPositionPacked = 2 };
  enum GenericType : std::uint8_t {
    kRangeStream = 0,
    kRangeEqualityStream = 1,
    kLpsShortLppPacket = 2,
    kEmergencyStop = 3,
    kEmergencyStopWatchdog = 4,
    kCommGnssNmea = 6,
    kCommGnssProprietary = 7,
    kExtPose = 8,
    kExtPosePacked = 9,
  };

  explicit LocalizationService(std::uint8_t radio_id) : radio_id_(radio_id) {}
  void handle(const CrtpPacket& p, std::uint32_t now_ms, MeasurementQueue& queue,
              Supervisor& supervisor);
  void register_params(Registry& r);

  float extPosStdDev = 0.01f;     // m
  float extQuatStdDev = 4.5e-3f;  // rad
  // Last external pose received (logged as locSrv.*).
  float x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 1;
  // locSrvZ.tick: the drone's clock (ms, the low 16 bits) at the last position or pose of
  // its own that came in.
  std::uint16_t tickOfLastPacket = 0;

 private:
  void position(float px, float py, float pz, std::uint32_t now_ms, MeasurementQueue& q);
  void pose(float px, float py, float pz, const float quat[4], std::uint32_t now_ms,
            MeasurementQueue& q);
  std::uint8_t radio_id_;
};

}  // namespace crazysim::fw
