#include "runtime/serve/serve_session.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "dsl/frontend.h"
#include "runtime/radio/radio.h"
#include "runtime/report/json_report.h"
#include "runtime/report/junit_report.h"
#include "runtime/report/suite_outcome.h"
#include "runtime/report/terminal_text.h"
#include "runtime/serve/external_clients.h"
#include "runtime/serve/pace_report.h"
#include "runtime/serve/realtime_pacer.h"
#include "runtime/serve/udp_bridge.h"
#include "runtime/sim/simulation.h"

namespace crazysim::rt {

namespace {

// Ctrl-C and SIGTERM are blocked (in this thread and so in every thread it starts) and
// polled with sigtimedwait: no handler, no global flag.
class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  ~StopSignals() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  bool pending() {
    const timespec zero{0, 0};
    return sigtimedwait(&set_, nullptr, &zero) > 0;
  }

 private:
  sigset_t set_, old_;
};

void print_counters(const dsl::Scenario& s, const RunResult& result, const UdpBridge& bridge,
                    const ExternalCounters& ext) {
  for (int k = 0; k < bridge.drones(); ++k) {
    const BridgeCounters& c = bridge.counters(k);
    std::printf("  %s: %llu malformed, %llu datagrams in, %llu out", s.drones[k].name.c_str(),
                static_cast<unsigned long long>(c.malformed),
                static_cast<unsigned long long>(c.received),
                static_cast<unsigned long long>(c.sent));
    if (k < static_cast<int>(result.radio.size())) {
      for (const auto& [name, l] :
           {std::pair<const char*, const LinkStats&>{"uplink", result.radio[k].uplink},
            {"downlink", result.radio[k].downlink}})
        std::printf(
            "; radio %s %llu sent, %llu delivered, %llu retried, %llu lost", name,
            static_cast<unsigned long long>(l.sent), static_cast<unsigned long long>(l.delivered),
            static_cast<unsigned long long>(l.retried), static_cast<unsigned long long>(l.lost));
    }
    std::printf("\n");
  }
  std::printf(
      "  external: %llu packets into the radio (%llu lost), %llu scan polls answered, "
      "%llu packets out\n",
      static_cast<unsigned long long>(ext.uplink), static_cast<unsigned long long>(ext.uplink_lost),
      static_cast<unsigned long long>(ext.polls), static_cast<unsigned long long>(ext.downlink));
}

}  // namespace

int serve(const ServeOptions& options) {
  const dsl::LoadResult loaded = dsl::load_scenario_file(options.file);
  for (const auto& d : loaded.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
  if (!loaded.ok() || loaded.variants.empty()) return 2;
  const dsl::Scenario& scenario = loaded.variants.front();
  if (loaded.variants.size() > 1)
    std::fprintf(stderr, "crazysim serve: %s has %zu variants; serving the first (%s)\n",
                 options.file.c_str(), loaded.variants.size(), scenario.variant.c_str());
  const int drones = static_cast<int>(scenario.drones.size());
  if (drones == 0) {
    std::fprintf(stderr, "crazysim serve: %s has no drones to serve\n", options.file.c_str());
    return 2;
  }

  // Block the signals before any thread starts, so that every thread inherits the mask.
  StopSignals signals;
  std::unique_ptr<UdpBridge> bridge;
  try {
    bridge = std::make_unique<UdpBridge>(options.bind, options.base_port, drones);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "crazysim serve: %s\n", e.what());
    return 2;
  }
  ExternalClients external(*bridge);

  std::printf("crazysim serve: %s, %d drone%s, speed %gx, %s, until %g s or Ctrl-C\n",
              options.file.c_str(), drones, drones == 1 ? "" : "s", options.speed,
              options.timeline ? "playing the timeline" : "timeline not played",
              dsl::time_to_seconds(scenario.duration));
  for (int k = 0; k < drones; ++k)
    std::printf("%s  %s\n", scenario.drones[k].name.c_str(), bridge->uri(k).c_str());
  std::fflush(stdout);

  RealtimePacer pacer(options.speed);
  // The status line only on a terminal: a script reading stdout gets the lines above.
  PaceReport pace(isatty(fileno(stdout)) ? stdout : nullptr, stderr, pacer.speed());
  bool interrupted = false;
  RunOptions run;
  run.threads = options.threads;
  run.play_timeline = options.timeline;
  run.contain_app_faults = true;  // one drone's app does not take the others down
  run.record_traces = false;      // no report to plot: memory stays flat however long it serves
  run.before_tick = [&](dsl::SimTime now, Radio& radio) { external.inject(now, radio); };
  run.on_downlink = [&](dsl::SimTime, int drone, const fw::CrtpPacket& p) {
    external.deliver(drone, p);
  };
  std::int64_t ticks = 0;
  run.after_tick = [&](dsl::SimTime now) {
    if (ticks == 0) {
      // Set up (apps built, firmware loaded) and flying: clients can start now.
      std::printf("crazysim serve: ready (base port %d)\n", bridge->port(0));
      std::fflush(stdout);
    }
    // Checking the signal every 10 ms of simulated time is plenty.
    if (++ticks % 10 == 0 && signals.pending()) {
      interrupted = true;
      return false;
    }
    pacer.wait_until(now);
    pace.tick(now, pacer.observe(now), *bridge);
    return true;
  };
  const RunResult result = run_scenario(scenario, run);
  pace.finish();

  std::printf("\n");
  if (interrupted)
    std::printf(
        "crazysim serve: stopped by Ctrl-C at %.3f s; expectations judged over the "
        "time flown\n",
        result.sim_time_s);
  report::TerminalStyle style;
  style.verbose = true;
  std::printf("%s\n", report::run_line(result, style).c_str());
  std::fputs(report::detail_lines(result, style).c_str(), stdout);
  print_counters(scenario, result, *bridge, external.counters());
  // The factor over the whole run hides a lag it caught up with: the largest lag is said.
  std::printf(
      "  real-time factor %.2f (asked %g); at most %.3f s behind the wall clock (at %.3f s "
      "simulated)%s\n",
      result.timing.rtf, options.speed, pacer.max_lag_s(), pacer.max_lag_at_s(),
      pacer.max_lag_s() > PaceReport::kWarnLagS ? ": it did not keep the pace" : "");
  std::fflush(stdout);
  for (const auto& d : result.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
  // The verdicts as check's reports give them, one run: what a grader reads.
  bool written = true;
  for (const auto& [path, text] :
       {std::pair<const std::string&, std::string>{
            options.json_path, options.json_path.empty() ? "" : report::json_report({result})},
        {options.junit_path, options.junit_path.empty() ? "" : report::junit_report({result})}}) {
    std::string error;
    if (path.empty() || report::write_text_file(path, text, &error)) continue;
    std::fprintf(stderr, "crazysim serve: %s\n", error.c_str());
    written = false;
  }
  if (!written) return 2;
  // Errors found before flying are the scenario's (exit 2), as check reports them.
  if (result.verdict == Verdict::Error && !result.diagnostics.empty() && result.sim_time_s == 0)
    return 2;
  switch (result.verdict) {
    case Verdict::Pass:
    case Verdict::XFail:
    case Verdict::Empty:  // serving a scenario without expectations is what serve is for
      return 0;
    case Verdict::Fail:
      return 1;
    case Verdict::Error:
      return 3;
  }
  return 3;
}

}  // namespace crazysim::rt
