#include "firmware/high_level_commander.h"

#include <cmath>
#include <cstring>

#include "firmware/math_util.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
float f32(const std::uint8_t* p) {
  float v;
  std::memcpy(&v, p, 4);
  return v;
}
}  // namespace

HighLevelCommander::HighLevelCommander() { planner.init(); }

CrtpPacket HighLevelCommander::reply(const CrtpPacket& packet, std::uint8_t result) {
  CrtpPacket r = packet;
  r.size = 4;
  r.data[3] = result;
  return r;
}

std::uint8_t HighLevelCommander::handle(const CrtpPacket& packet, float t) {
  if (packet.size < 1) return kENOEXEC;
  // Bytes beyond the packet read as zero (the real one reads stale buffer bytes).
  std::uint8_t buf[kCrtpMaxPayload + 1] = {};
  std::memcpy(buf, packet.data.data(), packet.size);
  const std::uint8_t* d = buf + 1;
  switch (buf[0]) {
    // Obeyed while blocked.
    case kHlcSetGroupMask:
    case kHlcStop:
    case kHlcDefineTrajectory:
      break;
    // The rest are refused while blocked; unknown commands answer ENOEXEC either way.
    case kHlcTakeoff:
    case kHlcLand:
    case kHlcGoTo:
    case kHlcGoTo2:
    case kHlcTakeoff2:
    case kHlcLand2:
    case kHlcTakeoffWithVelocity:
    case kHlcLandWithVelocity:
    case kHlcSpiral:
    case kHlcStartTrajectory:
    case kHlcStartTrajectory2:
      if (blocked_) return kEBUSY;
      break;
    default:
      return kENOEXEC;
  }
  switch (buf[0]) {
    case kHlcSetGroupMask:
      groupMask = d[0];
      return 0;
    case kHlcStop:
      return stop(d);
    case kHlcGoTo:
      return go_to(d, false, t);
    case kHlcGoTo2:
      return go_to(d, true, t);
    case kHlcTakeoff:
      return takeoff_deprecated(d, false, t);
    case kHlcLand:
      return takeoff_deprecated(d, true, t);
    case kHlcTakeoff2:
      return takeoff(d, t);
    case kHlcLand2:
      return land(d, t);
    case kHlcTakeoffWithVelocity:
      return takeoff_with_velocity(d, t);
    case kHlcLandWithVelocity:
      return land_with_velocity(d, t);
    case kHlcSpiral:
      return spiral(d, t);
    case kHlcDefineTrajectory:
      return define_trajectory(d);
    case kHlcStartTrajectory:
      return start_trajectory(d, false, t);
    case kHlcStartTrajectory2:
      return start_trajectory(d, true, t);
    default:
      return kENOEXEC;
  }
}

// STOP: u8 groupMask.
std::uint8_t HighLevelCommander::stop(const std::uint8_t* d) {
  if (is_in_group(d[0])) planner.stop();
  return 0;
}

// TAKEOFF (1) and LAND (2), deprecated: u8 groupMask, f height (absolute), f duration; the
// hover yaw is 0.
std::uint8_t HighLevelCommander::takeoff_deprecated(const std::uint8_t* d, bool land_cmd, float t) {
  if (!is_in_group(d[0])) return 0;
  const float height = f32(d + 1);
  const float duration = f32(d + 5);
  const int r = land_cmd ? planner.land(pos, yaw, height, 0.0f, duration, t)
                         : planner.takeoff(pos, yaw, height, 0.0f, duration, t);
  return static_cast<std::uint8_t>(r);
}

// TAKEOFF_2: u8 groupMask, f height (absolute), f yaw (rad), bool useCurrentYaw, f duration.
std::uint8_t HighLevelCommander::takeoff(const std::uint8_t* d, float t) {
  if (!is_in_group(d[0])) return 0;
  const float height = f32(d + 1);
  const float hover_yaw = d[9] ? yaw : f32(d + 5);
  const float duration = f32(d + 10);
  return static_cast<std::uint8_t>(planner.takeoff(pos, yaw, height, hover_yaw, duration, t));
}

// LAND_2: as TAKEOFF_2.
std::uint8_t HighLevelCommander::land(const std::uint8_t* d, float t) {
  if (!is_in_group(d[0])) return 0;
  const float height = f32(d + 1);
  const float hover_yaw = d[9] ? yaw : f32(d + 5);
  const float duration = f32(d + 10);
  return static_cast<std::uint8_t>(planner.land(pos, yaw, height, hover_yaw, duration, t));
}

// TAKEOFF_WITH_VELOCITY: u8 groupMask, f height, bool relative, f yaw, bool useCurrentYaw,
// f velocity (0 = hlCommander.vtoff).
std::uint8_t HighLevelCommander::takeoff_with_velocity(const std::uint8_t* d, float t) {
  if (!is_in_group(d[0])) return 0;
  float height = f32(d + 1);
  if (d[5]) height += pos.z;
  const float hover_yaw = d[10] ? yaw : f32(d + 6);
  float v = f32(d + 11);
  if (!(v > 0)) v = vtoff;
  const float duration = std::fabs(height - pos.z) / v;
  return static_cast<std::uint8_t>(planner.takeoff(pos, yaw, height, hover_yaw, duration, t));
}

// LAND_WITH_VELOCITY: as TAKEOFF_WITH_VELOCITY (relative = height below the setpoint).
std::uint8_t HighLevelCommander::land_with_velocity(const std::uint8_t* d, float t) {
  if (!is_in_group(d[0])) return 0;
  float height = f32(d + 1);
  if (d[5]) height = pos.z - height;
  const float hover_yaw = d[10] ? yaw : f32(d + 6);
  float v = f32(d + 11);
  if (!(v > 0)) v = vland;
  const float duration = std::fabs(height - pos.z) / v;
  return static_cast<std::uint8_t>(planner.land(pos, yaw, height, hover_yaw, duration, t));
}

// GO_TO_2: u8 groupMask, u8 relative, u8 linear, f x, y, z, yaw (rad), duration.
// GO_TO (protocol < 8): the same without `linear`.
std::uint8_t HighLevelCommander::go_to(const std::uint8_t* d, bool has_linear, float t) {
  if (!is_in_group(d[0])) return 0;
  const bool relative = d[1] != 0;
  const bool linear = has_linear && d[2] != 0;
  const std::uint8_t* f = d + (has_linear ? 3 : 2);
  const Vec3 goal{f32(f), f32(f + 4), f32(f + 8)};
  const float goal_yaw = f32(f + 12);
  const float duration = f32(f + 16);
  int result;
  if (planner.is_stopped() || planner.is_disabled()) {
    // Start from the last setpoint (the state while idle or after a hand-over), with no
    // acceleration or turn rate.
    TrajEval ev;
    ev.pos = pos;
    ev.vel = vel;
    ev.yaw = yaw;
    result = planner.go_to_from(ev, relative, linear, goal, goal_yaw, duration, t);
  } else {
    result = planner.go_to(relative, linear, goal, goal_yaw, duration, t);
  }
  return static_cast<std::uint8_t>(result);
}

// SPIRAL: u8 groupMask, u8 sideways, u8 clockwise, f phi, r0, rf, dz, duration.
std::uint8_t HighLevelCommander::spiral(const std::uint8_t* d, float t) {
  if (!is_in_group(d[0])) return 0;
  const bool sideways = d[1] != 0, clockwise = d[2] != 0;
  const float phi = f32(d + 3), r0 = f32(d + 7), rf = f32(d + 11), dz = f32(d + 15),
              duration = f32(d + 19);
  // Always from the last setpoint handed out, with no acceleration or turn rate.
  TrajEval ev;
  ev.pos = pos;
  ev.vel = vel;
  ev.yaw = yaw;
  return static_cast<std::uint8_t>(
      planner.spiral_from(ev, sideways, clockwise, phi, r0, rf, dz, duration, t));
}

// DEFINE_TRAJECTORY: u8 id, u8 location (1 = memory), u8 type, u32 offset, u8 nPieces.
std::uint8_t HighLevelCommander::define_trajectory(const std::uint8_t* d) {
  const std::uint8_t id = d[0];
  if (id >= kNumTrajectoryDefinitions) return kENOEXEC;
  TrajectoryDescription desc;
  desc.location = d[1];
  desc.type = d[2];
  std::memcpy(&desc.offset, d + 3, 4);
  desc.n_pieces = d[7];
  // Any location and type is stored, as the real one does; starting one that is not a
  // trajectory in memory then does nothing. The real firmware does not check the bounds
  // (and would read past its memory).
  if (desc.location == kTrajectoryLocationMem && desc.type == kTrajectoryTypePoly4d &&
      static_cast<std::uint64_t>(desc.offset) + desc.n_pieces * kPoly4dBytes >
          kTrajectoryMemorySize)
    return kE2BIG;
  memory.definitions[id] = desc;
  return 0;
}

// START_TRAJECTORY_2: u8 groupMask, u8 relativePosition, u8 relativeYaw, u8 reversed, u8 id,
// f timescale. START_TRAJECTORY (deprecated): the same without relativeYaw. An id out of
// range or undefined answers 0 and does nothing, as the real one.
std::uint8_t HighLevelCommander::start_trajectory(const std::uint8_t* d, bool v2, float t) {
  if (!is_in_group(d[0])) return 0;
  const bool relative = d[1] != 0;
  const bool relative_yaw = v2 && d[2] != 0;
  const std::uint8_t* rest = d + (v2 ? 3 : 2);
  const bool reversed = rest[0] != 0;
  const std::uint8_t id = rest[1];
  const float timescale = f32(rest + 2);
  if (id >= kNumTrajectoryDefinitions) return 0;
  const TrajectoryDescription& desc = memory.definitions[id];
  if (desc.location != kTrajectoryLocationMem) return 0;
  if (desc.type == kTrajectoryTypePoly4dCompressed) {
    // Compressed: only forwards at timescale 1; relative shifts the position only.
    if (timescale != 1.0f || reversed) return kENOEXEC;
    CompressedTraj traj;
    compressed_load(&traj, memory.bytes.data(), kTrajectoryMemorySize, desc.offset);
    return static_cast<std::uint8_t>(planner.start_compressed_trajectory(traj, relative, pos, t));
  }
  if (desc.type != kTrajectoryTypePoly4d) return 0;
  if (!std::isfinite(timescale) || !(timescale > 0)) return 1;
  const int n = memory.load_poly4d(desc, pieces_);
  if (n <= 0) return 1;
  PiecewiseTraj traj;
  traj.timescale = timescale;
  traj.n_pieces = static_cast<std::uint8_t>(n);
  traj.pieces = pieces_;
  return static_cast<std::uint8_t>(
      planner.start_trajectory(traj, reversed, relative, relative_yaw, pos, yaw, t));
}

void HighLevelCommander::tell_state(const state_t& state) {
  pos = {state.position.x, state.position.y, state.position.z};
  vel = {state.velocity.x, state.velocity.y, state.velocity.z};
  acc = {};
  yaw = radians(state.attitude.yaw);
}

bool HighLevelCommander::get_setpoint(setpoint_t* setpoint, const state_t& state,
                                      std::uint32_t tick) {
  const float t = static_cast<float>(tick) / 1000.0f;
  if (planner.state() == TrajectoryState::Landing && planner.is_finished(t)) planner.stop();

  if (planner.is_stopped() || planner.is_disabled()) {
    // On the ground (or handed over): the next plan starts from where the drone is.
    tell_state(state);
    if (planner.is_disabled()) return false;
    *setpoint = setpoint_t{};  // the idle null setpoint: motors off
    return true;
  }

  const TrajEval ev = planner.current_goal(t);
  if (!std::isfinite(ev.pos.x) || !std::isfinite(ev.pos.y) || !std::isfinite(ev.pos.z) ||
      !std::isfinite(ev.yaw)) {
    // An invalid evaluation while flying a plan: the real one disables the planner.
    planner.disable();
    return false;
  }
  *setpoint = setpoint_t{};
  setpoint->position.x = ev.pos.x;
  setpoint->position.y = ev.pos.y;
  setpoint->position.z = ev.pos.z;
  setpoint->velocity.x = ev.vel.x;
  setpoint->velocity.y = ev.vel.y;
  setpoint->velocity.z = ev.vel.z;
  setpoint->acceleration.x = ev.acc.x;
  setpoint->acceleration.y = ev.acc.y;
  setpoint->acceleration.z = ev.acc.z;
  setpoint->jerk.x = ev.jerk.x;
  setpoint->jerk.y = ev.jerk.y;
  setpoint->jerk.z = ev.jerk.z;
  setpoint->attitude.yaw = degrees(ev.yaw);
  setpoint->attitudeRate.roll = degrees(ev.omega.x);
  setpoint->attitudeRate.pitch = degrees(ev.omega.y);
  setpoint->attitudeRate.yaw = degrees(ev.omega.z);
  setpoint->mode.x = setpoint->mode.y = setpoint->mode.z = modeAbs;
  setpoint->mode.roll = setpoint->mode.pitch = modeDisable;
  setpoint->mode.yaw = modeAbs;
  setpoint->mode.quat = modeDisable;
  pos = ev.pos;
  vel = ev.vel;
  acc = ev.acc;
  yaw = ev.yaw;
  return true;
}

void HighLevelCommander::register_params(Registry& r) {
  r.param_float("hlCommander", "vtoff", &vtoff, kParamCore);
  r.param_float("hlCommander", "vland", &vland, kParamCore);
  r.param_u8("hlCommander", "groupmask", &groupMask, kParamCore);
}

}  // namespace crazysim::fw
