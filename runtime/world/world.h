// The physical world: every drone a Simbody rigid body, grouped into partitions
// (one Simbody system each, fixed by the fleet size), stepped by hand at a fixed
// 1 ms step. Cross-drone effects (downwash, collisions) read the snapshot taken
// by begin_tick(). SI units, world frame x forward, y left, z up.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/world/airframe.h"
#include "runtime/world/crash_cause.h"
#include "runtime/world/geometry.h"

namespace crazysim::rt {

// The scenario's obstacles (in the order written) and room, and its floor.
Geometry geometry_of(const dsl::WorldSpec& spec);

// Read-only physical description of one drone.
struct DroneBodyConfig {
  DroneModel model = DroneModel::Cf21;
  double mass_kg = 0.029;
  Eigen::Vector3d inertia_kgm2{16.571710e-6, 16.655602e-6, 29.261652e-6};
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0;
  double battery_capacity_Ah = 0.250;  // the cell: a Crazyflie 2.1's 250 mAh LiPo
  double battery_charge = 1.0;         // state of charge at the start, 0..1
};

// The true state of one drone after the last step.
struct DroneTruth {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();        // world frame
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d omega_body_rps = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_body_mps2{0, 0, 9.81};  // what an accelerometer reads
  double battery_v = 4.2;
  bool crashed = false;                       // motors stopped by a crash or numerical trouble
  CrashCause crash_cause = CrashCause::None;  // why, once crashed
  bool on_ground = true;                      // resting on the floor
  std::array<double, 4> motor_thrust_N{};     // M1..M4 after the rotor lag
  double battery_current_a = 0;
  double battery_charge = 1;  // state of charge 0..1
};

// Something the physics noticed: collisions, hard impacts, numerical trouble.
struct PhysicsEvent {
  dsl::SimTime time = 0;
  int drone = 0;
  std::string kind;  // "collision", "impact", "obstacle", "kill", "brown_out", "numerical"
  std::string detail;
  int other = -1;  // the other drone of a collision
};

// The body of a scenario drone: its model's preset (mass, inertia) with the mass override
// applied, placed where the scenario says. Throws std::invalid_argument for an unknown model.
DroneBodyConfig body_config(const dsl::DroneSpec& spec);

class World {
 public:
  World(const dsl::WorldSpec& spec, const std::vector<DroneBodyConfig>& drones, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int drone_count() const;
  // The physics step, which is also the tick of the lock-step loop (runtime/sim): 1 ms.
  static constexpr dsl::SimTime kStep = 1000;  // us

  // Partitions: drones [begin, end) share one Simbody system.
  int partition_count() const;
  std::pair<int, int> partition_range(int p) const;

  // Snapshot of all states for the cross-drone effects of the coming step.
  void begin_tick(dsl::SimTime now);
  // Motor commands for the coming step (PWM counts M1..M4).
  void set_motor_pwm(int drone, const std::array<std::uint16_t, 4>& pwm);
  // Advances the drones of partition p by one step. Partitions may run in parallel.
  void step_partition(int p);
  // After all partitions stepped: cross-drone collision checks, event merge.
  void end_tick();

  // Faults. A motor keeps `share` (0..1) of its thrust; the battery's terminal voltage is
  // forced to `voltage_v` (nullopt: the cell model again); kill stops the motors for good.
  void set_motor_share(int drone, int motor, double share);
  void set_battery_override(int drone, std::optional<double> voltage_v);
  // Crashed at once (the state at `now` already shows it), with a "kill" event at `now`;
  // a drone that had crashed already stays as it was. `event` false: no "kill" event (the
  // caller reports why, as for an app that exited).
  void kill(int drone, dsl::SimTime now, bool event = true);
  // A hand sets the drone down at rest with this pose, as a person rights a drone that
  // crashed on its back (for crash-recovery tests and labs). A crash already reported by
  // the world (an impact, a collision, a kill) stays: the drone's motors stay stopped.
  void place(int drone, const Eigen::Vector3d& position_m, const Eigen::Quaterniond& attitude);

  // Air velocity (steady wind plus gusts) of the current tick, world frame.
  Eigen::Vector3d wind_mps() const;

  const DroneTruth& truth(int drone) const;
  // The static geometry drones strike and sensors see.
  const Geometry& geometry() const;
  // Events since the last call, in (time, drone) order.
  std::vector<PhysicsEvent> take_events();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crazysim::rt
