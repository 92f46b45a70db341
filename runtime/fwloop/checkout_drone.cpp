#include "runtime/fwloop/checkout_drone.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>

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
};

namespace {

// "function+0x1c" for a return address inside the module, else the address.
std::string where(const void* address) {
  Dl_info info{};
  char text[160];
  if (dladdr(address, &info) != 0 && info.dli_sname != nullptr) {
    std::snprintf(text, sizeof text, "%s+0x%lx", info.dli_sname,
                  static_cast<unsigned long>(static_cast<const char*>(address) -
                                             static_cast<const char*>(info.dli_saddr)));
  } else {
    std::snprintf(text, sizeof text, "%p", address);
  }
  return text;
}

}  // namespace

std::unique_ptr<CheckoutDrone> CheckoutDrone::load(const std::string& module,
                                                   const std::string& name, std::string* error) {
  std::unique_ptr<CheckoutDrone> d(new CheckoutDrone());
  d->name_ = name;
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
      !get(a.fault, "crazysim_fw_fault") || !get(a.stack_owner, "crazysim_fw_sched_stack_owner")) {
    *error = module + ": the firmware module lacks the platform layer's entry points";
    return nullptr;
  }
  if (!d->module_.read_toc(&d->toc_, error)) return nullptr;
  return d;
}

CheckoutDrone::~CheckoutDrone() = default;

template <class Fn>
bool CheckoutDrone::call(const char* what, Fn&& fn) {
  if (stopped()) return false;
  apps::Fault f;
  if (apps::guarded_call(fn, &f)) return true;
  const std::string at = " at " + std::to_string(ticks_) + " ms after power-on";
  const std::string platform = api_->fault();
  if (f.signal == SIGABRT && !platform.empty()) {
    const auto colon = platform.find(':');
    stop_kind_ = platform.substr(0, colon);
    stop_detail_ = name_ + "'s firmware stopped" + at + ": " +
                   (colon == std::string::npos ? platform : platform.substr(colon + 2));
    return false;
  }
  if (f.signal == SIGSEGV || f.signal == SIGBUS) {
    if (const char* task = api_->stack_owner(f.address)) {
      stop_kind_ = "firmware_stack_overflow";
      stop_detail_ = name_ + "'s firmware stopped" + at + ": stack overflow in task " + task;
      return false;
    }
  }
  stop_kind_ = f.runaway ? "firmware_runaway" : "firmware_hard_fault";
  stop_detail_ = name_ + "'s firmware stopped" + at + " (" + what + "): " + f.what();
  // The first frames are the guard's and the signal trampoline's; name the firmware's.
  for (int i = 0; i < f.frame_count; ++i) {
    Dl_info info{};
    if (dladdr(f.frames[i], &info) == 0 || info.dli_fname == nullptr) continue;
    if (std::strstr(info.dli_fname, "firmware") == nullptr) continue;
    stop_detail_ += ", in " + where(f.frames[i]);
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
  return in;
}

}  // namespace

bool CheckoutDrone::boot(const fw::SensorInput& at_rest, std::string* error) {
  int status = 0;
  if (!call("boot", [&] { status = api_->boot(); })) {
    *error = stop_detail_;
    return false;
  }
  if (status != 0) {
    *error = name_ + ": " + api_->fault();
    return false;
  }
  for (boot_ticks_ = 0; boot_ticks_ < kMaxBootTicks; ++boot_ticks_) {
    int up = 0;
    call("ready", [&] { up = api_->ready(); });
    if (stopped()) {
      *error = stop_detail_;
      return false;
    }
    if (up) return true;
    tick(at_rest, 40, false);
  }
  *error = name_ + "'s firmware is not up after " + std::to_string(kMaxBootTicks) +
           " ms at rest (the self test did not pass, the system did not start or the gyro "
           "did not calibrate; its console says why)";
  return false;
}

void CheckoutDrone::tick(const fw::SensorInput& sensors, std::uint8_t rssi, bool poll) {
  const crazysim_fw_input in = to_input(sensors, rssi, poll);
  ++ticks_;
  call("tick", [&] { api_->step(&in); });
}

bool CheckoutDrone::receive(const fw::CrtpPacket& packet, bool broadcast) {
  std::uint8_t bytes[32];
  const int size = 1 + static_cast<int>(packet.size);
  if (size > 32) return false;
  bytes[0] = packet.header;
  std::memcpy(bytes + 1, packet.data.data(), packet.size);
  int ok = 0;
  call("radio", [&] { ok = api_->radio_send(bytes, size, broadcast ? 1 : 0); });
  return ok != 0;
}

std::vector<fw::CrtpPacket> CheckoutDrone::take_downlink() {
  std::vector<fw::CrtpPacket> out;
  std::uint8_t bytes[32];
  for (;;) {
    int size = -1;
    if (!call("radio", [&] { size = api_->radio_take(bytes); }) || size < 1) break;
    fw::CrtpPacket p;
    p.header = bytes[0];
    p.size = static_cast<std::uint8_t>(std::min<int>(size - 1, fw::kCrtpMaxPayload));
    std::memcpy(p.data.data(), bytes + 1, p.size);
    out.push_back(p);
  }
  return out;
}

std::array<std::uint16_t, 4> CheckoutDrone::motor_pwm() const {
  std::array<std::uint16_t, 4> m{0, 0, 0, 0};
  if (!stopped()) api_->motors(m.data());
  return m;
}

const fwbuild::TocEntry* CheckoutDrone::find(const std::string& name, bool param) const {
  for (const auto& e : param ? toc_.params : toc_.logs)
    if (e.full_name() == name) return &e;
  return nullptr;
}

namespace {

// The scalar types a TOC entry names, read and written at its address.
double read_typed(const std::string& type, const void* p) {
  if (type == "uint8") return *static_cast<const std::uint8_t*>(p);
  if (type == "uint16") return *static_cast<const std::uint16_t*>(p);
  if (type == "uint32") return *static_cast<const std::uint32_t*>(p);
  if (type == "int8") return *static_cast<const std::int8_t*>(p);
  if (type == "int16") return *static_cast<const std::int16_t*>(p);
  if (type == "int32") return *static_cast<const std::int32_t*>(p);
  if (type == "float") return *static_cast<const float*>(p);
  if (type == "double") return *static_cast<const double*>(p);
  return std::nan("");
}

bool write_typed(const std::string& type, void* p, double v) {
  if (type == "uint8")
    *static_cast<std::uint8_t*>(p) = static_cast<std::uint8_t>(v);
  else if (type == "uint16")
    *static_cast<std::uint16_t*>(p) = static_cast<std::uint16_t>(v);
  else if (type == "uint32")
    *static_cast<std::uint32_t*>(p) = static_cast<std::uint32_t>(v);
  else if (type == "int8")
    *static_cast<std::int8_t*>(p) = static_cast<std::int8_t>(v);
  else if (type == "int16")
    *static_cast<std::int16_t*>(p) = static_cast<std::int16_t>(v);
  else if (type == "int32")
    *static_cast<std::int32_t*>(p) = static_cast<std::int32_t>(v);
  else if (type == "float")
    *static_cast<float*>(p) = static_cast<float>(v);
  else if (type == "double")
    *static_cast<double*>(p) = v;
  else
    return false;
  return true;
}

}  // namespace

std::optional<double> CheckoutDrone::value(const std::string& name, bool param) const {
  const fwbuild::TocEntry* e = find(name, param);
  if (e == nullptr || e->address == nullptr) return std::nullopt;
  if (!param && (e->raw_type & 0x40)) return std::nullopt;  // by function: a getter
  const double v = read_typed(e->type, e->address);
  if (std::isnan(v) && e->type != "float" && e->type != "double") return std::nullopt;
  return v;
}

bool CheckoutDrone::set_param(const std::string& name, double value) {
  const fwbuild::TocEntry* e = find(name, true);
  if (e == nullptr || e->address == nullptr || (e->raw_type & 0x40)) return false;
  return write_typed(e->type, e->address, value);
}

}  // namespace crazysim::rt::fwloop
