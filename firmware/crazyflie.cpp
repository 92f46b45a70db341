#include "firmware/crazyflie.h"

#include <limits>

#include "firmware/stack.h"

namespace crazysim::fw {

Crazyflie::Crazyflie(const PlatformConfig& config) : stack_(std::make_unique<Stack>(config)) {}
Crazyflie::~Crazyflie() = default;

void Crazyflie::receive(const CrtpPacket& packet, bool broadcast) {
  stack_->receive(packet, broadcast);
}

void Crazyflie::set_link_rssi(std::uint8_t minus_dbm) { stack_->radio.rssi = minus_dbm; }

void Crazyflie::tick(const SensorInput& sensors) { stack_->tick(sensors); }

void Crazyflie::set_true_pose(const TruePose& pose) {
  stack_->offer_perfect_pose(pose.pos_m, pose.quat);
}

std::array<std::uint16_t, 4> Crazyflie::motor_pwm() const {
  const auto& m = stack_->motor_pwm.list;
  return {m[0], m[1], m[2], m[3]};
}

std::vector<CrtpPacket>& Crazyflie::outbox() { return stack_->outbox; }

bool Crazyflie::set_param(const std::string& name, double value) {
  const int i = stack_->registry.find_param(name);
  if (i < 0) return false;
  return stack_->registry.set_param_value(i, value);
}

bool Crazyflie::store_param(const std::string& name, double value) {
  Registry& r = stack_->registry;
  const int i = r.find_param(name);
  if (i < 0) return false;
  if (!r.params()[static_cast<std::size_t>(i)].persistent() || !r.set_param_value(i, value))
    return false;
  return stack_->param_service.store_persistent(i);
}

std::optional<double> Crazyflie::param(const std::string& name) const {
  const int i = stack_->registry.find_param(name);
  if (i < 0) return std::nullopt;
  return stack_->registry.param_value(i);
}

const Registry& Crazyflie::registry() const { return stack_->registry; }

std::optional<double> Crazyflie::log_value(const std::string& name) const {
  const int i = stack_->registry.find_log(name);
  if (i < 0) return std::nullopt;
  stack_->refresh_logs();
  return stack_->registry.log_value(i);
}

std::uint32_t Crazyflie::tick_count() const { return stack_->tick_count(); }

void Crazyflie::set_out_of_tree_controller(const OutOfTreeController& controller) {
  stack_->install_out_of_tree_controller(controller);
}

void Crazyflie::set_out_of_tree_estimator(const OutOfTreeEstimator& estimator) {
  stack_->install_out_of_tree_estimator(estimator);
}

Crazyflie::Observables Crazyflie::observables() const {
  Observables o;
  const auto& m = stack_->motor_pwm.list;
  o.motors_running = (m[0] | m[1] | m[2] | m[3]) != 0;
  o.tumbled = stack_->supervisor.is_tumbled();
  const HighLevelCommander& hlc = stack_->hlc;
  o.plan_active = hlc.control_active();
  if (o.plan_active) {
    o.plan_position_m[0] = hlc.pos.x;
    o.plan_position_m[1] = hlc.pos.y;
    o.plan_position_m[2] = hlc.pos.z;
  }
  o.estimate_m[0] = stack_->state.position.x;
  o.estimate_m[1] = stack_->state.position.y;
  o.estimate_m[2] = stack_->state.position.z;
  return o;
}

Crazyflie::VariableHandle Crazyflie::find_variable(const std::string& name, bool param) const {
  const Registry& r = stack_->registry;
  VariableHandle h;
  if (param) {
    const int i = r.find_param(name);
    if (i < 0) return h;
    const ParamEntry& e = r.params()[static_cast<std::size_t>(i)];
    h.ptr = e.ptr;
    h.type = e.type;
    return h;
  }
  const int i = r.find_log(name);
  if (i < 0) return h;
  const LogEntry& e = r.logs()[static_cast<std::size_t>(i)];
  h.ptr = e.ptr;
  h.type = e.type;
  h.compressed = e.group == "stateEstimateZ" || e.group == "ctrltargetZ";
  return h;
}

double Crazyflie::read_variable(const VariableHandle& h) const {
  if (h.ptr == nullptr) return std::numeric_limits<double>::quiet_NaN();
  if (h.compressed) stack_->refresh_compressed();
  return read_var(h.type, h.ptr);
}

Stack& Crazyflie::stack() { return *stack_; }
const Stack& Crazyflie::stack() const { return *stack_; }

}  // namespace crazysim::fw
