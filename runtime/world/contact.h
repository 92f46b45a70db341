// Contact between drones, and between a drone and an obstacle or the room's walls: damped penalty
// forces between spheres on the Simbody bodies, so that contacts exchange momentum, push bodies
// apart (they overlap by millimetres, never by more than 1 cm at the speeds drones fly)
// and twist them (a blow on a rotor tips the drone). Plain Eigen; the world applies the
// loads to the bodies and decides crashes with `contact_crashes`.
//
// A drone's collision shape is five spheres: a small hub at the centre of mass and one
// sphere per rotor, centred in the propeller's plane with the propeller's radius (the
// rotors are a drone's outermost parts). The feet and the top of the frame touch the
// floor and the tops of obstacles through the point contacts of drone_dynamics.h; the
// rotor spheres sit above the feet, so that landing on a box is not a prop strike.
//
// The crash rule, one for every contact but the floor under the feet: a drone crashes when
// one of its spinning rotors is struck (a prop strike, at any speed), or when it is struck
// at a normal closing speed above kCrashClosingSpeedMps. Touching down on the feet (floor,
// box top) crashes above 3 m/s (the world's impact rule).
#pragma once

#include <Eigen/Dense>
#include <array>

#include "runtime/world/airframe.h"
#include "runtime/world/drone_dynamics.h"

namespace crazysim::rt {

struct ContactSphere {
  Eigen::Vector3d center_body_m = Eigen::Vector3d::Zero();
  double radius_m = 0;
  bool rotor = false;
};

constexpr int kContactSpheres = 5;
// The hub first, then the rotors M1..M4.
std::array<ContactSphere, kContactSpheres> contact_spheres(const Airframe& af);
// Centre of mass to the farthest point of the spheres.
double contact_reach_m(const Airframe& af);

// Where a body is and how it moves (world frame, about its centre of mass).
struct BodyMotion {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body to world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_world_rps = Eigen::Vector3d::Zero();
};

struct ContactParams {
  // Per touching sphere pair. With 1 ms steps and 30 g bodies the normal mode of two
  // drones in contact stays well inside the integrator's stable range (omega dt ~ 0.4-0.8),
  // and a 2 m/s head-on closing speed overlaps by about 6 mm.
  double stiffness_Npm = 1500;
  double damping_Nspm = 1.5;          // about 0.5 restitution
  double friction_Nspm = 1.0;         // viscous tangential
  double friction_coefficient = 0.3;  // Coulomb limit of the tangential force
};

// What the contacts of one body did in one step (loads on it, world frame).
struct ContactLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();  // about its centre of mass
  double overlap_m = 0;                                 // deepest overlap of two spheres
  double closing_mps = 0;     // largest normal closing speed of a touching pair
  bool rotor_struck = false;  // one of its rotor spheres touched
  bool touching = false;
};

// Adds to `out` the loads on body A from its contact with drone B.
void add_drone_contact(const Airframe& a_af, const BodyMotion& a, const Airframe& b_af,
                       const BodyMotion& b, const ContactParams& p, ContactLoads& out);
// Adds to `out` the loads on body A from a static shape (an obstacle or the room).
void add_shape_contact(const Airframe& af, const BodyMotion& a, const Shape& shape,
                       const ContactParams& p, ContactLoads& out);

constexpr double kCrashClosingSpeedMps = 1.0;
// The crash rule above.
bool contact_crashes(const ContactLoads& c, bool rotors_spinning);

}  // namespace crazysim::rt
