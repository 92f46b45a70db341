// The Simbody side of the world: one MultibodySystem per partition, a free body per
// drone, one custom force element that computes every drone's loads, stepped by hand
// (semi-implicit Euler at 1 ms). See ../shared/spec/simbody.md for why it is shaped so.
#include "runtime/world/world.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "runtime/world/airframe.h"
#include "runtime/world/drone_dynamics.h"
#include "runtime/world/partitioning.h"

namespace crazysim::rt {

namespace {

constexpr double kStepS = static_cast<double>(World::kStep) * 1e-6;
// Beyond these a state is numerical trouble, not flight.
constexpr double kMaxPositionM = 1e4;
constexpr double kMaxSpeedMps = 500;
constexpr double kMaxRateRps = 2000;
// A contact point touching down faster than this is a crash.
constexpr double kImpactCrashSpeedMps = 3.0;

// Everything about one drone that lives across steps (apart from Simbody's state).
struct DroneSlot {
  Airframe airframe;
  MotorState motors;
  std::array<std::uint16_t, 4> pwm{};
  AirAtDrone air;
  BodyLoads loads;  // computed by the force element during the last step
  DroneTruth truth;
  bool frozen = false;  // numerical trouble: the body no longer moves
  int q0 = 0, u0 = 0;   // first q and u of the body in its partition's state
  SimTK::MobilizedBodyIndex body;
};

// What the force elements of all partitions read: constants and the drones' slots.
struct FleetData {
  Environment env;
  GroundContact contact;
  std::vector<DroneSlot> drones;
};

}  // namespace

struct Partition;

struct World::Impl {
  dsl::WorldSpec spec;
  std::uint64_t seed = 0;
  FleetData fleet;
  std::vector<std::unique_ptr<Partition>> partitions;
  dsl::SimTime now = 0;
  std::vector<PhysicsEvent> events;
};

// One Simbody system and the drones [begin, end) it holds.
struct Partition {
  int begin = 0, end = 0;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::State state;
  std::vector<PhysicsEvent> events;
};

namespace {

// The one force element of a partition: reads each body's q and u once and applies
// gravity, rotors, drag and ground contact.
class DroneForces : public SimTK::Force::Custom::Implementation {
 public:
  DroneForces(FleetData& world, Partition& part) : world_(world), part_(part) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const SimTK::Vector& q = s.getQ();
    const SimTK::Vector& u = s.getU();
    for (int i = part_.begin; i < part_.end; ++i) {
      DroneSlot& d = world_.drones[i];
      if (d.frozen) continue;
      BodyKinematics k;
      k.attitude = Eigen::Quaterniond(q[d.q0], q[d.q0 + 1], q[d.q0 + 2], q[d.q0 + 3]);
      k.position_m = {q[d.q0 + 4], q[d.q0 + 5], q[d.q0 + 6]};
      k.omega_world_rps = {u[d.u0], u[d.u0 + 1], u[d.u0 + 2]};
      k.velocity_mps = {u[d.u0 + 3], u[d.u0 + 4], u[d.u0 + 5]};
      d.loads = compute_loads(d.airframe, world_.env, world_.contact, k, d.motors, d.air,
                              d.truth.on_ground);
      const Eigen::Vector3d& f = d.loads.force_world_N;
      const Eigen::Vector3d& t = d.loads.torque_world_Nm;
      body_forces[d.body] +=
          SimTK::SpatialVec(SimTK::Vec3(t.x(), t.y(), t.z()), SimTK::Vec3(f.x(), f.y(), f.z()));
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  FleetData& world_;
  Partition& part_;
};

bool finite_and_bounded(const DroneTruth& t) {
  const bool finite = t.position_m.allFinite() && t.velocity_mps.allFinite() &&
                      t.omega_body_rps.allFinite() && t.attitude.coeffs().allFinite();
  return finite && t.position_m.cwiseAbs().maxCoeff() < kMaxPositionM &&
         t.velocity_mps.norm() < kMaxSpeedMps && t.omega_body_rps.norm() < kMaxRateRps;
}

}  // namespace

World::World(const dsl::WorldSpec& spec, const std::vector<DroneBodyConfig>& drones,
             std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.spec = spec;
  w.fleet.env.gravity_mps2 = spec.gravity_mps2;
  w.fleet.env.ground = spec.ground;
  w.seed = seed;
  w.fleet.drones.resize(drones.size());
  for (std::size_t i = 0; i < drones.size(); ++i) {
    const DroneBodyConfig& c = drones[i];
    const Airframe* preset = find_airframe(c.model);
    if (!preset)
      throw std::invalid_argument("unknown drone model '" + c.model +
                                  "' (known: " + airframe_names() + ")");
    if (!(c.mass_kg > 0) || !(c.inertia_kgm2.minCoeff() > 0))
      throw std::invalid_argument("drone mass and inertia must be positive");
    DroneSlot& d = w.fleet.drones[i];
    d.airframe = *preset;
    d.airframe.mass_kg = c.mass_kg;
    d.airframe.inertia_kgm2 = c.inertia_kgm2;
  }

  for (const auto& [begin, end] : partition_fleet(static_cast<int>(drones.size()))) {
    auto part = std::make_unique<Partition>();
    Partition& p = *part;
    p.begin = begin;
    p.end = end;
    for (int i = begin; i < end; ++i) {
      const Airframe& af = w.fleet.drones[i].airframe;
      const Eigen::Vector3d& I = af.inertia_kgm2;
      SimTK::Body::Rigid body(SimTK::MassProperties(
          af.mass_kg, SimTK::Vec3(0),
          SimTK::UnitInertia(SimTK::Inertia(I.x(), I.y(), I.z()) / af.mass_kg)));
      SimTK::MobilizedBody::Free mobod(p.matter.Ground(), SimTK::Transform(), body,
                                       SimTK::Transform());
      w.fleet.drones[i].body = mobod.getMobilizedBodyIndex();
    }
    SimTK::Force::Custom(p.forces, new DroneForces(w.fleet, p));
    p.system.realizeTopology();
    p.state = p.system.getDefaultState();
    p.system.realizeModel(p.state);
    for (int i = begin; i < end; ++i) {
      DroneSlot& d = w.fleet.drones[i];
      const DroneBodyConfig& c = drones[i];
      const SimTK::MobilizedBody& mobod = p.matter.getMobilizedBody(d.body);
      d.q0 = mobod.getFirstQIndex(p.state);
      d.u0 = mobod.getFirstUIndex(p.state);
      Eigen::Vector3d pos = c.position_m;
      // A drone placed on (or below) the floor rests on its feet at equilibrium depth.
      const double rest_z = d.airframe.foot_depth_m - d.airframe.mass_kg * spec.gravity_mps2 /
                                                          (4 * w.fleet.contact.stiffness_Npm);
      d.truth.on_ground = spec.ground && pos.z() <= d.airframe.foot_depth_m;
      if (d.truth.on_ground) pos.z() = rest_z;
      mobod.setQToFitTransform(p.state, SimTK::Transform(SimTK::Rotation(c.yaw_rad, SimTK::ZAxis),
                                                         SimTK::Vec3(pos.x(), pos.y(), pos.z())));
      d.truth.position_m = pos;
      d.truth.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()));
      d.truth.specific_force_body_mps2 =
          Eigen::Vector3d(0, 0, d.truth.on_ground ? spec.gravity_mps2 : 0);
    }
    p.system.realize(p.state, SimTK::Stage::Position);
    w.partitions.push_back(std::move(part));
  }
}

World::~World() = default;

int World::drone_count() const { return static_cast<int>(impl_->fleet.drones.size()); }

int World::partition_count() const { return static_cast<int>(impl_->partitions.size()); }

std::pair<int, int> World::partition_range(int p) const {
  const Partition& part = *impl_->partitions.at(p);
  return {part.begin, part.end};
}

void World::begin_tick(dsl::SimTime now) { impl_->now = now; }

void World::set_motor_pwm(int drone, const std::array<std::uint16_t, 4>& pwm) {
  impl_->fleet.drones.at(drone).pwm = pwm;
}

void World::step_partition(int pi) {
  Impl& w = *impl_;
  Partition& p = *w.partitions[pi];
  const dsl::SimTime t_end = w.now + kStep;

  for (int i = p.begin; i < p.end; ++i) {
    DroneSlot& d = w.fleet.drones[i];
    std::array<double, 4> motor_v{};
    if (!d.truth.crashed)
      for (int m = 0; m < 4; ++m) motor_v[m] = d.pwm[m] / 65535.0 * d.truth.battery_v;
    step_motors(d.airframe, motor_v, kStepS, d.motors);
  }

  SimTK::State& s = p.state;
  s.setTime(dsl::time_to_seconds(w.now));
  p.system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector& udot = s.getUDot();
  SimTK::Vector& u = s.updU();
  SimTK::Vector& q = s.updQ();
  for (int i = p.begin; i < p.end; ++i) {
    DroneSlot& d = w.fleet.drones[i];
    double* ub = &u[d.u0];
    double* qb = &q[d.q0];
    if (d.frozen) {
      for (int k = 0; k < 6; ++k) ub[k] = 0;
      continue;
    }
    // Semi-implicit Euler: velocities first, then positions from the new velocities.
    for (int k = 0; k < 6; ++k) ub[k] += kStepS * udot[d.u0 + k];
    const double wx = ub[0], wy = ub[1], wz = ub[2];
    const double qw = qb[0], qx = qb[1], qy = qb[2], qz = qb[3];
    // dq/dt = 1/2 (0, w) * q with w in the world frame (Free mobilizer convention).
    const double hh = 0.5 * kStepS;
    double nw = qw - hh * (wx * qx + wy * qy + wz * qz);
    double nx = qx + hh * (wx * qw + wy * qz - wz * qy);
    double ny = qy + hh * (wy * qw + wz * qx - wx * qz);
    double nz = qz + hh * (wz * qw + wx * qy - wy * qx);
    const double inv = 1.0 / std::sqrt(nw * nw + nx * nx + ny * ny + nz * nz);
    qb[0] = nw * inv;
    qb[1] = nx * inv;
    qb[2] = ny * inv;
    qb[3] = nz * inv;
    for (int k = 0; k < 3; ++k) qb[4 + k] += kStepS * ub[3 + k];

    DroneTruth next = d.truth;
    next.attitude = Eigen::Quaterniond(qb[0], qb[1], qb[2], qb[3]);
    next.position_m = {qb[4], qb[5], qb[6]};
    next.velocity_mps = {ub[3], ub[4], ub[5]};
    next.omega_body_rps = next.attitude.conjugate() * Eigen::Vector3d(ub[0], ub[1], ub[2]);
    next.specific_force_body_mps2 = d.loads.specific_force_body_mps2;
    next.on_ground = d.loads.on_ground;
    if (!finite_and_bounded(next)) {
      // The flight ends where the state was last sound.
      d.frozen = true;
      d.truth.crashed = true;
      d.truth.velocity_mps.setZero();
      d.truth.omega_body_rps.setZero();
      for (int k = 0; k < 6; ++k) ub[k] = 0;
      const Eigen::Quaterniond& a = d.truth.attitude;
      qb[0] = a.w(), qb[1] = a.x(), qb[2] = a.y(), qb[3] = a.z();
      for (int k = 0; k < 3; ++k) qb[4 + k] = d.truth.position_m[k];
      p.events.push_back(
          {t_end, i, "numerical", "state not finite or out of bounds; flight ended"});
      continue;
    }
    if (d.loads.impact_speed_mps > kImpactCrashSpeedMps && !d.truth.crashed) {
      next.crashed = true;
      char buf[96];
      std::snprintf(buf, sizeof buf, "hit the ground at %.2f m/s", d.loads.impact_speed_mps);
      p.events.push_back({t_end, i, "impact", buf});
    }
    d.truth = next;
  }
}

void World::end_tick() {
  Impl& w = *impl_;
  for (auto& p : w.partitions) {
    w.events.insert(w.events.end(), p->events.begin(), p->events.end());
    p->events.clear();
  }
  std::stable_sort(w.events.begin(), w.events.end(),
                   [](const PhysicsEvent& a, const PhysicsEvent& b) {
                     return a.time != b.time ? a.time < b.time : a.drone < b.drone;
                   });
}

const DroneTruth& World::truth(int drone) const { return impl_->fleet.drones.at(drone).truth; }

std::vector<PhysicsEvent> World::take_events() {
  std::vector<PhysicsEvent> out;
  out.swap(impl_->events);
  return out;
}

}  // namespace crazysim::rt
