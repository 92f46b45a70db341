// The apps of a scenario's drones: each distinct app folder built once (a compile error is
// a diagnostic at the drone's `app` line, quoting the compiler), a private copy loaded into
// every drone that names it, its tasks run after the drone's tick, and its faults turned
// into AppFault once the tick's parallel stage is over (in drone order, so the same drone is
// named whatever the thread count).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "runtime/apps/drone_app.h"

namespace crazysim::fw {
class Crazyflie;
class Drone;
}  // namespace crazysim::fw

namespace crazysim::rt::apps {

// A run stopped by a fault in app code: what() names the drone, the app, the signal or
// runaway, the function and source line; `app` is the drone's `app` line.
struct AppFault : std::runtime_error {
  AppFault(const std::string& what, dsl::AppSpec app)
      : std::runtime_error(what), app(std::move(app)) {}
  dsl::AppSpec app;
};

class FleetApps {
 public:
  FleetApps() = default;
  // Builds and loads every drone's app; problems go to `diagnostics` (errors: not ready).
  FleetApps(const dsl::Scenario& s, const std::vector<std::unique_ptr<fw::Drone>>& firmware,
            std::vector<dsl::Diagnostic>* diagnostics);

  bool empty() const { return count_ == 0; }
  // Drone i names an app that did not build or load (its error is already reported).
  bool failed_to_load(int i) const {
    return i < static_cast<int>(specs_.size()) && !specs_[i].path.empty() && !apps_[i];
  }
  // Drone `i`'s tasks (call from the thread that ticks it, after its tick).
  void run_tasks(int i) {
    if (i < static_cast<int>(apps_.size()) && apps_[i]) apps_[i]->run_tasks();
  }
  // Throws AppFault for the first drone (in order) whose app failed. Returns the drones
  // whose app stopped itself since the last check (exit, a failed allocation), in order:
  // each is a flight event of that drone, not an end of the run. With `contain_faults`
  // (serve) a failed app does not throw either: it is a Stop with `fault` set, kind
  // "app_fault", the AppFault's text as detail, once.
  struct Stop {
    int drone = 0;
    std::string kind, detail;
    bool fault = false;
    dsl::AppSpec app;  // the drone's `app` line (set with `fault`)
  };
  std::vector<Stop> check(bool contain_faults = false);

  DroneApp* app(int i) { return i < static_cast<int>(apps_.size()) ? apps_[i].get() : nullptr; }

 private:
  std::vector<std::unique_ptr<DroneApp>> apps_;  // per drone; null without an app
  std::vector<dsl::AppSpec> specs_;
  std::vector<bool> stop_reported_;  // per drone
  int count_ = 0;
};

}  // namespace crazysim::rt::apps
