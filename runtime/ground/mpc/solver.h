// One drone's MPC problem (the paper's eq. (2)) and its solver: single shooting over the
// inputs of the horizon, exact gradients by the adjoint of the discrete model, NLopt with
// the input bounds as box constraints and the state bounds as quadratic soft penalties,
// warm-started from the previous plan shifted in time, and a fixed evaluation budget
// (never a wall-time limit, so results are deterministic).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "runtime/ground/mpc/model.h"
#include "runtime/ground/trajectory.h"

namespace crazysim::rt::mpc {

constexpr double kDeg = 0.017453292519943295;  // rad per degree

enum class Algorithm { Lbfgs, Slsqp, Mma, TnewtonPrecondRestart };

// Read-only configuration of one MPC. Defaults: the paper and the authors' code.
struct MpcConfig {
  double horizon_s = 3.0;  // prediction horizon T
  int steps = 20;          // N shooting intervals of T / N
  int substeps = 2;        // quadrature sub-intervals per step
  ModelConfig model;
  double mass_kg = 0.028;  // the ground station's value of the drone's mass
  // Least-squares weights on [p, v, attitude] (stage and terminal) and on the inputs.
  std::array<double, kNx> state_weight{20, 20, 20, 2, 2, 2, 1, 1, 1};
  std::array<double, kNx> terminal_weight{20, 20, 20, 2, 2, 2, 1, 1, 1};
  std::array<double, kNu> input_weight{1, 1, 1, 1};
  // Input bounds (box constraints).
  double max_tilt_rad = 15 * kDeg;        // |roll_c|, |pitch_c|
  double max_yaw_offset_rad = 10 * kDeg;  // |yaw_c - yaw_ref|
  double max_thrust_n = 0.4776;           // 0 <= m u_T <= this
  // State bounds (soft): positions in a box, each velocity component bounded.
  Eigen::Vector3d position_min_m{-10, -10, 0};
  Eigen::Vector3d position_max_m{10, 10, 4};
  double max_speed_mps = 2;
  double state_penalty = 1000;  // weight of the squared violation
  // Solver.
  Algorithm algorithm = Algorithm::Lbfgs;
  int max_evals = 40;      // objective+gradient evaluations per solve
  double ftol_rel = 1e-9;  // relative cost change that stops early (deterministic)
  // Attitude and thrust references from the reference acceleration (differential
  // flatness) rather than level attitude and hover thrust.
  bool feedforward = true;

  double dt_s() const { return horizon_s / steps; }
};

// The reference over the horizon: states at nodes 0..N (node 0 unused), inputs at 0..N-1,
// and the constant disturbance acceleration the model predicts with over this horizon.
struct MpcReference {
  std::vector<State> states;
  std::vector<Input> inputs;
  Eigen::Vector3d disturbance_mps2 = Eigen::Vector3d::Zero();
};

// Reference state and input for one trajectory point. With `feedforward`, the attitude and
// thrust that produce the reference acceleration at the reference yaw, given that the
// disturbance `d` (m/s^2, world) adds to the thrust's; else level + the thrust that hovers
// against gravity and d.
void reference_point(const TrajectoryPoint& p, const MpcConfig& config, State* x, Input* u,
                     const Eigen::Vector3d& d = Eigen::Vector3d::Zero());

// The reference for a horizon starting `t_s` seconds into `traj`, under the disturbance d.
MpcReference make_reference(const Trajectory& traj, double t_s, const MpcConfig& config,
                            const Eigen::Vector3d& d = Eigen::Vector3d::Zero());

// What one solve returns.
struct MpcSolution {
  std::vector<Input> inputs;     // u_0..u_{N-1}
  std::vector<State> predicted;  // x_0..x_N under those inputs
  double cost = 0;
  int evals = 0;
  int status = 0;   // NLopt's result code (negative: it stopped on an error)
  bool ok = false;  // finite cost and inputs
};

class MpcSolver {
 public:
  explicit MpcSolver(const MpcConfig& config);
  ~MpcSolver();
  MpcSolver(const MpcSolver&) = delete;
  MpcSolver& operator=(const MpcSolver&) = delete;

  // Solves from x0. The warm start is the previous plan advanced by `elapsed_s` (the time
  // since the previous solve; one step when it equals dt); the first solve starts from the
  // reference inputs.
  const MpcSolution& solve(const State& x0, const MpcReference& ref, double elapsed_s);

  // The result of the latest solve.
  const MpcSolution& solve_result() const { return solution_; }

  // Forgets the previous plan.
  void reset() { have_plan_ = false; }

  // The cost of inputs z (kNu * N values, step-major) and its gradient (if non-null).
  double cost(const State& x0, const MpcReference& ref, const double* z, double* grad);

  // Box bounds on z.
  const std::vector<double>& lower_bounds() const { return lb_; }
  const std::vector<double>& upper_bounds() const { return ub_; }
  void set_bounds_for(const MpcReference& ref);

  const MpcConfig& config() const { return config_; }
  const Discretization& discretization() const { return disc_; }

 private:
  struct Nlopt;
  MpcConfig config_;
  Discretization disc_;
  std::unique_ptr<Nlopt> nlopt_;
  std::vector<double> z_, lb_, ub_, best_z_;
  double best_f_ = 0;
  int evals_ = 0;
  std::vector<State> xs_;
  std::vector<Discretization::Tape> tapes_;
  const State* x0_ = nullptr;
  const MpcReference* ref_ = nullptr;
  bool have_plan_ = false;
  MpcSolution solution_;

  friend double nlopt_objective(unsigned n, const double* z, double* grad, void* data);
};

}  // namespace crazysim::rt::mpc
