// The loads on one drone for one step: gravity, four rotors, drag, ground contact.
// Plain Eigen, no Simbody: the world's force element calls it once per drone per step.
// World frame x forward, y left, z up; body frame the same on the airframe. SI units.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "runtime/world/airframe.h"
#include "runtime/world/geometry.h"

namespace crazysim::rt {

// The kinematic state of one body as the integrator holds it.
struct BodyKinematics {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();        // world frame
  Eigen::Vector3d omega_world_rps = Eigen::Vector3d::Zero();     // world frame
};

// World-wide constants of the environment.
struct Environment {
  double gravity_mps2 = 9.81;
  bool ground = true;  // a floor at z = 0
  double air_density_kgpm3 = 1.225;
  bool ground_effect = true;
  std::vector<Shape> obstacles;  // the obstacles and the room (geometry.h)
};

// What other drones and the air do to this drone in the coming step.
struct AirAtDrone {
  Eigen::Vector3d wind_mps = Eigen::Vector3d::Zero();          // air velocity, world frame
  Eigen::Vector3d downwash_force_N = Eigen::Vector3d::Zero();  // from drones above, world
};

// Damped penalty contact with the floor: stiff enough to rest within a fraction of a
// millimetre, damped near critically, and stable at 1 ms on a 30 g body.
struct GroundContact {
  double stiffness_Npm = 500;         // per contact point
  double damping_Nspm = 3.5;          // per contact point
  double friction_Nspm = 2.0;         // viscous tangential, per contact point
  double friction_coefficient = 0.5;  // Coulomb limit of the tangential force
};

// The loads and what they imply for the sensors.
struct BodyLoads {
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();             // incl. gravity
  Eigen::Vector3d torque_world_Nm = Eigen::Vector3d::Zero();           // about the centre of mass
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();  // non-gravity / mass
  bool on_ground = false;       // touching the floor or the top of an obstacle
  double impact_speed_mps = 0;  // closing speed of a contact point that touched down now
};

// Motor state of one drone: the lagged thrust of each rotor at the end of the last step,
// and its mean over that step (what the step's loads use).
struct MotorState {
  std::array<double, 4> thrust_N{};
  std::array<double, 4> mean_thrust_N{};
};

// Advances the rotor thrusts one step toward the commanded motor voltages (first-order
// lag, exact discretisation; separate time constants up and down). `share` scales each
// rotor's thrust (a damaged motor keeps a share of it).
void step_motors(const Airframe& af, const std::array<double, 4>& motor_v,
                 const std::array<double, 4>& share, double dt_s, MotorState& motors);

// Thrust multiplier of a rotor at `height_m` above the floor (Cheeseman-Bennett, bounded
// at half a rotor radius): 1 far from the floor.
double ground_effect_factor(double height_m, double rotor_radius_m);

// Loads for the current kinematics. `was_on_ground` is last step's contact state.
BodyLoads compute_loads(const Airframe& af, const Environment& env, const GroundContact& contact,
                        const BodyKinematics& k, const MotorState& motors, const AirAtDrone& air,
                        bool was_on_ground);

// Motor positions in the body frame, M1..M4.
Eigen::Vector3d motor_position_body(const Airframe& af, int motor);

}  // namespace crazysim::rt
