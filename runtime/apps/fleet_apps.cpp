#include "runtime/apps/fleet_apps.h"

#include <map>

#include "firmware/crazyflie.h"

namespace crazysim::rt::apps {

namespace {

dsl::Diagnostic at_app_line(const dsl::AppSpec& app, std::string message, std::string help) {
  dsl::Diagnostic d;
  d.file = app.file;
  d.where = app.where;
  d.message = std::move(message);
  d.help = std::move(help);
  return d;
}

}  // namespace

FleetApps::FleetApps(const dsl::Scenario& s,
                     const std::vector<std::unique_ptr<fw::Drone>>& firmware,
                     std::vector<dsl::Diagnostic>* diagnostics) {
  apps_.resize(s.drones.size());
  specs_.resize(s.drones.size());
  std::map<std::string, BuildResult> builds;  // by folder: each built once
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const auto& spec = s.drones[i].app;
    if (!spec) continue;
    // Apps run inside crazysim's re-implementation; a drone on a checkout says why not
    // (runtime/sim/checkout_boot.cpp).
    auto* cf = dynamic_cast<fw::Crazyflie*>(firmware[i].get());
    if (cf == nullptr || s.drones[i].firmware) continue;
    specs_[i] = *spec;
    auto it = builds.find(spec->path);
    const bool first = it == builds.end();
    if (first) it = builds.emplace(spec->path, build_app(spec->path)).first;
    const BuildResult& b = it->second;
    if (!b.ok) {
      if (!first) continue;  // reported once, at the first drone's line
      std::string help;
      for (std::size_t e = 1; e < b.errors.size() && e < 4; ++e) help += b.errors[e] + "\n  ";
      help += "`crazysim app build " + spec->path + "` shows the compiler's whole output";
      diagnostics->push_back(at_app_line(
          *spec, "the app `" + spec->written + "` does not build: " + b.errors.front(), help));
      continue;
    }
    std::vector<std::string> errors;
    apps_[i] = DroneApp::load(b, spec->written, *cf, s.drones[i].name, &errors);
    if (!apps_[i]) {
      if (errors.empty()) errors.push_back("it cannot be loaded");
      diagnostics->push_back(
          at_app_line(*spec, "the app `" + spec->written + "`: " + errors.front(), "docs/apps.md"));
      continue;
    }
    ++count_;
  }
}

std::vector<FleetApps::Stop> FleetApps::check(bool contain_faults) {
  std::vector<Stop> stops;
  stop_reported_.resize(apps_.size(), false);
  for (std::size_t i = 0; i < apps_.size(); ++i) {
    if (!apps_[i]) continue;
    if (apps_[i]->failed() && !contain_faults) throw AppFault(apps_[i]->error(), specs_[i]);
    if (apps_[i]->failed()) {
      if (!stop_reported_[i]) {
        stop_reported_[i] = true;
        stops.push_back({static_cast<int>(i), "app_fault", apps_[i]->error(), true, specs_[i]});
      }
      continue;
    }
    if (apps_[i]->stopped() && !stop_reported_[i]) {
      stop_reported_[i] = true;
      stops.push_back(
          {static_cast<int>(i), apps_[i]->stop_kind(), apps_[i]->stop_detail(), false, {}});
    }
  }
  return stops;
}

}  // namespace crazysim::rt::apps
