// Motion capture: frames of every tracked drone at the system's rate, with noise and a
// capture-to-send latency, turned into the localization CRTP packets (port 6) that the
// ground station sends over the radio, as cflib and Crazyswarm2 do:
// - a drone alone on its radio: unicast EXT_POSE (or EXT_POSITION when `send_pose` is off);
// - 2..16 drones on a radio (a Crazyswarm2 radio): broadcasts of EXT_POSE_PACKED (2 drones
//   a packet) or EXT_POSITION_PACKED (4 a packet), each drone picking its own radio id;
// - more on one radio: unicast again, as cflib's Swarm does (every drone would otherwise
//   hear hundreds of broadcasts a frame).
//
// Documented defaults (dsl::PositioningSpec): 100 Hz, 0.5 mm noise per axis, 4 ms latency,
// poses with attitude. Attitude noise is the position noise over a 5 cm marker spread.
#pragma once

#include <cstdint>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/random/random_stream.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

// One tracked drone.
struct MocapTarget {
  int drone = 0;              // index in the world
  std::uint8_t radio_id = 0;  // id in packed packets (last byte of the radio address)
  int group = 0;              // drones that hear the same broadcasts (one radio)
  dsl::PositioningSpec spec;  // rate, noise, latency, pose or position
};

// A packet for the radio: unicast to `drone`, or broadcast to every drone of `group`.
struct MocapPacket {
  dsl::SimTime send_time = 0;
  int drone = -1;  // unicast target; -1 for a broadcast
  int group = -1;  // broadcast group; -1 for a unicast
  fw::CrtpPacket packet;
};

// Auto: packed broadcasts for radio groups of 2..kMaxBroadcastGroup drones, else unicast.
enum class MocapSending { Auto, Unicast, PackedBroadcast };
constexpr int kMaxBroadcastGroup = 16;

class MotionCapture {
 public:
  MotionCapture(const std::vector<MocapTarget>& targets, std::uint64_t seed,
                MocapSending sending = MocapSending::Auto);

  // Takes the frames due at `now` (the tracked drones' truth after the physics step).
  void capture(dsl::SimTime now, const World& world);

  // Appends the packets whose send time has come by `now`, in (send time, capture order).
  void take_due(dsl::SimTime now, std::vector<MocapPacket>& out);

  // The encoders, for tests and other senders.
  static fw::CrtpPacket ext_pose_packed(const std::uint8_t ids[], const float pos_m[][3],
                                        const float quat_xyzw[][4], int count);
  static fw::CrtpPacket ext_position_packed(const std::uint8_t ids[], const float pos_m[][3],
                                            int count);

 private:
  // Drones captured together and sent the same way.
  struct Stream {
    dsl::SimTime period = 10000;  // us
    dsl::SimTime latency = 0;     // us
    double noise_m = 0;
    bool pose = true;
    bool packed = false;
    int group = 0;
    std::vector<int> members;  // indices into the targets
    std::vector<MocapTarget> targets;
  };
  struct Seen {
    std::uint8_t id;
    int drone;
    float pos[3];
    float quat[4];
  };
  void emit(const Stream& s, dsl::SimTime send_time, const std::vector<Seen>& seen);

  std::vector<Stream> streams_;
  std::vector<RandomStream> noise_;  // per target
  std::vector<MocapPacket> pending_;
  std::vector<Seen> seen_;  // scratch
};

}  // namespace crazysim::rt
