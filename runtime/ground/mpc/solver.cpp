#include "runtime/ground/mpc/solver.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>

namespace crazysim::rt::mpc {

void reference_point(const TrajectoryPoint& p, const MpcConfig& config, State* x, Input* u,
                     const Eigen::Vector3d& d) {
  const double g = config.model.gravity_mps2, yaw = p.yaw_rad;
  double roll = 0, pitch = 0, thrust = std::max(0.0, g - d.z());
  if (config.feedforward) {
    // The thrust vector that produces the reference acceleration, in the yaw frame:
    // u_T (cos r sin p, -sin r, cos r cos p) = Rz(-yaw) (a + g e_z - d).
    const Eigen::Vector3d t = p.acceleration_mps2 + Eigen::Vector3d(0, 0, g) - d;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double bx = c * t.x() + s * t.y(), by = -s * t.x() + c * t.y(), bz = t.z();
    thrust = t.norm();
    if (bz > 0.1 * g) {
      pitch = std::clamp(std::atan2(bx, bz), -config.max_tilt_rad, config.max_tilt_rad);
      roll = std::clamp(std::atan2(-by, std::hypot(bx, bz)), -config.max_tilt_rad,
                        config.max_tilt_rad);
    }
    thrust = std::clamp(thrust, 0.0, config.max_thrust_n / config.mass_kg);
  }
  x->segment<3>(0) = p.position_m;
  x->segment<3>(3) = p.velocity_mps;
  (*x)[6] = roll;
  (*x)[7] = pitch;
  (*x)[8] = yaw;
  *u << roll, pitch, yaw, thrust;
}

MpcReference make_reference(const Trajectory& traj, double t_s, const MpcConfig& config,
                            const Eigen::Vector3d& d) {
  MpcReference ref;
  ref.disturbance_mps2 = d;
  const int n = config.steps;
  const double dt = config.dt_s();
  ref.states.resize(n + 1);
  ref.inputs.resize(n);
  for (int k = 0; k <= n; ++k) {
    Input u;
    reference_point(traj.at(t_s + k * dt), config, &ref.states[k], &u, d);
    if (k < n) ref.inputs[k] = u;
  }
  return ref;
}

struct MpcSolver::Nlopt {
  nlopt_opt opt = nullptr;
  ~Nlopt() {
    if (opt) nlopt_destroy(opt);
  }
};

double nlopt_objective(unsigned n, const double* z, double* grad, void* data) {
  auto* s = static_cast<MpcSolver*>(data);
  const double f = s->cost(*s->x0_, *s->ref_, z, grad);
  ++s->evals_;
  if (std::isfinite(f) && (s->evals_ == 1 || f < s->best_f_)) {
    s->best_f_ = f;
    std::copy(z, z + n, s->best_z_.begin());
  }
  return f;
}

namespace {
nlopt_algorithm to_nlopt(Algorithm a) {
  switch (a) {
    case Algorithm::Slsqp:
      return NLOPT_LD_SLSQP;
    case Algorithm::Mma:
      return NLOPT_LD_MMA;
    case Algorithm::TnewtonPrecondRestart:
      return NLOPT_LD_TNEWTON_PRECOND_RESTART;
    case Algorithm::Lbfgs:
    default:
      return NLOPT_LD_LBFGS;
  }
}
}  // namespace

MpcSolver::MpcSolver(const MpcConfig& config)
    : config_(config),
      disc_(config.model, config.dt_s(), config.substeps),
      nlopt_(std::make_unique<Nlopt>()) {
  const int n = kNu * config.steps;
  z_.assign(n, 0.0);
  best_z_.assign(n, 0.0);
  lb_.assign(n, 0.0);
  ub_.assign(n, 0.0);
  xs_.resize(config.steps + 1);
  tapes_.resize(config.steps);
  nlopt_->opt = nlopt_create(to_nlopt(config.algorithm), n);
  nlopt_set_min_objective(nlopt_->opt, nlopt_objective, this);
  nlopt_set_maxeval(nlopt_->opt, std::max(1, config.max_evals));
  if (config.ftol_rel > 0) nlopt_set_ftol_rel(nlopt_->opt, config.ftol_rel);
}

MpcSolver::~MpcSolver() = default;

void MpcSolver::set_bounds_for(const MpcReference& ref) {
  const double tmax = config_.max_thrust_n / config_.mass_kg;
  for (int k = 0; k < config_.steps; ++k) {
    const double yaw = ref.inputs[k][2];
    double* lo = &lb_[kNu * k];
    double* hi = &ub_[kNu * k];
    lo[0] = lo[1] = -config_.max_tilt_rad;
    hi[0] = hi[1] = config_.max_tilt_rad;
    lo[2] = yaw - config_.max_yaw_offset_rad;
    hi[2] = yaw + config_.max_yaw_offset_rad;
    lo[3] = 0;
    hi[3] = tmax;
  }
}

double MpcSolver::cost(const State& x0, const MpcReference& ref, const double* z, double* grad) {
  const int n = config_.steps;
  const auto& W = config_.state_weight;
  const auto& WN = config_.terminal_weight;
  const auto& R = config_.input_weight;
  const double rho = config_.state_penalty, vmax = config_.max_speed_mps;
  double J = 0;
  xs_[0] = x0;
  for (int k = 0; k < n; ++k) {
    const Input u = Eigen::Map<const Input>(z + kNu * k);
    xs_[k + 1] = disc_.step(xs_[k], u, grad ? &tapes_[k] : nullptr, ref.disturbance_mps2);
    const Input du = u - ref.inputs[k];
    for (int i = 0; i < kNu; ++i) J += 0.5 * R[i] * du[i] * du[i];
  }
  // Stage (k = 1..N-1) and terminal (k = N) costs, plus the soft state bounds; lambda
  // accumulates dJ/dx_k backwards.
  auto state_terms = [&](int k, State* g) {
    const auto& w = k == n ? WN : W;
    const State e = xs_[k] - ref.states[k];
    double c = 0;
    for (int i = 0; i < kNx; ++i) {
      c += 0.5 * w[i] * e[i] * e[i];
      (*g)[i] = w[i] * e[i];
    }
    for (int i = 0; i < 3; ++i) {
      const double p = xs_[k][i];
      const double over = std::max(0.0, p - config_.position_max_m[i]) -
                          std::max(0.0, config_.position_min_m[i] - p);
      const double v = xs_[k][3 + i];
      const double vover = std::max(0.0, v - vmax) - std::max(0.0, -vmax - v);
      c += 0.5 * rho * (over * over + vover * vover);
      (*g)[i] += rho * over;
      (*g)[3 + i] += rho * vover;
    }
    return c;
  };
  State lambda, g;
  J += state_terms(n, &lambda);
  for (int k = n - 1; k >= 0; --k) {
    if (grad) {
      const Input u = Eigen::Map<const Input>(z + kNu * k);
      State dx;
      Input du;
      disc_.backward(xs_[k], u, tapes_[k], lambda, &dx, &du);
      const Input dref = u - ref.inputs[k];
      for (int i = 0; i < kNu; ++i) grad[kNu * k + i] = du[i] + R[i] * dref[i];
      lambda = dx;
    }
    if (k >= 1) {
      J += state_terms(k, &g);
      if (grad) lambda += g;
    }
  }
  return J;
}

const MpcSolution& MpcSolver::solve(const State& x0, const MpcReference& ref, double elapsed_s) {
  const int n = config_.steps;
  const double dt = config_.dt_s();
  set_bounds_for(ref);
  if (have_plan_) {
    // The previous plan is piecewise constant on [k dt, (k+1) dt); advancing it by the
    // elapsed time samples it at k dt + elapsed (the last input is held).
    const std::vector<double> prev = z_;
    for (int k = 0; k < n; ++k) {
      const int j = std::min(n - 1, static_cast<int>(std::floor((k * dt + elapsed_s) / dt + 1e-9)));
      for (int i = 0; i < kNu; ++i) z_[kNu * k + i] = prev[kNu * j + i];
    }
  } else {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < kNu; ++i) z_[kNu * k + i] = ref.inputs[k][i];
  }
  for (int i = 0; i < kNu * n; ++i) z_[i] = std::clamp(z_[i], lb_[i], ub_[i]);

  nlopt_set_lower_bounds(nlopt_->opt, lb_.data());
  nlopt_set_upper_bounds(nlopt_->opt, ub_.data());
  x0_ = &x0;
  ref_ = &ref;
  evals_ = 0;
  double f = 0;
  const nlopt_result r = nlopt_optimize(nlopt_->opt, z_.data(), &f);
  x0_ = nullptr;
  ref_ = nullptr;

  solution_.status = static_cast<int>(r);
  solution_.evals = evals_;
  // Keep the best point evaluated, whatever NLopt's result code says.
  if (evals_ > 0) z_ = best_z_;
  bool finite = std::all_of(z_.begin(), z_.end(), [](double v) { return std::isfinite(v); });
  if (!finite) {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < kNu; ++i) z_[kNu * k + i] = ref.inputs[k][i];
  }
  solution_.cost = cost(x0, ref, z_.data(), nullptr);
  solution_.ok = finite && std::isfinite(solution_.cost);
  solution_.inputs.resize(n);
  for (int k = 0; k < n; ++k) solution_.inputs[k] = Eigen::Map<const Input>(&z_[kNu * k]);
  solution_.predicted = xs_;
  have_plan_ = solution_.ok;
  return solution_;
}

}  // namespace crazysim::rt::mpc
