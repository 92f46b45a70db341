// The Simbody side of the world: one MultibodySystem per partition, a free body per
// drone, one custom force element that computes every drone's loads, stepped by hand
// (semi-implicit Euler at 1 ms). docs/architecture.md ("Physics") says why it is shaped so.
#include "runtime/world/world.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "runtime/world/airframe.h"
#include "runtime/world/battery.h"
#include "runtime/world/contact.h"
#include "runtime/world/downwash.h"
#include "runtime/world/drone_dynamics.h"
#include "runtime/world/partitioning.h"
#include "runtime/world/spatial_grid.h"
#include "runtime/world/wind.h"

namespace crazysim::rt {

namespace {

// Beyond these a state is numerical trouble, not flight.
constexpr double kMaxPositionM = 1e4;
constexpr double kMaxSpeedMps = 500;
constexpr double kMaxRateRps = 2000;
// A contact point touching down faster than this is a crash.
constexpr double kImpactCrashSpeedMps = 3.0;
// A rotor spins (a struck one crashes the drone) while it pushes more than this.
constexpr double kSpinningThrustN = 1e-3;
// The electronics brown out (the regulator drops out and the MCUs reset) when the
// cell's terminal voltage stays below this for kBrownOutTime: the motors stop for good.
constexpr double kBrownOutV = 2.0;
constexpr dsl::SimTime kBrownOutTime = 20000;  // us
// Grid columns: wide enough that a collision partner is in the 3 x 3 columns around.
constexpr double kGridCellM = 0.5;

// Everything about one drone that lives across steps (apart from Simbody's state).
struct DroneSlot {
  Airframe airframe;
  MotorState motors;
  Battery battery;
  std::array<std::uint16_t, 4> pwm{};
  std::array<double, 4> motor_share{1, 1, 1, 1};
  std::optional<double> battery_override_v;
  AirAtDrone air;
  BodyLoads loads;       // computed by the force element during the last step
  ContactLoads contact;  // from other drones and obstacles' sides, for the coming step
  double reach_m = 0;    // centre of mass to the farthest point of its contact spheres
  DroneTruth truth;
  bool frozen = false;                  // numerical trouble: the body no longer moves
  dsl::SimTime below_brown_out_us = 0;  // how long the terminal voltage has been below it
  int q0 = 0, u0 = 0;                   // first q and u of the body in its partition's state
  SimTK::MobilizedBodyIndex body;
};

// What the force elements of all partitions read: constants and the drones' slots.
struct FleetData {
  Environment env;
  GroundContact contact;
  std::vector<DroneSlot> drones;
};

std::string format(const char* fmt, double a) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

}  // namespace

struct Partition;

struct World::Impl {
  dsl::WorldSpec spec;
  Geometry geometry;
  std::uint64_t seed = 0;
  FleetData fleet;
  std::vector<std::unique_ptr<Partition>> partitions;
  dsl::SimTime now = 0;
  std::vector<PhysicsEvent> events;
  Wind wind;
  DownwashModel downwash;
  // Snapshot of the tick's start, for what crosses drones.
  std::vector<Eigen::Vector3d> snap_position;
  std::vector<double> snap_thrust_N;
  std::vector<Eigen::Vector3d> snap_velocity;
  std::vector<Eigen::Matrix3d> snap_rotation;     // body to world
  std::vector<Eigen::Vector3d> snap_omega_world;  // rad/s, world frame
  std::vector<char> snap_crashed, snap_frozen;
  double snap_top_z = 0;  // highest drone: nothing is below a drone higher than the rest
  SpatialGrid grid{kGridCellM};

  Impl(const dsl::WorldSpec& s, std::uint64_t sd)
      : spec(s),
        seed(sd),
        wind(Eigen::Vector3d(s.wind_mps.x, s.wind_mps.y, s.wind_mps.z), s.gust_mps, sd) {}

  void apply_downwash(int i);
  void compute_contacts(int i, std::vector<PhysicsEvent>& out);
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
// gravity, rotors, drag, downwash and contact.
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
      Eigen::Vector3d f = d.loads.force_world_N;
      Eigen::Vector3d t = d.loads.torque_world_Nm;
      if (d.contact.touching) {
        f += d.contact.force_N;
        t += d.contact.torque_Nm;
      }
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

Geometry geometry_of(const dsl::WorldSpec& spec) {
  Geometry g;
  g.floor = spec.ground;
  const auto v = [](const dsl::Vec3& p) { return Eigen::Vector3d(p.x, p.y, p.z); };
  for (const dsl::Obstacle& o : spec.obstacles) {
    if (o.shape == dsl::Obstacle::Shape::Cylinder)
      g.shapes.push_back(
          Shape::cylinder(v(o.cylinder.base_m), o.cylinder.radius_m, o.cylinder.height_m));
    else
      g.shapes.push_back(Shape::box(v(o.box.min_m), v(o.box.max_m)));
  }
  if (spec.room) g.shapes.push_back(Shape::room(v(spec.room->min_m), v(spec.room->max_m)));
  return g;
}

World::World(const dsl::WorldSpec& spec, const std::vector<DroneBodyConfig>& drones,
             std::uint64_t seed)
    : impl_(std::make_unique<Impl>(spec, seed)) {
  Impl& impl = *impl_;
  if (!std::isfinite(spec.gravity_mps2))
    throw std::invalid_argument("gravity must be a finite number");
  impl.fleet.env.gravity_mps2 = spec.gravity_mps2;
  impl.fleet.env.ground = spec.ground;
  impl.geometry = geometry_of(spec);
  impl.fleet.env.obstacles = impl.geometry.shapes;
  impl.fleet.drones.resize(drones.size());
  for (std::size_t i = 0; i < drones.size(); ++i) {
    const DroneBodyConfig& c = drones[i];
    if (!(c.mass_kg > 0) || !(c.inertia_kgm2.minCoeff() > 0))
      throw std::invalid_argument("drone mass and inertia must be positive");
    if (!c.position_m.allFinite() || !std::isfinite(c.yaw_rad))
      throw std::invalid_argument("drone position and yaw must be finite");
    DroneSlot& d = impl.fleet.drones[i];
    d.airframe = airframe(c.model);
    d.airframe.mass_kg = c.mass_kg;
    d.airframe.inertia_kgm2 = c.inertia_kgm2;
    d.reach_m = contact_reach_m(d.airframe);
    if (!(c.battery_capacity_Ah > 0) || !(c.battery_charge >= 0 && c.battery_charge <= 1))
      throw std::invalid_argument("battery capacity must be positive and its charge 0..1");
    BatteryConfig cell;
    cell.capacity_Ah = c.battery_capacity_Ah;
    cell.initial_charge = c.battery_charge;
    d.battery = Battery(cell);
  }
  impl.snap_position.resize(drones.size());
  impl.snap_thrust_N.resize(drones.size());
  impl.snap_crashed.resize(drones.size());
  impl.snap_velocity.resize(drones.size());
  impl.snap_frozen.resize(drones.size());
  impl.snap_rotation.resize(drones.size());
  impl.snap_omega_world.resize(drones.size());

  for (const auto& [begin, end] : partition_fleet(static_cast<int>(drones.size()))) {
    auto part = std::make_unique<Partition>();
    Partition& p = *part;
    p.begin = begin;
    p.end = end;
    for (int i = begin; i < end; ++i) {
      const Airframe& af = impl.fleet.drones[i].airframe;
      const Eigen::Vector3d& I = af.inertia_kgm2;
      SimTK::Body::Rigid body(SimTK::MassProperties(
          af.mass_kg, SimTK::Vec3(0),
          SimTK::UnitInertia(SimTK::Inertia(I.x(), I.y(), I.z()) / af.mass_kg)));
      SimTK::MobilizedBody::Free mobod(p.matter.Ground(), SimTK::Transform(), body,
                                       SimTK::Transform());
      impl.fleet.drones[i].body = mobod.getMobilizedBodyIndex();
    }
    SimTK::Force::Custom(p.forces, new DroneForces(impl.fleet, p));
    p.system.realizeTopology();
    p.state = p.system.getDefaultState();
    p.system.realizeModel(p.state);
    for (int i = begin; i < end; ++i) {
      DroneSlot& d = impl.fleet.drones[i];
      const DroneBodyConfig& c = drones[i];
      const SimTK::MobilizedBody& mobod = p.matter.getMobilizedBody(d.body);
      d.q0 = mobod.getFirstQIndex(p.state);
      d.u0 = mobod.getFirstUIndex(p.state);
      Eigen::Vector3d pos = c.position_m;
      // A drone placed on (or below) the floor rests on its feet at equilibrium depth.
      const double rest_z = d.airframe.foot_depth_m - d.airframe.mass_kg * spec.gravity_mps2 /
                                                          (4 * impl.fleet.contact.stiffness_Npm);
      d.truth.on_ground = spec.ground && pos.z() <= d.airframe.foot_depth_m;
      if (d.truth.on_ground) pos.z() = rest_z;
      mobod.setQToFitTransform(p.state, SimTK::Transform(SimTK::Rotation(c.yaw_rad, SimTK::ZAxis),
                                                         SimTK::Vec3(pos.x(), pos.y(), pos.z())));
      d.truth.position_m = pos;
      d.truth.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()));
      d.truth.specific_force_body_mps2 =
          Eigen::Vector3d(0, 0, d.truth.on_ground ? spec.gravity_mps2 : 0);
      d.truth.battery_v = d.battery.voltage_v();
      d.truth.battery_charge = d.battery.charge();
    }
    p.system.realize(p.state, SimTK::Stage::Position);
    p.events.reserve(16);
    impl.partitions.push_back(std::move(part));
  }
}

World::~World() = default;

int World::drone_count() const { return static_cast<int>(impl_->fleet.drones.size()); }

int World::partition_count() const { return static_cast<int>(impl_->partitions.size()); }

std::pair<int, int> World::partition_range(int p) const {
  const Partition& part = *impl_->partitions.at(p);
  return {part.begin, part.end};
}

void World::begin_tick(dsl::SimTime now) {
  Impl& impl = *impl_;
  impl.now = now;
  const Eigen::Vector3d& air = impl.wind.step(dsl::time_to_seconds(World::kStep));
  const auto n = impl.fleet.drones.size();
  impl.snap_top_z = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const DroneSlot& d = impl.fleet.drones[i];
    impl.snap_position[i] = d.truth.position_m;
    impl.snap_velocity[i] = d.truth.velocity_mps;
    impl.snap_rotation[i] = d.truth.attitude.toRotationMatrix();
    impl.snap_omega_world[i] = impl.snap_rotation[i] * d.truth.omega_body_rps;
    const auto& t = d.motors.thrust_N;
    impl.snap_thrust_N[i] = d.frozen ? 0 : t[0] + t[1] + t[2] + t[3];
    impl.snap_crashed[i] = d.truth.crashed;
    impl.snap_frozen[i] = d.frozen;
    if (!d.frozen) impl.snap_top_z = std::max(impl.snap_top_z, d.truth.position_m.z());
  }
  if (n > 1) impl.grid.build(impl.snap_position);
  for (auto& d : impl.fleet.drones) d.air.wind_mps = air;
}

void World::set_motor_pwm(int drone, const std::array<std::uint16_t, 4>& pwm) {
  impl_->fleet.drones.at(drone).pwm = pwm;
}

void World::set_motor_share(int drone, int motor, double share) {
  impl_->fleet.drones.at(drone).motor_share.at(motor) = std::clamp(share, 0.0, 1.0);
}

void World::set_battery_override(int drone, std::optional<double> voltage_v) {
  DroneSlot& d = impl_->fleet.drones.at(drone);
  d.battery_override_v = voltage_v;
  d.truth.battery_v = voltage_v ? *voltage_v : d.battery.voltage_v();
}

void World::kill(int drone, dsl::SimTime now, bool event) {
  DroneSlot& d = impl_->fleet.drones.at(drone);
  if (d.truth.crashed) return;
  d.truth.crashed = true;
  d.truth.crash_cause = CrashCause::Killed;
  if (event) impl_->events.push_back({now, drone, "kill", "motors stopped by a kill", -1});
}

void World::place(int drone, const Eigen::Vector3d& position_m,
                  const Eigen::Quaterniond& attitude) {
  Impl& impl = *impl_;
  DroneSlot& d = impl.fleet.drones.at(drone);
  for (auto& part : impl.partitions) {
    if (drone < part->begin || drone >= part->end) continue;
    const Eigen::Quaterniond a = attitude.normalized();
    SimTK::Vector& q = part->state.updQ();
    SimTK::Vector& u = part->state.updU();
    q[d.q0] = a.w(), q[d.q0 + 1] = a.x(), q[d.q0 + 2] = a.y(), q[d.q0 + 3] = a.z();
    for (int k = 0; k < 3; ++k) q[d.q0 + 4 + k] = position_m[k];
    for (int k = 0; k < 6; ++k) u[d.u0 + k] = 0;
  }
  d.motors = MotorState{};
  d.truth.position_m = position_m;
  d.truth.attitude = attitude.normalized();
  d.truth.velocity_mps.setZero();
  d.truth.omega_body_rps.setZero();
  d.truth.motor_thrust_N = {0, 0, 0, 0};
}

Eigen::Vector3d World::wind_mps() const { return impl_->wind.velocity_mps(); }

void World::Impl::apply_downwash(int i) {
  DroneSlot& d = fleet.drones[i];
  d.air.downwash_force_N.setZero();
  if (fleet.drones.size() < 2) return;
  const Eigen::Vector3d& p = snap_position[i];
  if (p.z() + downwash.min_depth_m > snap_top_z) return;  // nobody above
  const int reach = static_cast<int>(std::ceil(downwash.max_offset_m() / grid.cell_m()));
  double down_N = 0;
  grid.for_each_near(p, reach, [&](int j) {
    if (j == i) return;
    const Eigen::Vector3d d_ij = snap_position[j] - p;
    if (d_ij.z() < downwash.min_depth_m || d_ij.z() > downwash.max_depth_m) return;
    down_N += downwash.force_N(snap_thrust_N[j], d_ij.z(),
                               std::sqrt(d_ij.x() * d_ij.x() + d_ij.y() * d_ij.y()));
  });
  d.air.downwash_force_N.z() = -down_N;
}

// Contact with other drones and with the obstacles' sides (runtime/world/contact.h), from
// the tick's snapshot (the state after the last step, at `now`), each drone for itself: the
// loads on two touching drones are equal and opposite, whatever the partitions. A contact
// that strikes a spinning rotor or closes too fast crashes the drone (`contact_crashes`).
void World::Impl::compute_contacts(int i, std::vector<PhysicsEvent>& out) {
  DroneSlot& a = fleet.drones[i];
  a.contact.touching = false;  // the loads are read only when touching
  if (a.frozen) return;
  // Broad phase first: the 3 x 3 columns around, then the centres' distance against both
  // reaches; most drones of a sparse fleet stop here.
  const Eigen::Vector3d& pi = snap_position[i];
  // At most 8 bodies fit within two reaches of a drone without overlapping it.
  std::array<int, 8> near{};
  int n_near = 0;
  if (fleet.drones.size() > 1)
    grid.for_each_near(pi, 1, [&](int j) {
      if (j == i || snap_frozen[j] || n_near == static_cast<int>(near.size())) return;
      const double reach = a.reach_m + fleet.drones[j].reach_m;
      if ((snap_position[j] - pi).squaredNorm() < reach * reach) near[n_near++] = j;
    });
  const std::vector<Shape>& shapes = fleet.env.obstacles;
  if (n_near == 0 && shapes.empty()) return;
  const BodyMotion me{pi, snap_rotation[i], snap_velocity[i], snap_omega_world[i]};
  ContactLoads drones, boxes;
  int other = -1;
  for (int k = 0; k < n_near; ++k) {
    const int j = near[k];
    const BodyMotion them{snap_position[j], snap_rotation[j], snap_velocity[j],
                          snap_omega_world[j]};
    const bool was = drones.touching;
    add_drone_contact(a.airframe, me, fleet.drones[j].airframe, them, ContactParams{}, drones);
    if (drones.touching && !was) other = j;
  }
  std::size_t shape_hit = 0;
  for (std::size_t b = 0; b < shapes.size(); ++b) {
    const bool was = boxes.touching;
    add_shape_contact(a.airframe, me, shapes[b], ContactParams{}, boxes);
    if (boxes.touching && !was) shape_hit = b;
  }
  a.contact = drones;
  if (boxes.touching) {
    a.contact.force_N += boxes.force_N;
    a.contact.torque_Nm += boxes.torque_Nm;
    a.contact.overlap_m = std::max(a.contact.overlap_m, boxes.overlap_m);
    a.contact.closing_mps = std::max(a.contact.closing_mps, boxes.closing_mps);
    a.contact.rotor_struck |= boxes.rotor_struck;
    a.contact.touching = true;
  }
  if (a.truth.crashed) return;
  const auto& th = a.motors.thrust_N;
  const bool spinning = th[0] + th[1] + th[2] + th[3] > kSpinningThrustN;
  if (contact_crashes(drones, spinning)) {
    a.truth.crashed = true;
    a.truth.crash_cause = CrashCause::Collision;
    out.push_back({now, i, "collision",
                   format("closing speed %.2f m/s", drones.closing_mps) +
                       (drones.rotor_struck && spinning ? ", prop strike" : ""),
                   other});
  } else if (contact_crashes(boxes, spinning)) {
    a.truth.crashed = true;
    a.truth.crash_cause = CrashCause::Obstacle;
    out.push_back({now, i, "obstacle",
                   "hit " + shape_label(shapes, shape_hit, pi) +
                       format(" at %.2f m/s", boxes.closing_mps) +
                       (boxes.rotor_struck && spinning ? ", prop strike" : ""),
                   -1});
  }
}

void World::step_partition(int pi) {
  Impl& impl = *impl_;
  Partition& p = *impl.partitions[pi];
  const dsl::SimTime t_end = impl.now + kStep;

  for (int i = p.begin; i < p.end; ++i) {
    DroneSlot& d = impl.fleet.drones[i];
    impl.compute_contacts(i, p.events);
    std::array<double, 4> motor_v{};
    const double vbat = d.truth.battery_v;
    if (!d.truth.crashed)
      for (int m = 0; m < 4; ++m) motor_v[m] = d.pwm[m] / 65535.0 * vbat;
    step_motors(d.airframe, motor_v, d.motor_share, dsl::time_to_seconds(World::kStep), d.motors);
    d.truth.motor_thrust_N = d.motors.thrust_N;
    impl.apply_downwash(i);
  }

  SimTK::State& s = p.state;
  s.setTime(dsl::time_to_seconds(impl.now));
  p.system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector& udot = s.getUDot();
  SimTK::Vector& u = s.updU();
  SimTK::Vector& q = s.updQ();
  for (int i = p.begin; i < p.end; ++i) {
    DroneSlot& d = impl.fleet.drones[i];
    double* ub = &u[d.u0];
    double* qb = &q[d.q0];
    if (d.frozen) {
      for (int k = 0; k < 6; ++k) ub[k] = 0;
      continue;
    }
    // Semi-implicit Euler: velocities first, then positions from the new velocities.
    for (int k = 0; k < 6; ++k) ub[k] += dsl::time_to_seconds(World::kStep) * udot[d.u0 + k];
    const double wx = ub[0], wy = ub[1], wz = ub[2];
    const double qw = qb[0], qx = qb[1], qy = qb[2], qz = qb[3];
    // dq/dt = 1/2 (0, w) * q with w in the world frame (Free mobilizer convention).
    const double hh = 0.5 * dsl::time_to_seconds(World::kStep);
    const double nw = qw - hh * (wx * qx + wy * qy + wz * qz);
    const double nx = qx + hh * (wx * qw + wy * qz - wz * qy);
    const double ny = qy + hh * (wy * qw + wz * qx - wx * qz);
    const double nz = qz + hh * (wz * qw + wx * qy - wy * qx);
    const double inv = 1.0 / std::sqrt(nw * nw + nx * nx + ny * ny + nz * nz);
    qb[0] = nw * inv;
    qb[1] = nx * inv;
    qb[2] = ny * inv;
    qb[3] = nz * inv;
    for (int k = 0; k < 3; ++k) qb[4 + k] += dsl::time_to_seconds(World::kStep) * ub[3 + k];

    DroneTruth next = d.truth;
    next.attitude = Eigen::Quaterniond(qb[0], qb[1], qb[2], qb[3]);
    next.position_m = {qb[4], qb[5], qb[6]};
    next.velocity_mps = {ub[3], ub[4], ub[5]};
    next.omega_body_rps = next.attitude.conjugate() * Eigen::Vector3d(ub[0], ub[1], ub[2]);
    next.specific_force_body_mps2 = d.loads.specific_force_body_mps2;
    next.on_ground = d.loads.on_ground;
    if (!finite_and_bounded(next) || !d.loads.force_world_N.allFinite()) {
      // The flight ends where the state was last sound.
      d.frozen = true;
      d.truth.crashed = true;
      if (d.truth.crash_cause == CrashCause::None) d.truth.crash_cause = CrashCause::Numerical;
      d.truth.velocity_mps.setZero();
      d.truth.omega_body_rps.setZero();
      d.truth.motor_thrust_N = {0, 0, 0, 0};
      d.motors = MotorState{};
      for (int k = 0; k < 6; ++k) ub[k] = 0;
      const Eigen::Quaterniond& a = d.truth.attitude;
      qb[0] = a.w(), qb[1] = a.x(), qb[2] = a.y(), qb[3] = a.z();
      for (int k = 0; k < 3; ++k) qb[4 + k] = d.truth.position_m[k];
      p.events.push_back(
          {t_end, i, "numerical", "state not finite or out of bounds; flight ended", -1});
      continue;
    }
    if (d.loads.impact_speed_mps > kImpactCrashSpeedMps && !next.crashed) {
      next.crashed = true;
      next.crash_cause = CrashCause::Impact;
      p.events.push_back(
          {t_end, i, "impact", format("hit the ground at %.2f m/s", d.loads.impact_speed_mps), -1});
    }
    d.battery.step(d.motors.thrust_N, d.airframe.rotor_radius_m, dsl::time_to_seconds(World::kStep),
                   next.crash_cause != CrashCause::BrownOut);
    next.battery_v = d.battery_override_v ? *d.battery_override_v : d.battery.voltage_v();
    next.battery_current_a = d.battery.current_a();
    next.battery_charge = d.battery.charge();
    d.below_brown_out_us = next.battery_v < kBrownOutV ? d.below_brown_out_us + kStep : 0;
    if (d.below_brown_out_us >= kBrownOutTime && !next.crashed) {
      next.crashed = true;
      next.crash_cause = CrashCause::BrownOut;
      p.events.push_back({t_end, i, "brown_out",
                          format("battery at %.2f V under load; electronics reset, motors stopped",
                                 next.battery_v),
                          -1});
    }
    d.truth = next;
  }
}

void World::end_tick() {
  Impl& impl = *impl_;
  for (auto& p : impl.partitions) {
    impl.events.insert(impl.events.end(), p->events.begin(), p->events.end());
    p->events.clear();
  }
  std::stable_sort(impl.events.begin(), impl.events.end(),
                   [](const PhysicsEvent& a, const PhysicsEvent& b) {
                     return a.time != b.time ? a.time < b.time : a.drone < b.drone;
                   });
}

const DroneTruth& World::truth(int drone) const { return impl_->fleet.drones.at(drone).truth; }

const Geometry& World::geometry() const { return impl_->geometry; }

std::vector<PhysicsEvent> World::take_events() {
  std::vector<PhysicsEvent> out;
  out.swap(impl_->events);
  return out;
}

}  // namespace crazysim::rt
