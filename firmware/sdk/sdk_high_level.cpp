// crtp_commander_high_level.h: an app's high-level commands go through the same handler
// as a client's port-8 packets (the real functions build the same command structs), so
// they behave byte for byte as cflib's.
#include <cstring>

#include "crtp_commander_high_level.h"
#include "firmware/crtp/errno_codes.h"
#include "firmware/high_level_commander.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"

using crazysim::fw::CrtpPacket;
using crazysim::fw::CrtpPort;
using crazysim::fw::Stack;
using crazysim::fw::sdk::current;

namespace {

constexpr std::uint8_t kAllGroups = 0;

Stack* stack() {
  auto* c = current();
  return c ? c->stack : nullptr;
}

// A port-8 command packet, filled field by field (little-endian, packed).
struct Command {
  CrtpPacket p;
  explicit Command(std::uint8_t cmd) {
    p = CrtpPacket::make(CrtpPort::HighLevelCommander, 0, nullptr, 0);
    u8(cmd);
  }
  Command& u8(std::uint8_t v) {
    p.data[p.size++] = v;
    return *this;
  }
  Command& f32(float v) {
    std::memcpy(p.data.data() + p.size, &v, 4);
    p.size = static_cast<std::uint8_t>(p.size + 4);
    return *this;
  }
  Command& u32(std::uint32_t v) {
    std::memcpy(p.data.data() + p.size, &v, 4);
    p.size = static_cast<std::uint8_t>(p.size + 4);
    return *this;
  }
};

int run(const Command& c) {
  Stack* s = stack();
  if (s == nullptr) return crazysim::fw::kENOEXEC;
  return s->hlc.handle(c.p, s->time_s());
}

}  // namespace

extern "C" {

bool crtpCommanderHighLevelIsStopped(void) {
  Stack* s = stack();
  return s ? s->hlc.planner.is_stopped() : true;
}

int crtpCommanderHighLevelTakeoff(const float height_m, const float duration_s) {
  return run(Command(crazysim::fw::kHlcTakeoff2)
                 .u8(kAllGroups)
                 .f32(height_m)
                 .f32(0)
                 .u8(1)
                 .f32(duration_s));
}

int crtpCommanderHighLevelTakeoffYaw(const float height_m, const float duration_s,
                                     const float yaw) {
  return run(Command(crazysim::fw::kHlcTakeoff2)
                 .u8(kAllGroups)
                 .f32(height_m)
                 .f32(yaw)
                 .u8(0)
                 .f32(duration_s));
}

int crtpCommanderHighLevelTakeoffWithVelocity(const float height_m, const float velocity_m_s,
                                              bool relative) {
  return run(Command(crazysim::fw::kHlcTakeoffWithVelocity)
                 .u8(kAllGroups)
                 .f32(height_m)
                 .u8(relative ? 1 : 0)
                 .f32(0)
                 .u8(1)
                 .f32(velocity_m_s));
}

int crtpCommanderHighLevelLand(const float height_m, const float duration_s) {
  return run(
      Command(crazysim::fw::kHlcLand2).u8(kAllGroups).f32(height_m).f32(0).u8(1).f32(duration_s));
}

int crtpCommanderHighLevelLandYaw(const float height_m, const float duration_s, const float yaw) {
  return run(
      Command(crazysim::fw::kHlcLand2).u8(kAllGroups).f32(height_m).f32(yaw).u8(0).f32(duration_s));
}

int crtpCommanderHighLevelLandWithVelocity(const float height_m, const float velocity_m_s,
                                           bool relative) {
  return run(Command(crazysim::fw::kHlcLandWithVelocity)
                 .u8(kAllGroups)
                 .f32(height_m)
                 .u8(relative ? 1 : 0)
                 .f32(0)
                 .u8(1)
                 .f32(velocity_m_s));
}

int crtpCommanderHighLevelStop(void) { return run(Command(crazysim::fw::kHlcStop).u8(kAllGroups)); }

int crtpCommanderHighLevelDisable(void) {
  if (Stack* s = stack()) s->hlc.disable();
  return 0;
}

int crtpCommanderBlock(bool doBlock) {
  Stack* s = stack();
  if (s == nullptr) return crazysim::fw::kENOEXEC;
  if (doBlock && !s->hlc.planner.is_disabled()) s->hlc.planner.stop();
  s->hlc.set_blocked(doBlock);
  return 0;
}

bool crtpCommanderHighLevelIsBlocked(void) {
  Stack* s = stack();
  return s ? s->hlc.blocked() : false;
}

int crtpCommanderHighLevelGoTo(const float x, const float y, const float z, const float yaw,
                               const float duration_s, const bool relative) {
  return run(Command(crazysim::fw::kHlcGoTo)
                 .u8(kAllGroups)
                 .u8(relative ? 1 : 0)
                 .f32(x)
                 .f32(y)
                 .f32(z)
                 .f32(yaw)
                 .f32(duration_s));
}

int crtpCommanderHighLevelGoTo2(const float x, const float y, const float z, const float yaw,
                                const float duration_s, const bool relative, const bool linear) {
  return run(Command(crazysim::fw::kHlcGoTo2)
                 .u8(kAllGroups)
                 .u8(relative ? 1 : 0)
                 .u8(linear ? 1 : 0)
                 .f32(x)
                 .f32(y)
                 .f32(z)
                 .f32(yaw)
                 .f32(duration_s));
}

int crtpCommanderHighLevelSpiral(const float phi, const float r0, const float rf, const float dz,
                                 const float duration_s, const bool sideways) {
  return run(Command(crazysim::fw::kHlcSpiral)
                 .u8(kAllGroups)
                 .u8(sideways ? 1 : 0)
                 .u8(0)
                 .f32(phi)
                 .f32(r0)
                 .f32(rf)
                 .f32(dz)
                 .f32(duration_s));
}

bool crtpCommanderHighLevelIsTrajectoryDefined(uint8_t id) {
  Stack* s = stack();
  if (s == nullptr || id >= NUM_TRAJECTORY_DEFINITIONS) return false;
  return s->hlc.memory.definitions[id].location != crazysim::fw::kTrajectoryLocationInvalid;
}

int crtpCommanderHighLevelStartTrajectory(const uint8_t id, const float timescale,
                                          const bool relativePosition, const bool relativeYaw,
                                          const bool reversed) {
  return run(Command(crazysim::fw::kHlcStartTrajectory2)
                 .u8(kAllGroups)
                 .u8(relativePosition ? 1 : 0)
                 .u8(relativeYaw ? 1 : 0)
                 .u8(reversed ? 1 : 0)
                 .u8(id)
                 .f32(timescale));
}

int crtpCommanderHighLevelDefineTrajectory(const uint8_t id,
                                           const crtpCommanderTrajectoryType_t type,
                                           const uint32_t offset, const uint8_t nPieces) {
  return run(Command(crazysim::fw::kHlcDefineTrajectory)
                 .u8(id)
                 .u8(crazysim::fw::kTrajectoryLocationMem)
                 .u8(static_cast<std::uint8_t>(type))
                 .u32(offset)
                 .u8(nPieces));
}

uint32_t crtpCommanderHighLevelTrajectoryMemSize(void) {
  return crazysim::fw::kTrajectoryMemorySize;
}

bool crtpCommanderHighLevelWriteTrajectory(const uint32_t offset, const uint32_t length,
                                           const uint8_t* data) {
  Stack* s = stack();
  if (s == nullptr || data == nullptr) return false;
  if (offset > crazysim::fw::kTrajectoryMemorySize ||
      length > crazysim::fw::kTrajectoryMemorySize - offset) {
    return false;
  }
  std::memcpy(s->hlc.memory.bytes.data() + offset, data, length);
  return true;
}

bool crtpCommanderHighLevelReadTrajectory(const uint32_t offset, const uint32_t length,
                                          uint8_t* destination) {
  Stack* s = stack();
  if (s == nullptr || destination == nullptr) return false;
  if (offset > crazysim::fw::kTrajectoryMemorySize ||
      length > crazysim::fw::kTrajectoryMemorySize - offset) {
    return false;
  }
  std::memcpy(destination, s->hlc.memory.bytes.data() + offset, length);
  return true;
}

bool crtpCommanderHighLevelIsTrajectoryFinished(void) {
  Stack* s = stack();
  return s ? s->hlc.planner.is_finished(s->time_s()) : false;
}

enum trajectory_state crtpCommanderHighLevelGetPlannerState(void) {
  Stack* s = stack();
  return s ? static_cast<enum trajectory_state>(s->hlc.planner.state()) : TRAJECTORY_STATE_IDLE;
}

}  // extern "C"
