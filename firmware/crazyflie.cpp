#include "firmware/crazyflie.h"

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
  return o;
}

Stack& Crazyflie::stack() { return *stack_; }
const Stack& Crazyflie::stack() const { return *stack_; }

}  // namespace crazysim::fw
