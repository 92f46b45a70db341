#include "runtime/cli/mpc_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace crazysim::rt::mpc {
namespace {

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - 1);
  return v[i];
}

}  // namespace

ModelLoopResult fly_on_model(const MpcConfig& config, const Trajectory& traj, const State& x0,
                             double seconds, double rate_hz) {
  ModelLoopResult out;
  MpcSolver solver(config);
  const double period = 1.0 / rate_hz;
  const int n = static_cast<int>(std::lround(seconds * rate_hz));
  State x = x0;
  double sum2 = 0;
  int counted = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i * period;
    const MpcReference ref = make_reference(traj, t, config);
    const double cpu0 = thread_cpu_us();
    const auto start = std::chrono::steady_clock::now();
    const MpcSolution& sol = solver.solve(x, ref, period);
    const auto stop = std::chrono::steady_clock::now();
    out.solve_cpu_us.push_back(thread_cpu_us() - cpu0);
    out.solve_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    out.evals.push_back(sol.evals);
    if (!sol.ok) ++out.failed_solves;
    x = integrate_rk4(config.model, x, sol.inputs[0], period, 10);
    const double e = (x.segment<3>(0) - traj.at(t + period).position_m).norm();
    out.error_m.push_back(e);
    if (i >= n / 2) {
      sum2 += e * e;
      ++counted;
      out.max_error_m = std::max(out.max_error_m, e);
    }
  }
  out.final_error_m = out.error_m.empty() ? 0 : out.error_m.back();
  out.rms_error_m = counted ? std::sqrt(sum2 / counted) : 0;
  return out;
}

MpcBenchResult bench_mpc(int steps, double horizon_s, double seconds) {
  MpcConfig config;
  config.steps = steps;
  config.horizon_s = horizon_s;
  dsl::TrajectorySpec spec;
  spec.kind = dsl::TrajectorySpec::Kind::Lemniscate;
  spec.radius_m = 1;
  spec.omega_rps = 0.75;
  spec.ramp_per_s = 0.1;
  spec.offset_m = {0, 0, 1};
  const Trajectory traj(spec);
  State x0 = State::Zero();
  x0[2] = 1;
  const ModelLoopResult loop = fly_on_model(config, traj, x0, seconds, 100);
  MpcBenchResult r;
  r.steps = steps;
  r.horizon_s = horizon_s;
  r.solves = static_cast<int>(loop.solve_us.size());
  r.median_us = percentile(loop.solve_us, 0.5);
  r.p99_us = percentile(loop.solve_us, 0.99);
  r.max_us = percentile(loop.solve_us, 1.0);
  r.cpu_median_us = percentile(loop.solve_cpu_us, 0.5);
  r.cpu_p99_us = percentile(loop.solve_cpu_us, 0.99);
  double e = 0;
  for (int v : loop.evals) e += v;
  r.mean_evals = loop.evals.empty() ? 0 : e / loop.evals.size();
  r.rms_error_m = loop.rms_error_m;
  return r;
}

std::string format_bench(const MpcBenchResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "mpc horizon %.2f s, %d steps: %d solves; wall median %.0f us, p99 %.0f us, max "
                "%.0f us; cpu median %.0f us, p99 %.0f us; %.1f evals/solve; rms tracking error "
                "%.4f m (on its own model)",
                r.horizon_s, r.steps, r.solves, r.median_us, r.p99_us, r.max_us, r.cpu_median_us,
                r.cpu_p99_us, r.mean_evals, r.rms_error_m);
  return buf;
}

}  // namespace crazysim::rt::mpc
