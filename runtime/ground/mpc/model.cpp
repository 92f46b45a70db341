#include "runtime/ground/mpc/model.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace crazysim::rt::mpc {

namespace {
// The thrust axis and, if `d` is non-null, its Jacobian, from one set of sines and cosines.
Eigen::Vector3d axis_and_jacobian(double roll, double pitch, double yaw, double* d) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  if (d) {
    d[0] = -sr * cy * sp + cr * sy;
    d[1] = -sr * sp * sy - cr * cy;
    d[2] = -sr * cp;
    d[3] = cr * cy * cp;
    d[4] = cr * cp * sy;
    d[5] = -cr * sp;
    d[6] = -cr * sy * sp + sr * cy;
    d[7] = cr * sp * cy + sr * sy;
    d[8] = 0;
  }
  return {cr * cy * sp + sr * sy, cr * sp * sy - sr * cy, cr * cp};
}
}  // namespace

Eigen::Vector3d thrust_axis(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  return {cr * cy * sp + sr * sy, cr * sp * sy - sr * cy, cr * cp};
}

Eigen::Matrix3d thrust_axis_jacobian(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d d;
  d.col(0) << -sr * cy * sp + cr * sy, -sr * sp * sy - cr * cy, -sr * cp;
  d.col(1) << cr * cy * cp, cr * cp * sy, -cr * sp;
  d.col(2) << -cr * sy * sp + sr * cy, cr * sp * cy + sr * sy, 0;
  return d;
}

State integrate_rk4(const ModelConfig& m, State x, const Input& u, double dt_s, int substeps) {
  const double h = dt_s / substeps;
  for (int i = 0; i < substeps; ++i) {
    const State k1 = dynamics(m, x, u);
    const State k2 = dynamics(m, x + h / 2 * k1, u);
    const State k3 = dynamics(m, x + h / 2 * k2, u);
    const State k4 = dynamics(m, x + h * k3, u);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

State dynamics(const ModelConfig& m, const State& x, const Input& u) {
  State f;
  f.segment<3>(0) = x.segment<3>(3);
  f.segment<3>(3) = thrust_axis(x[6], x[7], x[8]) * u[3];
  f[5] -= m.gravity_mps2;
  f[6] = (u[0] - x[6]) / m.tau_roll_s;
  f[7] = (u[1] - x[7]) / m.tau_pitch_s;
  f[8] = (u[2] - x[8]) / m.tau_yaw_s;
  return f;
}

Discretization::Discretization(const ModelConfig& model, double dt_s, int substeps)
    : model_(model), dt_(dt_s) {
  if (!(dt_s > 0) || substeps < 1 || !(model.tau_roll_s > 0) || !(model.tau_pitch_s > 0) ||
      !(model.tau_yaw_s > 0)) {
    std::fprintf(stderr, "mpc::Discretization: dt, substeps and tau must be positive\n");
    std::abort();
  }
  nodes_ = 2 * substeps + 1;
  const double h = dt_s / substeps;
  const double tau[3] = {model.tau_roll_s, model.tau_pitch_s, model.tau_yaw_s};
  decay_.resize(3, nodes_);
  for (int q = 0; q < nodes_; ++q)
    for (int a = 0; a < 3; ++a) decay_(a, q) = std::exp(-(q * h / 2) / tau[a]);
  for (int a = 0; a < 3; ++a) decay_end_[a] = std::exp(-dt_s / tau[a]);
  // v_end = v0 + sum_q wv[q] a_q;  p_end = p0 + dt v0 + sum_q wp[q] a_q (Simpson per
  // sub-interval for v; for p the same RK4 stages: h v_i + h^2/6 (a_start + 2 a_mid)).
  wv_.assign(nodes_, 0.0);
  wp_.assign(nodes_, 0.0);
  std::vector<double> cv(nodes_, 0.0);  // v_i - v0 in terms of the node accelerations
  for (int i = 0; i < substeps; ++i) {
    for (int q = 0; q < nodes_; ++q) wp_[q] += h * cv[q];
    wp_[2 * i] += h * h / 6;
    wp_[2 * i + 1] += 2 * h * h / 6;
    cv[2 * i] += h / 6;
    cv[2 * i + 1] += 4 * h / 6;
    cv[2 * i + 2] += h / 6;
  }
  wv_ = cv;
}

State Discretization::step(const State& x, const Input& u, Tape* tape,
                           const Eigen::Vector3d& disturbance) const {
  State out;
  Eigen::Vector3d dv = Eigen::Vector3d::Zero(), dp = Eigen::Vector3d::Zero();
  const Eigen::Vector3d a0 = x.segment<3>(6), c = u.segment<3>(0);
  if (tape) {
    tape->axis.resize(3, nodes_);
    tape->jacobian.resize(9, nodes_);
  }
  for (int q = 0; q < nodes_; ++q) {
    const Eigen::Vector3d att = c + (a0 - c).cwiseProduct(decay_.col(q));
    const Eigen::Vector3d axis =
        axis_and_jacobian(att[0], att[1], att[2], tape ? tape->jacobian.col(q).data() : nullptr);
    if (tape) tape->axis.col(q) = axis;
    Eigen::Vector3d acc = axis * u[3] + disturbance;
    acc[2] -= model_.gravity_mps2;
    dv += wv_[q] * acc;
    dp += wp_[q] * acc;
  }
  out.segment<3>(0) = x.segment<3>(0) + dt_ * x.segment<3>(3) + dp;
  out.segment<3>(3) = x.segment<3>(3) + dv;
  out.segment<3>(6) = c + (a0 - c).cwiseProduct(decay_end_);
  return out;
}

void Discretization::backward(const State& x, const Input& u, const Tape& tape, const State& lambda,
                              State* dx, Input* du) const {
  const Eigen::Vector3d lp = lambda.segment<3>(0), lv = lambda.segment<3>(3),
                        la = lambda.segment<3>(6);
  Eigen::Vector3d g_a0 = la.cwiseProduct(decay_end_);
  Eigen::Vector3d g_c = la - g_a0;
  double g_thrust = 0;
  for (int q = 0; q < nodes_; ++q) {
    const Eigen::Vector3d g_acc = wp_[q] * lp + wv_[q] * lv;
    g_thrust += tape.axis.col(q).dot(g_acc);
    const Eigen::Map<const Eigen::Matrix3d> jac(tape.jacobian.col(q).data());
    const Eigen::Vector3d g_att = u[3] * jac.transpose() * g_acc;
    const Eigen::Vector3d part = g_att.cwiseProduct(decay_.col(q));
    g_a0 += part;
    g_c += g_att - part;
  }
  dx->segment<3>(0) = lp;
  dx->segment<3>(3) = lv + dt_ * lp;
  dx->segment<3>(6) = g_a0;
  du->segment<3>(0) = g_c;
  (*du)[3] = g_thrust;
}

}  // namespace crazysim::rt::mpc
