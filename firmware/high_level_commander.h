// The high-level commander (crtp_commander_high_level.c): CRTP port 8 commands decoded
// as cflib packs them, the planner, and the 100 Hz setpoint it pushes at priority 1.
#pragma once

#include <cstdint>

#include "firmware/crtp.h"
#include "firmware/crtp/errno_codes.h"
#include "firmware/planner.h"
#include "firmware/stabilizer_types.h"
#include "firmware/trajectory_memory.h"

namespace crazysim::fw {

class Registry;

// Port 8 command bytes.
enum HlcCommand : std::uint8_t {
  kHlcSetGroupMask = 0,
  kHlcTakeoff = 1,  // obsolete
  kHlcLand = 2,     // obsolete
  kHlcStop = 3,
  kHlcGoTo = 4,
  kHlcStartTrajectory = 5,
  kHlcDefineTrajectory = 6,
  kHlcTakeoff2 = 7,
  kHlcLand2 = 8,
  kHlcTakeoffWithVelocity = 9,
  kHlcLandWithVelocity = 10,
  kHlcSpiral = 11,
  kHlcGoTo2 = 12,
  kHlcStartTrajectory2 = 13,
};

class HighLevelCommander {
 public:
  HighLevelCommander();
  // Handles one port-8 packet at time `t_s`; returns the result byte (0 ok).
  std::uint8_t handle(const CrtpPacket& packet, float t_s);
  // The reply the firmware sends for `packet` with `result`: first 3 bytes echoed.
  static CrtpPacket reply(const CrtpPacket& packet, std::uint8_t result);
  // At 100 Hz: the planner's setpoint (or the idle null setpoint); false if none.
  bool get_setpoint(setpoint_t* setpoint, const state_t& state, std::uint32_t tick);
  // A higher-priority source took over: forget the plan.
  void disable() { planner.disable(); }
  // notifySetpointsStop hands over the last state so a following go_to starts there.
  void tell_state(const state_t& state);
  // crtpCommanderBlock: blocked while the supervisor says the drone cannot fly; becoming
  // blocked stops a running plan. Blocked, only SET_GROUP_MASK, STOP and DEFINE_TRAJECTORY
  // are obeyed; the rest answer EBUSY.
  void set_blocked(bool b) {
    if (b && !blocked_ && !planner.is_disabled() && !planner.is_stopped()) planner.stop();
    blocked_ = b;
  }
  bool blocked() const { return blocked_; }
  // Supervisor bits: flying a plan, the plan has finished, a low-level source took over.
  bool control_active() const {
    return planner.state() == TrajectoryState::Flying ||
           planner.state() == TrajectoryState::Landing;
  }
  // crtpCommanderHighLevelIsTrajectoryFinished: the planner's plan_is_finished alone, so
  // also before any plan and after a landing (the real supervisor.info bit 9 at boot).
  bool trajectory_finished(float t) const { return planner.is_finished(t); }
  bool control_disabled() const { return planner.is_disabled(); }
  bool is_in_group(std::uint8_t mask) const { return mask == 0 || (mask & groupMask) != 0; }
  void register_params(Registry& r);

  Planner planner;
  TrajectoryMemory memory;  // written through the memory port (4)
  std::uint8_t groupMask = 0;
  float vtoff = 0.5f;  // m/s, takeoff velocity
  float vland = 0.5f;  // m/s, landing velocity

  // The last setpoint handed out (or the state while idle), the start of new plans.
  Vec3 pos, vel, acc;
  float yaw = 0;  // rad

 private:
  std::uint8_t takeoff_deprecated(const std::uint8_t* d, bool land_cmd, float t);
  std::uint8_t takeoff(const std::uint8_t* d, float t);
  std::uint8_t land(const std::uint8_t* d, float t);
  std::uint8_t takeoff_with_velocity(const std::uint8_t* d, float t);
  std::uint8_t land_with_velocity(const std::uint8_t* d, float t);
  std::uint8_t go_to(const std::uint8_t* d, bool has_linear, float t);
  std::uint8_t stop(const std::uint8_t* d);
  std::uint8_t spiral(const std::uint8_t* d, float t);
  std::uint8_t define_trajectory(const std::uint8_t* d);
  std::uint8_t start_trajectory(const std::uint8_t* d, bool v2, float t);
  Poly4d pieces_[kMaxTrajectoryPieces];
  bool blocked_ = false;
};

}  // namespace crazysim::fw
