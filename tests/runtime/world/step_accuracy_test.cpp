// How far the world's 1 ms semi-implicit Euler steps (Simbody, by hand) drift from a
// fine-step reference: the same loads (compute_loads, the motor lag as an ODE) integrated
// with classical Runge-Kutta at 10 us. Open-loop manoeuvres in free air; the figures are
// quoted in docs/performance.md (run with CRAZYSIM_PRINT_ACCURACY=1 to print them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "runtime/world/airframe.h"
#include "runtime/world/drone_dynamics.h"
#include "runtime/world/world.h"

namespace crazysim::rt {
namespace {

constexpr double kVbat = 3.9;
using Pwm = std::array<std::uint16_t, 4>;
using Profile = std::function<Pwm(double t_s)>;  // piecewise constant per ms

struct RefState {
  Eigen::Vector3d p, v, w;  // w in the world frame
  Eigen::Quaterniond q;
  std::array<double, 4> thrust{};
};

// Reference: RK4 at 10 us of position, attitude, velocities and rotor thrusts.
RefState reference(const Airframe& af, const Eigen::Vector3d& p0, const Profile& pwm, double T) {
  Environment env;
  env.ground = false;
  RefState s{
      p0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}};
  const Eigen::Matrix3d I_body = af.inertia_kgm2.asDiagonal();
  struct D {
    Eigen::Vector3d dp, dv, dw;
    Eigen::Vector4d dq;
    std::array<double, 4> dt;
  };
  auto deriv = [&](const RefState& x, const std::array<double, 4>& target) {
    BodyKinematics k{x.p, x.q.normalized(), x.v, x.w};
    MotorState m;
    m.thrust_N = m.mean_thrust_N = x.thrust;
    const BodyLoads l = compute_loads(af, env, GroundContact{}, k, m, AirAtDrone{}, false);
    D d;
    d.dp = x.v;
    d.dv = l.force_world_N / af.mass_kg;
    const Eigen::Matrix3d R = k.attitude.toRotationMatrix();
    const Eigen::Matrix3d Iw = R * I_body * R.transpose();
    d.dw = Iw.inverse() * (l.torque_world_Nm - x.w.cross(Iw * x.w));
    const Eigen::Quaterniond wq(0, x.w.x(), x.w.y(), x.w.z());
    const Eigen::Quaterniond qd = wq * x.q;
    d.dq = 0.5 * Eigen::Vector4d(qd.w(), qd.x(), qd.y(), qd.z());
    for (int i = 0; i < 4; ++i) {
      const double tau = target[i] > x.thrust[i] ? af.motor_tau_up_s : af.motor_tau_down_s;
      d.dt[i] = (target[i] - x.thrust[i]) / tau;
    }
    return d;
  };
  auto add = [](const RefState& x, const D& d, double h) {
    RefState y = x;
    y.p += h * d.dp;
    y.v += h * d.dv;
    y.w += h * d.dw;
    Eigen::Vector4d q(x.q.w(), x.q.x(), x.q.y(), x.q.z());
    q += h * d.dq;
    y.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    for (int i = 0; i < 4; ++i) y.thrust[i] += h * d.dt[i];
    return y;
  };
  const int ms = static_cast<int>(std::lround(T * 1000));
  const double h = 1e-5;
  for (int k = 0; k < ms; ++k) {
    const Pwm cmd = pwm(k * 1e-3);
    std::array<double, 4> target;
    for (int i = 0; i < 4; ++i) target[i] = af.thrust.thrust_N(cmd[i] / 65535.0 * kVbat);
    for (int j = 0; j < 100; ++j) {
      const D k1 = deriv(s, target);
      const D k2 = deriv(add(s, k1, h / 2), target);
      const D k3 = deriv(add(s, k2, h / 2), target);
      const D k4 = deriv(add(s, k3, h), target);
      s.p += h / 6 * (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp);
      s.v += h / 6 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv);
      s.w += h / 6 * (k1.dw + 2 * k2.dw + 2 * k3.dw + k4.dw);
      Eigen::Vector4d q(s.q.w(), s.q.x(), s.q.y(), s.q.z());
      q += h / 6 * (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq);
      s.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
      for (int i = 0; i < 4; ++i)
        s.thrust[i] += h / 6 * (k1.dt[i] + 2 * k2.dt[i] + 2 * k3.dt[i] + k4.dt[i]);
    }
  }
  return s;
}

struct Error {
  double position_mm, attitude_deg, travel_m, turn_deg;
};

Error compare(const Profile& pwm, double T) {
  const Airframe& af = airframe(DroneModel::Cf21);
  dsl::WorldSpec spec;
  spec.ground = false;
  DroneBodyConfig c;
  c.position_m = {0, 0, 1};
  World w(spec, {c}, 1);
  w.set_battery_override(0, kVbat);
  dsl::SimTime now = 0;
  const int ms = static_cast<int>(std::lround(T * 1000));
  for (int k = 0; k < ms; ++k) {
    w.set_motor_pwm(0, pwm(k * 1e-3));
    w.begin_tick(now);
    w.step_partition(0);
    w.end_tick();
    now += World::kStep;
  }
  const RefState ref = reference(af, c.position_m, pwm, T);
  const DroneTruth& t = w.truth(0);
  Error e;
  e.position_mm = (t.position_m - ref.p).norm() * 1000;
  e.attitude_deg = Eigen::AngleAxisd(t.attitude.conjugate() * ref.q).angle() * 180 / M_PI;
  e.travel_m = (ref.p - c.position_m).norm();
  e.turn_deg = Eigen::AngleAxisd(ref.q).angle() * 180 / M_PI;
  if (std::getenv("CRAZYSIM_PRINT_ACCURACY"))
    std::printf(
        "T %.2f s: travel %.3f m, turn %.1f deg -> position error %.3f mm, "
        "attitude error %.4f deg\n",
        T, e.travel_m, e.turn_deg, e.position_mm, e.attitude_deg);
  return e;
}

std::uint16_t pwm_at(double thrust_N) {
  const Airframe& af = airframe(DroneModel::Cf21);
  double lo = 0.5, hi = kVbat;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (af.thrust.thrust_N(mid) < thrust_N ? lo : hi) = mid;
  }
  return static_cast<std::uint16_t>(std::lround(lo / kVbat * 65535));
}

TEST(StepAccuracy, ClimbAgainstFineStepReference) {
  const std::uint16_t up = pwm_at(0.029 * 9.81 / 4 * 1.3);
  const Error e = compare([&](double) { return Pwm{up, up, up, up}; }, 1.0);
  EXPECT_GT(e.travel_m, 0.5);
  EXPECT_LT(e.position_mm, 2.5);  // 0.2 % of the travel
}

TEST(StepAccuracy, RollManoeuvreAgainstFineStepReference) {
  const std::uint16_t hover = pwm_at(0.029 * 9.81 / 4);
  const std::uint16_t hi = pwm_at(0.029 * 9.81 / 4 * 1.05), lo = pwm_at(0.029 * 9.81 / 4 * 0.95);
  // Roll one way for 100 ms, back for 100 ms, then even: a flip-free bank.
  const Error e = compare(
      [&](double t) {
        if (t < 0.1) return Pwm{hi, hi, lo, lo};
        if (t < 0.2) return Pwm{lo, lo, hi, hi};
        return Pwm{hover, hover, hover, hover};
      },
      0.5);
  EXPECT_GT(e.turn_deg, 5);
  EXPECT_LT(e.attitude_deg, 0.05);
  EXPECT_LT(e.position_mm, 1.5);
}

TEST(StepAccuracy, YawSpinAgainstFineStepReference) {
  const std::uint16_t hi = pwm_at(0.029 * 9.81 / 4 * 1.1), lo = pwm_at(0.029 * 9.81 / 4 * 0.9);
  const Error e = compare([&](double) { return Pwm{hi, lo, hi, lo}; }, 0.5);
  EXPECT_GT(e.turn_deg, 10);
  EXPECT_LT(e.attitude_deg, 0.005 * e.turn_deg);
}

}  // namespace
}  // namespace crazysim::rt
