// The reduced model of the paper's eq. (1) that the ground-station MPC predicts with:
// states p, v (world, SI) and roll, pitch, yaw (rad, ZYX: positive pitch tilts the thrust
// towards +x); inputs commanded roll, pitch, yaw (rad) and mass-normalized collective
// thrust u_T (m/s^2). The attitude follows its command as a first-order lag of time
// constant tau (the onboard attitude loop); the thrust acts along the body z axis.
//
// Discretization: the input is held over each step of dt. The attitude is integrated
// exactly (an exponential), which makes the translational part a quadrature of a known
// acceleration a(s) = R(att(s)) [0, 0, u_T] - g: Simpson's rule on `substeps` sub-intervals
// (the same as RK4 here, since v' does not depend on p or v). Gradients are exact for this
// discrete map: `backward` is its adjoint (chain rule, reverse order).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace crazysim::rt::mpc {

constexpr int kNx = 9;  // px py pz vx vy vz roll pitch yaw
constexpr int kNu = 4;  // roll_c pitch_c yaw_c thrust
using State = Eigen::Matrix<double, kNx, 1>;
using Input = Eigen::Matrix<double, kNu, 1>;

// The attitude time constant of this simulator's drone with the firmware's default PID gains,
// identified from roll and pitch steps commanded by legacy setpoints (firmware + motors +
// rigid body; tests/runtime/ground/mpc/tau_identification_test.cpp measures 0.15 s, close to
// 1 / kp_attitude = 1/6 s). The paper's 0.08 s is faster than that loop.
constexpr double kSimulatedAttitudeTau_s = 0.15;

// Read-only model parameters.
struct ModelConfig {
  double tau_roll_s = 0.08;  // attitude time constants (paper: 0.08 s)
  double tau_pitch_s = 0.08;
  double tau_yaw_s = 0.08;
  double gravity_mps2 = 9.81;
};

// Continuous dynamics x' = f(x, u) of eq. (1).
State dynamics(const ModelConfig& model, const State& x, const Input& u);

// x after `dt_s` seconds of constant input u: classic Runge-Kutta 4 in `substeps` equal
// steps (the plant of the model-only closed loop, and the reference the tests compare the
// discretisation against).
State integrate_rk4(const ModelConfig& model, State x, const Input& u, double dt_s, int substeps);

// Body z axis of R = Rz(yaw) Ry(pitch) Rx(roll) (the thrust direction) and its
// derivatives by roll, pitch and yaw (columns).
Eigen::Vector3d thrust_axis(double roll, double pitch, double yaw);
Eigen::Matrix3d thrust_axis_jacobian(double roll, double pitch, double yaw);

// The discrete map x_{k+1} = F(x_k, u_k) over one step of dt, and its adjoint.
class Discretization {
 public:
  Discretization(const ModelConfig& model, double dt_s, int substeps);

  // Scratch kept by `step` for `backward` (one per step of a horizon).
  struct Tape {
    Eigen::Matrix<double, 3, Eigen::Dynamic> axis;      // thrust axis at each node
    Eigen::Matrix<double, 9, Eigen::Dynamic> jacobian;  // its attitude Jacobian (col-major)
  };

  // One step. `tape` (may be null) records what backward needs. `disturbance` is a constant
  // acceleration (world, m/s^2) added to the model's: what the ground station estimated the
  // model does not explain (a thrust map that is off, drag, wind); it does not depend on x
  // or u, so `backward` is the same with or without it.
  State step(const State& x, const Input& u, Tape* tape,
             const Eigen::Vector3d& disturbance = Eigen::Vector3d::Zero()) const;

  // Given dJ/dx_{k+1} = lambda, returns dJ/dx_k (through this step only) and dJ/du_k.
  void backward(const State& x, const Input& u, const Tape& tape, const State& lambda, State* dx,
                Input* du) const;

  double dt_s() const { return dt_; }

 private:
  ModelConfig model_;
  double dt_;
  int nodes_;                                       // 2 * substeps + 1 quadrature nodes
  Eigen::Matrix<double, 3, Eigen::Dynamic> decay_;  // e^{-s/tau} per axis and node
  Eigen::Vector3d decay_end_;                       // e^{-dt/tau}
  std::vector<double> wv_, wp_;                     // quadrature weights for v and p
};

}  // namespace crazysim::rt::mpc
