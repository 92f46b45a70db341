#include "runtime/apps/drone_app.h"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "firmware/crazyflie.h"
#include "firmware/param_store.h"
#include "firmware/registry.h"
#include "firmware/stack.h"
#include "runtime/apps/private_copy.h"

// The SDK's functions, referenced so that the linker keeps every one in the executables
// that export them to apps (firmware/sdk/sdk_symbols.h, the dynamic list).
#define SDK_SYMBOL(name) extern "C" void name();
#include "firmware/sdk/sdk_symbols.h"
#undef SDK_SYMBOL

namespace crazysim::rt::apps {

// Has external linkage so that neither the compiler nor the linker drops it.
extern void* const kSdkSymbols[];
#define SDK_SYMBOL(name) reinterpret_cast<void*>(&name),
void* const kSdkSymbols[] = {
#include "firmware/sdk/sdk_symbols.h"
};
#undef SDK_SYMBOL

namespace {

// The SDK's table entries (param.h and log.h), as the app's compiler laid them out.
struct ParamEntryC {
  std::uint8_t type;
  std::uint8_t extended_type;
  char* name;
  void* address;
  void (*callback)(void);
  void* (*getter)(void);
};
struct LogEntryC {
  std::uint8_t type;
  char* name;
  void* address;
};
constexpr std::uint8_t kParamGroup = 0x80, kParamStart = 1, kParamCore = 0x20, kParamRonly = 0x40,
                       kParamPersistentExtended = 0x01;  // PARAM_PERSISTENT >> 8
// CRAZYSIM_SDK_ABI_VERSION of firmware/sdk/include/crazysim_sdk.h.
constexpr int kSdkAbiVersion = 1;
constexpr std::uint8_t kLogGroup = 0x80, kLogStart = 1, kLogByFunction = 0x40;

bool param_var_type(std::uint8_t type, fw::VarType* out) {
  const int size = type & 0x03;
  const bool is_float = (type & 0x04) != 0, is_unsigned = (type & 0x08) != 0;
  if (is_float) {
    if (size != 2) return false;
    *out = fw::VarType::Float;
    return true;
  }
  switch (size) {
    case 0:
      *out = is_unsigned ? fw::VarType::Uint8 : fw::VarType::Int8;
      return true;
    case 1:
      *out = is_unsigned ? fw::VarType::Uint16 : fw::VarType::Int16;
      return true;
    case 2:
      *out = is_unsigned ? fw::VarType::Uint32 : fw::VarType::Int32;
      return true;
    default:
      return false;  // 8-byte params: not in crazysim's TOC
  }
}

bool log_var_type(std::uint8_t code, fw::VarType* out) {
  switch (code) {
    case 1:
      *out = fw::VarType::Uint8;
      return true;
    case 2:
      *out = fw::VarType::Uint16;
      return true;
    case 3:
      *out = fw::VarType::Uint32;
      return true;
    case 4:
      *out = fw::VarType::Int8;
      return true;
    case 5:
      *out = fw::VarType::Int16;
      return true;
    case 6:
      *out = fw::VarType::Int32;
      return true;
    case 7:
      *out = fw::VarType::Float;
      return true;
    default:
      return false;
  }
}

// "function at file:line" for an address in the app, from its debug information.
std::string locate(const std::string& so_path, std::uintptr_t offset) {
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd, "addr2line -f -e '%s' 0x%llx 2>/dev/null", so_path.c_str(),
                static_cast<unsigned long long>(offset));
  FILE* p = popen(cmd, "r");
  if (p == nullptr) return "";
  char fn[512] = {}, where[512] = {};
  const bool got = std::fgets(fn, sizeof fn, p) && std::fgets(where, sizeof where, p);
  pclose(p);
  if (!got) return "";
  fn[std::strcspn(fn, "\n")] = 0;
  where[std::strcspn(where, "\n")] = 0;
  std::string s = fn[0] && std::strcmp(fn, "??") != 0 ? fn : "";
  std::string w = where;
  if (const auto d = w.find(" (discriminator"); d != std::string::npos) w.erase(d);
  if (!w.empty() && w.rfind("??", 0) != 0) s += (s.empty() ? "" : " at ") + w;
  return s;
}

}  // namespace

DroneApp::DroneApp(fw::Crazyflie& cf, std::string drone, std::string label, std::string so_path)
    : cf_(cf),
      drone_(std::move(drone)),
      label_(std::move(label)),
      so_path_(std::move(so_path)),
      tasks_(&context_) {
  context_.stack = &cf.stack();
  context_.tasks = &tasks_;
  context_.drone = drone_;
  context_.stop = &stop_app;  // the app's exit family and failed allocations (sdk_exit.cpp)
}

DroneApp::~DroneApp() {
  // The drone's firmware may outlive this object: its controller slot must not point here.
  if (controller_ != nullptr) cf_.set_out_of_tree_controller(fw::OutOfTreeController{});
  if (estimator_ != nullptr) cf_.set_out_of_tree_estimator(fw::OutOfTreeEstimator{});
  for (auto& e : const_cast<std::vector<fw::ParamEntry>&>(cf_.stack().registry.params())) {
    if (e.callback == &DroneApp::on_param_write) e.on_change(nullptr, nullptr);
  }

  if (handle_) dlclose(handle_);
}

std::unique_ptr<DroneApp> DroneApp::load(const BuildResult& build, const std::string& label,
                                         fw::Crazyflie& cf, const std::string& drone,
                                         std::vector<std::string>* errors) {
  std::unique_ptr<DroneApp> app(new DroneApp(cf, drone, label, build.shared_object));
  if (!app->open(errors)) return nullptr;
  app->register_tables(errors);
  const bool oot = build.config.enabled("CONFIG_CONTROLLER_OOT");
  if (oot && app->controller_ == nullptr) {
    errors->push_back("CONFIG_CONTROLLER_OOT=y but the app defines no controllerOutOfTree");
  }
  const bool oot_estimator = build.config.enabled("CONFIG_ESTIMATOR_OOT");
  if (oot_estimator && app->estimator_ == nullptr) {
    errors->push_back("CONFIG_ESTIMATOR_OOT=y but the app defines no estimatorOutOfTree");
  }
  if (!errors->empty()) return nullptr;
  if (oot) {
    fw::OutOfTreeController c;
    c.init = &DroneApp::oot_init;
    c.test = &DroneApp::oot_test;
    c.update = &DroneApp::oot_update;
    c.context = app.get();
    c.name = "OutOfTree";
    cf.set_out_of_tree_controller(c);
    // The default-controller choice of the firmware's Kconfig.
    cf.set_param("stabilizer.controller", fw::ControllerTypeOot);
  }
  if (oot_estimator) {
    fw::OutOfTreeEstimator e;
    e.init = &DroneApp::est_init;
    e.test = &DroneApp::est_test;
    e.update = &DroneApp::est_update;
    e.context = app.get();
    cf.set_out_of_tree_estimator(e);  // the Kconfig choice: the estimator from boot on
  }
  if (app->app_main_ != nullptr && build.config.enabled("CONFIG_APP_ENABLE")) {
    auto* main_fn = app->app_main_;
    app->tasks_.create_task([](void* fn) { reinterpret_cast<void (*)(void)>(fn)(); },
                            reinterpret_cast<void*>(main_fn), "appMain");
  }
  return app;
}

bool DroneApp::open(std::vector<std::string>* errors) {
  // A private copy (runtime/apps/private_copy.h): each drone's C globals are its own.
  std::string why;
  handle_ = dlopen_private_copy(so_path_, &why);
  if (handle_ == nullptr) {
    if (why.rfind("cannot copy ", 0) == 0) {
      errors->push_back("cannot copy the app for drone " + drone_ + ": " +
                        why.substr(why.find(": ") + 2));
      return false;
    }
    errors->push_back("cannot load the app: " + why +
                      (why.find("undefined symbol") != std::string::npos
                           ? " (not a function of crazysim's SDK: docs/apps.md lists them)"
                           : ""));
    return false;
  }
  const auto* abi = static_cast<const int*>(dlsym(handle_, "crazysim_app_abi_version"));
  if (abi == nullptr || *abi != kSdkAbiVersion) {
    errors->push_back("the app was built against another SDK version (rebuild it)");
    return false;
  }
  app_main_ = reinterpret_cast<void (*)(void)>(dlsym(handle_, "appMain"));
  controller_init_ = reinterpret_cast<void (*)(void)>(dlsym(handle_, "controllerOutOfTreeInit"));
  controller_test_ = reinterpret_cast<bool (*)(void)>(dlsym(handle_, "controllerOutOfTreeTest"));
  controller_ = reinterpret_cast<ControllerFn>(dlsym(handle_, "controllerOutOfTree"));
  estimator_init_ = reinterpret_cast<void (*)(void)>(dlsym(handle_, "estimatorOutOfTreeInit"));
  estimator_test_ = reinterpret_cast<bool (*)(void)>(dlsym(handle_, "estimatorOutOfTreeTest"));
  estimator_ = reinterpret_cast<EstimatorFn>(dlsym(handle_, "estimatorOutOfTree"));
  return true;
}

void DroneApp::register_tables(std::vector<std::string>* errors) {
  fw::Registry& r = cf_.stack().registry;
  using ParamsFn = ParamEntryC* (*)(std::size_t*);
  using LogsFn = const LogEntryC* (*)(std::size_t*);
  auto params_fn = reinterpret_cast<ParamsFn>(dlsym(handle_, "crazysim_app_params"));
  auto logs_fn = reinterpret_cast<LogsFn>(dlsym(handle_, "crazysim_app_logs"));
  std::size_t n = 0;
  const ParamEntryC* params = params_fn ? params_fn(&n) : nullptr;
  std::string group;
  for (std::size_t i = 0; params && i < n; ++i) {
    const ParamEntryC& e = params[i];
    if (e.type & kParamGroup) {
      group = (e.type & kParamStart) ? e.name : "";
      continue;
    }
    fw::VarType t;
    if (group.empty() || !param_var_type(e.type, &t)) {
      errors->push_back("param `" + group + "." + e.name + "`: type not supported");
      continue;
    }
    if (r.find_param(group + "." + e.name) >= 0) {
      errors->push_back("param `" + group + "." + e.name + "` is already defined");
      continue;
    }
    std::uint16_t flags = 0;
    if (e.type & kParamCore) flags |= fw::kParamCore;
    if (e.type & kParamRonly) flags |= fw::kParamReadOnly;
    if (e.extended_type & kParamPersistentExtended) flags |= fw::kParamPersistent;
    fw::ParamEntry& entry = r.add_param(group.c_str(), e.name, t, e.address, flags);
    if (e.callback) {
      callbacks_.push_back(std::make_unique<ParamCallback>(ParamCallback{this, e.callback}));
      entry.on_change(&DroneApp::on_param_write, callbacks_.back().get());
    }
    // A persistent param starts from the drone's storage, as paramLogicStorageInit does.
    if (flags & fw::kParamPersistent) {
      const auto& store = cf_.stack().storage;
      const auto* stored =
          store ? store->fetch(fw::ParamStore::key_for(group + "." + e.name)) : nullptr;
      if (stored && stored->size() == fw::var_size(t)) {
        std::memcpy(e.address, stored->data(), stored->size());
      }
    }
  }
  const LogEntryC* logs = logs_fn ? logs_fn(&n) : nullptr;
  group.clear();
  for (std::size_t i = 0; logs && i < n; ++i) {
    const LogEntryC& e = logs[i];
    if (e.type & kLogGroup) {
      group = (e.type & kLogStart) ? e.name : "";
      continue;
    }
    fw::VarType t;
    if (group.empty() || !log_var_type(e.type & 0x0F, &t)) {
      errors->push_back("log `" + group + "." + e.name + "`: type not supported");
      continue;
    }
    if (r.find_log(group + "." + e.name) >= 0) {
      errors->push_back("log `" + group + "." + e.name + "` is already defined");
      continue;
    }
    if (e.type & kLogByFunction) {
      const auto* f = static_cast<const LogByFunctionC*>(e.address);
      if (f == nullptr || f->acquire == nullptr) {
        errors->push_back("log `" + group + "." + e.name +
                          "`: LOG_ADD_BY_FUNCTION without a function");
        continue;
      }
      by_function_.push_back(ByFunctionLog{t, f->acquire, f->data, {}});
      r.add_log(group.c_str(), e.name, t, &by_function_.back().value);
      continue;
    }
    r.add_log(group.c_str(), e.name, t, e.address);
  }
}

void DroneApp::refresh_by_function_logs() {
  const std::uint32_t now = cf_.stack().tick_count();
  call("a LOG_ADD_BY_FUNCTION function", [this, now] {
    for (ByFunctionLog& b : by_function_) b.acquire(now);
  });
}

template <class Fn>
bool DroneApp::call(const char* entry, Fn&& fn) {
  if (failed() || stopped()) return false;
  fw::sdk::ScopedContext scope(&context_);
  Fault fault;
  if (!guarded_call(fn, &fault)) {
    fail(entry, fault);
    return false;
  }
  check_misuse(entry);
  return !failed() && !stopped();
}

void DroneApp::check_misuse(const char* entry) {
  if (context_.misuse.empty()) return;
  error_ = "drone " + drone_ + ", app " + label_ + ": " + context_.misuse + " in " + entry;
}

void DroneApp::fail(const char* entry, const Fault& f) {
  Dl_info self{};
  dladdr(reinterpret_cast<void*>(controller_ ? reinterpret_cast<void*>(controller_)
                                             : reinterpret_cast<void*>(app_main_)),
         &self);
  std::string where;
  // The innermost frame inside the app's code says where it stopped.
  for (int i = 0; i < f.frame_count && where.empty(); ++i) {
    Dl_info info{};
    if (dladdr(f.frames[i], &info) == 0 || info.dli_fbase != self.dli_fbase) continue;
    const auto offset = reinterpret_cast<std::uintptr_t>(f.frames[i]) -
                        reinterpret_cast<std::uintptr_t>(info.dli_fbase);
    where = locate(so_path_, offset > 0 ? offset - 1 : offset);
    if (where.empty() && info.dli_sname) where = info.dli_sname;
    // The SDK's glue (the app's exit, abort, malloc) is not where the app stopped: its
    // caller is.
    if (where.find("crazysim_app_glue.c") != std::string::npos) where.clear();
  }
  std::string text = "drone " + drone_ + ", app " + label_ + ": " + f.what() + " in " + entry;
  if (!where.empty()) text += " (" + where + ")";
  char at[48];
  std::snprintf(at, sizeof at, ", at %.3f s", cf_.stack().time_s());
  text += at;
  if (f.stopped()) {
    // As the real firmware: an allocation failure stops the motors (its malloc-failed
    // hook); an exit leaves a drone with no firmware running, its motors off.
    stop_kind_ = f.allocation_failure() ? "app_malloc_failed" : "app_exit";
    stop_detail_ = text + "; motors stopped";
    return;
  }
  error_ = text;
}

void DroneApp::run_tasks() {
  if (failed() || stopped()) return;
  if (!by_function_.empty()) refresh_by_function_logs();
  if (failed() || stopped() || tasks_.live_tasks() == 0) return;
  const bool ok = tasks_.run(cf_.stack().tick_count());
  fw::sdk::console_flush(context_);
  if (!ok) {
    fail(tasks_.faulted_task().c_str(), tasks_.fault());
    return;
  }
  check_misuse("a task");
}

void DroneApp::oot_init(void* self) {
  auto* app = static_cast<DroneApp*>(self);
  if (app->controller_init_)
    app->call("controllerOutOfTreeInit", [app] { app->controller_init_(); });
}

bool DroneApp::oot_test(void* self) {
  auto* app = static_cast<DroneApp*>(self);
  if (app->controller_test_ == nullptr) return true;
  bool ok = false;
  app->call("controllerOutOfTreeTest", [app, &ok] { ok = app->controller_test_(); });
  return ok;
}

void DroneApp::oot_update(void* self, fw::control_t* control, const fw::setpoint_t* setpoint,
                          const fw::sensorData_t* sensors, const fw::state_t* state,
                          std::uint32_t tick) {
  auto* app = static_cast<DroneApp*>(self);
  if (!app->call("controllerOutOfTree",
                 [&] { app->controller_(control, setpoint, sensors, state, tick); })) {
    *control = fw::control_t{};  // a stopped controller commands nothing
  }
}

void DroneApp::est_init(void* self) {
  auto* app = static_cast<DroneApp*>(self);
  if (app->estimator_init_) app->call("estimatorOutOfTreeInit", [app] { app->estimator_init_(); });
}

bool DroneApp::est_test(void* self) {
  auto* app = static_cast<DroneApp*>(self);
  if (app->estimator_test_ == nullptr) return true;
  bool ok = false;
  app->call("estimatorOutOfTreeTest", [app, &ok] { ok = app->estimator_test_(); });
  return ok;
}

void DroneApp::est_update(void* self, fw::state_t* state, std::uint32_t tick) {
  auto* app = static_cast<DroneApp*>(self);
  app->call("estimatorOutOfTree", [&] { app->estimator_(state, tick); });
}

void DroneApp::on_param_write(void* callback) {
  auto* cb = static_cast<ParamCallback*>(callback);
  cb->app->call("a param callback", [cb] { cb->fn(); });
}

}  // namespace crazysim::rt::apps
