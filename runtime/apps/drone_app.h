// One drone's copy of an app: the shared object loaded privately for this drone (its C
// globals are its own), its PARAM/LOG groups in the drone's TOC, its out-of-tree
// controller in the controller table, its appMain as a task on simulated time. Every call
// into it runs with the drone's SDK context and under the fault guard; a fault or a misuse
// leaves the app stopped with error() saying what, where and when.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "firmware/registry.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stabilizer_types.h"
#include "runtime/apps/app_build.h"
#include "runtime/apps/app_guard.h"
#include "runtime/apps/app_tasks.h"
#include "runtime/apps/by_function_log.h"

namespace crazysim::fw {
class Crazyflie;
}

namespace crazysim::rt::apps {

class DroneApp {
 public:
  // Loads a private copy of the built app into `cf` (named `drone`), registers its params
  // and logs, installs its controller (CONFIG_CONTROLLER_OOT) and creates the appMain task
  // (CONFIG_APP_ENABLE). `label` names the app in messages (the path as the scenario wrote
  // it). Returns null with `errors` filled when it cannot be loaded.
  static std::unique_ptr<DroneApp> load(const BuildResult& build, const std::string& label,
                                        fw::Crazyflie& cf, const std::string& drone,
                                        std::vector<std::string>* errors);
  ~DroneApp();
  DroneApp(const DroneApp&) = delete;
  DroneApp& operator=(const DroneApp&) = delete;

  // The tasks' turn, after the drone's stabilizer tick.
  void run_tasks();

  // The app faulted or misused the SDK: the run must end with error().
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  // The app ended itself (exit, _exit, _Exit, quick_exit, abort) or an allocation of its
  // failed: no longer a fault of the run but a flight event of the drone, whose motors must
  // stop for good. stop_kind(): "app_exit" or "app_malloc_failed"; stop_detail() names the
  // drone, the app, the call, where and when. The app is not called again.
  bool stopped() const { return !stop_detail_.empty(); }
  const std::string& stop_kind() const { return stop_kind_; }
  const std::string& stop_detail() const { return stop_detail_; }

  bool has_controller() const { return controller_ != nullptr; }
  bool has_estimator() const { return estimator_ != nullptr; }
  bool has_app_main() const { return app_main_ != nullptr; }
  const TaskScheduler& tasks() const { return tasks_; }

 private:
  using ControllerFn = void (*)(fw::control_t*, const fw::setpoint_t*, const fw::sensorData_t*,
                                const fw::state_t*, std::uint32_t);
  using EstimatorFn = void (*)(fw::state_t*, std::uint32_t);
  struct ParamCallback {
    DroneApp* app;
    void (*fn)(void);
  };
  void refresh_by_function_logs();

  DroneApp(fw::Crazyflie& cf, std::string drone, std::string label, std::string so_path);
  bool open(std::vector<std::string>* errors);
  void register_tables(std::vector<std::string>* errors);

  // Runs `fn` as app code named `entry`; false (and error_ set) when it faulted.
  template <class Fn>
  bool call(const char* entry, Fn&& fn);
  void fail(const char* entry, const Fault& f);
  void check_misuse(const char* entry);

  static void oot_init(void* self);
  static bool oot_test(void* self);
  static void oot_update(void* self, fw::control_t* control, const fw::setpoint_t* setpoint,
                         const fw::sensorData_t* sensors, const fw::state_t* state,
                         std::uint32_t tick);
  static void est_init(void* self);
  static bool est_test(void* self);
  static void est_update(void* self, fw::state_t* state, std::uint32_t tick);
  static void on_param_write(void* callback);

  fw::Crazyflie& cf_;
  std::string drone_, label_, so_path_;
  void* handle_ = nullptr;
  fw::sdk::AppContext context_;
  TaskScheduler tasks_;
  void (*app_main_)(void) = nullptr;
  void (*controller_init_)(void) = nullptr;
  bool (*controller_test_)(void) = nullptr;
  ControllerFn controller_ = nullptr;
  void (*estimator_init_)(void) = nullptr;
  bool (*estimator_test_)(void) = nullptr;
  EstimatorFn estimator_ = nullptr;
  std::vector<std::unique_ptr<ParamCallback>> callbacks_;
  std::deque<ByFunctionLog> by_function_;  // stable addresses: the TOC points into them
  std::string error_;
  std::string stop_kind_, stop_detail_;
};

}  // namespace crazysim::rt::apps
