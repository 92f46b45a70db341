#include "firmware/crtp/localization_service.h"

#include <cmath>

#include "firmware/crtp/wire.h"
#include "firmware/quatcompress.h"
#include "firmware/registry.h"
#include "firmware/supervisor.h"

namespace crazysim::fw {

namespace {
bool finite3(float a, float b, float c) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}
}  // namespace

void LocalizationService::position(float px, float py, float pz, std::uint32_t now_ms,
                                   MeasurementQueue& q) {
  // Stamped as received even if unusable: the real handler queues it whatever it holds.
  tickOfLastPacket = static_cast<std::uint16_t>(now_ms);
  if (!finite3(px, py, pz)) return;
  x = px, y = py, z = pz;
  Measurement m;
  m.type = MeasurementType::Position;
  m.pos[0] = px, m.pos[1] = py, m.pos[2] = pz;
  m.std_dev = extPosStdDev;
  m.timestamp_ms = now_ms;
  q.push(m);
}

void LocalizationService::pose(float px, float py, float pz, const float quat[4],
                               std::uint32_t now_ms, MeasurementQueue& q) {
  tickOfLastPacket = static_cast<std::uint16_t>(now_ms);
  if (!finite3(px, py, pz) || !finite3(quat[0], quat[1], quat[2]) || !std::isfinite(quat[3])) {
    return;
  }
  x = px, y = py, z = pz;
  qx = quat[0], qy = quat[1], qz = quat[2], qw = quat[3];
  Measurement m;
  m.type = MeasurementType::Pose;
  m.pos[0] = px, m.pos[1] = py, m.pos[2] = pz;
  for (int i = 0; i < 4; ++i) m.quat[i] = quat[i];
  m.std_dev = extPosStdDev;
  m.std_dev_quat = extQuatStdDev;
  m.timestamp_ms = now_ms;
  q.push(m);
}

void LocalizationService::handle(const CrtpPacket& p, std::uint32_t now_ms, MeasurementQueue& queue,
                                 Supervisor& supervisor) {
  switch (p.channel()) {
    case kExtPosition: {
      WireReader r(p);
      const float px = r.f32(), py = r.f32(), pz = r.f32();
      if (r.ok()) position(px, py, pz, now_ms, queue);
      break;
    }
    case kExtPositionPacked: {
      // Up to 4 x {u8 id, i16 x, y, z mm}; only this drone's entry is used.
      for (int off = 0; off + 7 <= p.size; off += 7) {
        WireReader r(p, off);
        const std::uint8_t id = r.u8();
        const float px = r.i16() / 1000.0f, py = r.i16() / 1000.0f, pz = r.i16() / 1000.0f;
        if (id == radio_id_) position(px, py, pz, now_ms, queue);
      }
      break;
    }
    case kGeneric: {
      if (p.size < 1) return;
      const std::uint8_t type = p.data[0];
      if (type == kExtPose) {
        WireReader r(p, 1);
        const float px = r.f32(), py = r.f32(), pz = r.f32();
        float q[4];
        for (float& c : q) c = r.f32();
        if (r.ok()) pose(px, py, pz, q, now_ms, queue);
      } else if (type == kExtPosePacked) {
        // Up to 2 x {u8 id, i16 x, y, z mm, u32 compressed quaternion}.
        for (int off = 1; off + 11 <= p.size; off += 11) {
          WireReader r(p, off);
          const std::uint8_t id = r.u8();
          const float px = r.i16() / 1000.0f, py = r.i16() / 1000.0f, pz = r.i16() / 1000.0f;
          float q[4];
          quat_decompress(r.u32(), q);
          if (id == radio_id_) pose(px, py, pz, q, now_ms, queue);
        }
      } else if (type == kEmergencyStop) {
        supervisor.request_emergency_stop();
      } else if (type == kEmergencyStopWatchdog) {
        supervisor.renew_emergency_stop_watchdog(now_ms);
      }
      break;
    }
    default:
      break;
  }
}

void LocalizationService::register_params(Registry& r) {
  r.param_float("locSrv", "extPosStdDev", &extPosStdDev, kParamCore);
  r.param_float("locSrv", "extQuatStdDev", &extQuatStdDev, kParamCore);
  r.log_float("locSrv", "x", &x);
  r.log_float("locSrv", "y", &y);
  r.log_float("locSrv", "z", &z);
  r.log_float("locSrv", "qx", &qx);
  r.log_float("locSrv", "qy", &qy);
  r.log_float("locSrv", "qz", &qz);
  r.log_float("locSrv", "qw", &qw);
  r.add_log("locSrvZ", "tick", VarType::Uint16, &tickOfLastPacket)
      .describe("ms", "Time of the last own position or pose received (low 16 bits)");
}

}  // namespace crazysim::fw
