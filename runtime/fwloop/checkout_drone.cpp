#include "runtime/fwloop/checkout_drone.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <limits>

#include "firmware/sdk/platform/include/crazysim_fw_host.h"
#include "runtime/apps/app_guard.h"

namespace crazysim::rt::fwloop {

struct CheckoutDrone::Api {
  crazysim_fw_boot_fn boot = nullptr;
  crazysim_fw_step_fn step = nullptr;
  crazysim_fw_ready_fn ready = nullptr;
  crazysim_fw_radio_send_fn radio_send = nullptr;
  crazysim_fw_radio_take_fn radio_take = nullptr;
  crazysim_fw_motors_fn motors = nullptr;
  crazysim_fw_fault_fn fault = nullptr;
  crazysim_fw_stack_owner_fn stack_owner = nullptr;
  crazysim_fw_enqueue_pose_fn enqueue_pose = nullptr;
  crazysim_fw_configure_fn configure = nullptr;
  crazysim_fw_release_fn release = nullptr;
};

namespace {

std::optional<fw::VarType> var_type(const std::string& t) {
  if (t == "uint8") return fw::VarType::Uint8;
  if (t == "uint16") return fw::VarType::Uint16;
  if (t == "uint32") return fw::VarType::Uint32;
  if (t == "int8") return fw::VarType::Int8;
  if (t == "int16") return fw::VarType::Int16;
  if (t == "int32") return fw::VarType::Int32;
  if (t == "float") return fw::VarType::Float;
  return std::nullopt;
}

bool has_flag(const fwbuild::TocEntry& e, const char* flag) {
  return std::find(e.flags.begin(), e.flags.end(), flag) != e.flags.end();
}

}  // namespace

std::unique_ptr<CheckoutDrone> CheckoutDrone::load(const std::string& module, const Config& config,
                                                   std::string* error) {
  std::unique_ptr<CheckoutDrone> d(new CheckoutDrone());
  d->config_ = config;
  if (!d->module_.open(module, error)) return nullptr;
  auto abi = reinterpret_cast<crazysim_fw_abi_fn>(d->module_.symbol("crazysim_fw_abi"));
  if (abi == nullptr || abi() != CRAZYSIM_FW_HOST_ABI) {
    *error = module + ": not a firmware module of this crazysim (host interface " +
             std::to_string(abi ? abi() : 0) + ", expected " +
             std::to_string(CRAZYSIM_FW_HOST_ABI) + "): rebuild it with `crazysim firmware build`";
    return nullptr;
  }
  d->api_ = std::make_unique<Api>();
  Api& a = *d->api_;
  auto get = [&](auto& fn, const char* sym) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(d->module_.symbol(sym));
    return fn != nullptr;
  };
  if (!get(a.boot, "crazysim_fw_boot") || !get(a.step, "crazysim_fw_step") ||
      !get(a.ready, "crazysim_fw_ready") || !get(a.radio_send, "crazysim_fw_radio_send") ||
      !get(a.radio_take, "crazysim_fw_radio_take") || !get(a.motors, "crazysim_fw_motors") ||
      !get(a.fault, "crazysim_fw_fault") || !get(a.stack_owner, "crazysim_fw_sched_stack_owner") ||
      !get(a.enqueue_pose, "crazysim_fw_enqueue_pose") ||
      !get(a.configure, "crazysim_fw_configure") || !get(a.release, "crazysim_fw_release")) {
    *error = module + ": the firmware module lacks the platform layer's entry points";
    return nullptr;
  }
  if (!d->module_.read_toc(&d->toc_, error)) return nullptr;
  return d;
}

// The tasks' stacks are mappings of their own: given back before the module (a stopped
// drone's too: its tasks are abandoned where they were, none runs again).
CheckoutDrone::~CheckoutDrone() {
  if (!api_) return;
  apps::Fault f;
  apps::guarded_call([&] { api_->release(); }, &f);
}

// The registry is the firmware's TOC, entry for entry and in its order (a param's index is
// its CRTP id), pointing at the module's own variables.
bool CheckoutDrone::build_registry(std::string* error) {
  for (const auto& e : toc_.params) {
    const auto t = var_type(e.type);
    if (!t) {
      *error = "the firmware's param " + e.full_name() + " is of type " + e.type +
               ", which crazysim does not read yet";
      return false;
    }
    std::uint16_t flags = 0;
    if (has_flag(e, "core")) flags |= fw::kParamCore;
    if (has_flag(e, "ro")) flags |= fw::kParamReadOnly;
    if (has_flag(e, "persistent")) flags |= fw::kParamPersistent | fw::kParamExtended;
    // A param read through a getter function has no address: a read-only zero here.
    void* ptr = e.address;
    if (ptr == nullptr) {
      by_function_.push_back(apps::ByFunctionLog{*t, nullptr, nullptr, {}});
      ptr = &by_function_.back().value;
      flags |= fw::kParamReadOnly;
    }
    registry_.add_param(e.group.c_str(), e.name.c_str(), *t, ptr, flags);
  }
  for (const auto& e : toc_.logs) {
    const auto t = var_type(e.type);
    if (!t) {
      *error = "the firmware's log " + e.full_name() + " is of type " + e.type +
               ", which crazysim does not read yet";
      return false;
    }
    const void* ptr = e.address;
    if (has_flag(e, "by-function")) {
      const auto* f = static_cast<const apps::LogByFunctionC*>(e.address);
      by_function_.push_back(
          apps::ByFunctionLog{*t, f ? f->acquire : nullptr, f ? f->data : nullptr, {}});
      ptr = &by_function_.back().value;
    }
    registry_.add_log(e.group.c_str(), e.name.c_str(), *t, ptr);
  }
  ext_pos_std_ = registry_.find_param("locSrv.extPosStdDev");
  ext_quat_std_ = registry_.find_param("locSrv.extQuatStdDev");
  info_log_ = registry_.find_log("supervisor.info");
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    target_log_[k] = registry_.find_log(std::string("ctrltarget.") + axes[k]);
    estimate_log_[k] = registry_.find_log(std::string("stateEstimate.") + axes[k]);
  }
  return true;
}

template <class Fn>
bool CheckoutDrone::call(const char* what, Fn&& fn) {
  if (stopped()) return false;
  apps::Fault f;
  if (apps::guarded_call(fn, &f)) return true;
  const std::string& name = config_.name;
  const std::string at = " at " + std::to_string(ticks_) + " ms after power-on";
  const std::string platform = api_->fault();
  if (f.signal == SIGABRT && !platform.empty()) {
    const auto colon = platform.find(':');
    stop_kind_ = platform.substr(0, colon);
    stop_detail_ = name + "'s firmware stopped" + at + ": " +
                   (colon == std::string::npos ? platform : platform.substr(colon + 2));
    return false;
  }
  if (f.signal == SIGSEGV || f.signal == SIGBUS) {
    if (const char* task = api_->stack_owner(f.address)) {
      stop_kind_ = "firmware_stack_overflow";
      stop_detail_ = name + "'s firmware stopped" + at + ": stack overflow in task " + task;
      return false;
    }
  }
  stop_kind_ = f.runaway ? "firmware_runaway" : "firmware_hard_fault";
  stop_detail_ = name + "'s firmware stopped" + at + " (" + what + "): " + f.what();
  // The first frames are the guard's and the signal trampoline's; name the firmware's.
  for (int i = 0; i < f.frame_count; ++i) {
    if (!module_.contains(f.frames[i])) continue;
    const std::string in = module_.describe(f.frames[i]);
    stop_detail_ += ", in " + (in.empty() ? std::string("the firmware's code") : in);
    break;
  }
  return false;
}

namespace {

crazysim_fw_input to_input(const fw::SensorInput& s, std::uint8_t rssi, bool poll) {
  crazysim_fw_input in{};
  for (int k = 0; k < 3; ++k) {
    in.gyro_dps[k] = s.gyro_dps[k];
    in.acc_g[k] = s.acc_g[k];
  }
  in.baro_fresh = s.baro_fresh ? 1 : 0;
  in.baro_asl_m = s.baro_asl_m;
  in.vbat_v = s.vbat_v;
  in.rssi = rssi;
  in.radio_poll = poll ? 1 : 0;
  in.flow_fresh = s.flow_fresh ? 1 : 0;
  in.flow_dpixel[0] = s.flow_dpixel_x;
  in.flow_dpixel[1] = s.flow_dpixel_y;
  in.tof_fresh = s.tof_fresh ? 1 : 0;
  in.tof_m = s.tof_m;
  return in;
}

}  // namespace

bool CheckoutDrone::boot(const RestSampler& at_rest, std::string* error) {
  int status = 0;
  crazysim_fw_config identity{};
  identity.radio_channel = config_.radio_channel;
  identity.radio_datarate = 2;
  identity.radio_address = config_.radio_address;
  identity.decks = config_.flow_deck ? CRAZYSIM_FW_DECK_FLOW2 : 0u;
  call("boot", [&] { api_->configure(&identity); });
  if (!call("boot", [&] { status = api_->boot(); })) {
    *error = stop_detail_;
    return false;
  }
  if (status != 0) {
    *error = config_.name + ": " + api_->fault();
    return false;
  }
  // After the boot mapped the chip's memory: some params live there (cpu.id0..2, cpu.flash).
  if (!build_registry(error)) return false;
  for (boot_ticks_ = 0; boot_ticks_ < kMaxBootTicks; ++boot_ticks_) {
    int up = 0;
    call("boot", [&] { up = api_->ready(); });
    if (up) break;
    fw::SensorInput sample;
    at_rest(ticks_, sample);
    const crazysim_fw_input in = to_input(sample, rssi_, false);
    ++ticks_;
    call("boot", [&] { api_->step(&in); });
    if (stopped()) {
      *error = stop_detail_;
      return false;
    }
  }
  if (boot_ticks_ == kMaxBootTicks) {
    *error = config_.name + "'s firmware is not up after " + std::to_string(kMaxBootTicks) +
             " ms at rest (the self test did not pass, the system did not start or the gyro "
             "did not calibrate; its console says why)";
    return false;
  }
  take_downlink();
  outbox_.clear();  // the boot's console: before the flight, as before a client connects
  refresh_by_function_logs();
  return true;
}

void CheckoutDrone::set_true_pose(const fw::TruePose& pose) {
  if (!config_.perfect_pose_to_estimator) return;
  pose_ = pose;
  has_pose_ = true;
}

// One guarded call per tick (a guard costs a sigsetjmp and the watchdog's arming): the
// perfect pose, the step, the downlink and the by-function logs.
void CheckoutDrone::tick(const fw::SensorInput& sensors) {
  if (stopped()) return;
  const bool pose = has_pose_ && ticks_ % 10 == 0;
  const float std_pos =
      pose && ext_pos_std_ >= 0 ? static_cast<float>(registry_.param_value(ext_pos_std_)) : 0.01f;
  const float std_quat = pose && ext_quat_std_ >= 0
                             ? static_cast<float>(registry_.param_value(ext_quat_std_))
                             : 4.5e-3f;
  const crazysim_fw_input in = to_input(sensors, rssi_, true);
  ++ticks_;
  call("tick", [&] {
    if (pose) api_->enqueue_pose(pose_.pos_m, pose_.quat, std_pos, std_quat);
    api_->step(&in);
    drain_downlink();
    acquire_by_function_logs();
  });
}

void CheckoutDrone::refresh_by_function_logs() {
  if (by_function_.empty() || stopped()) return;
  call("a LOG_ADD_BY_FUNCTION function", [&] { acquire_by_function_logs(); });
}

// Inside a guarded call.
void CheckoutDrone::acquire_by_function_logs() {
  for (apps::ByFunctionLog& b : by_function_) b.acquire(ticks_);
}

void CheckoutDrone::receive(const fw::CrtpPacket& packet, bool broadcast) {
  std::uint8_t bytes[32];
  const int size = 1 + static_cast<int>(packet.size);
  if (size > 32) return;
  bytes[0] = packet.header;
  std::memcpy(bytes + 1, packet.data.data(), packet.size);
  call("radio", [&] { api_->radio_send(bytes, size, broadcast ? 1 : 0); });
}

void CheckoutDrone::take_downlink() {
  if (!stopped()) call("radio", [&] { drain_downlink(); });
}

// Inside a guarded call.
void CheckoutDrone::drain_downlink() {
  std::uint8_t bytes[32];
  int size;
  while ((size = api_->radio_take(bytes)) >= 1) {
    fw::CrtpPacket p;
    p.header = bytes[0];
    p.size = static_cast<std::uint8_t>(std::min<int>(size - 1, fw::kCrtpMaxPayload));
    std::memcpy(p.data.data(), bytes + 1, p.size);
    outbox_.push_back(p);
  }
}

std::array<std::uint16_t, 4> CheckoutDrone::motor_pwm() const {
  std::array<std::uint16_t, 4> m{0, 0, 0, 0};
  if (!stopped()) api_->motors(m.data());
  return m;
}

fw::Drone::Observables CheckoutDrone::observables() const {
  Observables o;
  const auto m = motor_pwm();
  o.motors_running = (m[0] | m[1] | m[2] | m[3]) != 0;
  const auto info =
      info_log_ >= 0 ? static_cast<std::uint32_t>(registry_.log_value(info_log_)) : 0u;
  o.tumbled = (info & (1u << 5)) != 0;
  o.plan_active = (info & (1u << 8)) != 0 || ((info & (1u << 9)) != 0 && (info & (1u << 10)) == 0);
  for (int k = 0; k < 3; ++k) {
    if (o.plan_active && target_log_[k] >= 0)
      o.plan_position_m[k] = static_cast<float>(registry_.log_value(target_log_[k]));
    if (estimate_log_[k] >= 0)
      o.estimate_m[k] = static_cast<float>(registry_.log_value(estimate_log_[k]));
  }
  return o;
}

fw::Drone::VariableHandle CheckoutDrone::find_variable(const std::string& name, bool param) const {
  VariableHandle h;
  const int i = param ? registry_.find_param(name) : registry_.find_log(name);
  if (i < 0) return h;
  if (param) {
    const fw::ParamEntry& e = registry_.params()[static_cast<std::size_t>(i)];
    h.ptr = e.ptr;
    h.type = e.type;
  } else {
    const fw::LogEntry& e = registry_.logs()[static_cast<std::size_t>(i)];
    h.ptr = e.ptr;
    h.type = e.type;
  }
  return h;
}

double CheckoutDrone::read_variable(const VariableHandle& h) const {
  if (h.ptr == nullptr) return std::numeric_limits<double>::quiet_NaN();
  return fw::read_var(h.type, h.ptr);
}

bool CheckoutDrone::set_param(const std::string& name, double value) {
  const int i = registry_.find_param(name);
  if (i < 0 || !registry_.set_param_value(i, value)) return false;
  const fwbuild::TocEntry& e = toc_.params[static_cast<std::size_t>(i)];
  if (e.callback != nullptr && e.address != nullptr) {
    // A param with a change callback (system.doAssert, storage's reformat, ...): the value
    // is written, then written again as a client's write over CRTP [u16 id, the value's
    // bytes], so that the firmware's param task runs its callback in its own context, in
    // the next tick's processing (a callback called from outside a task could block).
    const std::size_t size = std::size_t{1} << (e.raw_type & 0x03);
    std::uint8_t write[2 + 8] = {static_cast<std::uint8_t>(i & 0xff),
                                 static_cast<std::uint8_t>(i >> 8)};
    std::memcpy(write + 2, e.address, size);
    receive(
        fw::CrtpPacket::make(fw::CrtpPort::Param, 2, write, static_cast<std::uint8_t>(2 + size)));
  }
  return true;
}

// As a client stores one (cflib's persistent_store): the value written, then
// MISC_PERSISTENT_STORE (3) on the param port's misc channel, which the firmware's param
// task answers after writing the value into its storage (kve in the simulated EEPROM).
bool CheckoutDrone::store_param(const std::string& name, double value) {
  const int i = registry_.find_param(name);
  if (i < 0 || !has_flag(toc_.params[static_cast<std::size_t>(i)], "persistent")) return false;
  if (!registry_.set_param_value(i, value)) return false;
  const std::uint8_t store[3] = {3, static_cast<std::uint8_t>(i & 0xff),
                                 static_cast<std::uint8_t>(i >> 8)};
  receive(fw::CrtpPacket::make(fw::CrtpPort::Param, 3, store, sizeof store));
  return true;
}

std::optional<double> CheckoutDrone::param(const std::string& name) const {
  const int i = registry_.find_param(name);
  if (i < 0) return std::nullopt;
  return registry_.param_value(i);
}

std::optional<double> CheckoutDrone::log_value(const std::string& name) const {
  const int i = registry_.find_log(name);
  if (i < 0) return std::nullopt;
  return registry_.log_value(i);
}

std::optional<double> CheckoutDrone::value(const std::string& name, bool param_) const {
  return param_ ? param(name) : log_value(name);
}

}  // namespace crazysim::rt::fwloop
