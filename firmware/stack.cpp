#include "firmware/stack.h"

#include <cmath>

#include "firmware/crazyflie.h"
#include "firmware/math_util.h"
#include "firmware/quatcompress.h"
#include "firmware/rate.h"

namespace crazysim::fw {

Stack::Stack(const PlatformConfig& config)
    : storage(config.storage ? config.storage : std::make_shared<ParamStore>()),
      device_name(config.name),
      props(prop_table(config.props)),
      controller_mellinger(static_cast<float>(props.mass_kg)),
      controller_indi(controller_pid.attitude, controller_pid.position),
      controller_brescianini(static_cast<float>(props.mass_kg)),
      controller_lee(static_cast<float>(props.mass_kg),
                     4.0f * static_cast<float>(props.thrust_max_n)),  // CF_MASS, 4 THRUST_MAX
      power(props),
      battery_compensation(props),
      param_service(registry, *storage),
      log_service(registry),
      localization(config.radio_id) {
  outbox.reserve(64);
  // A block about to be sent: the rate logs take their rates (read by the block) and the
  // packet counts as sent (the tick sends nothing else).
  log_service.set_send_hook(
      [](void* stack, std::uint32_t now_ms) {
        auto* s = static_cast<Stack*>(stack);
        s->update_rate_logs(now_ms);
        s->crtp_stats.on_tx(1, now_ms);
      },
      this);
  // The controller table; the out-of-tree slot stays empty until one is installed.
  controllers_.fill(nullptr);
  controllers_[ControllerTypePID] = &controller_pid;
  controllers_[ControllerTypeMellinger] = &controller_mellinger;
  controllers_[ControllerTypeINDI] = &controller_indi;
  controllers_[ControllerTypeBrescianini] = &controller_brescianini;
  controllers_[ControllerTypeLee] = &controller_lee;
  // The automatic choice at boot, made once from the decks (as the real firmware).
  boot_auto_estimator_ =
      config.flow_deck ? StateEstimatorTypeKalman : StateEstimatorTypeComplementary;
  flow_deck_ = config.flow_deck;
  multiranger_ = config.multiranger;
  zranger_ = config.zranger;
  perfect_pose_to_estimator_ = config.perfect_pose_to_estimator;
  switch (config.estimator) {
    case BootEstimator::Auto:
      estimator_param = boot_auto_estimator_;
      break;
    case BootEstimator::Complementary:
      estimator_param = StateEstimatorTypeComplementary;
      break;
    case BootEstimator::Kalman:
      estimator_param = StateEstimatorTypeKalman;
      break;
    case BootEstimator::Ukf:
      estimator_param = StateEstimatorTypeUkf;
      break;
  }
  if (estimator_ == nullptr) estimator_ = estimator_of(estimator_param);
  estimator_->init();
  last_estimator_param_ = estimator_param;
  controller_param = ControllerTypePID;
  register_all();
  registry.fill_docs();
  // Stored values of persistent params replace the defaults (paramLogicStorageInit), then
  // the boot-time switch takes the estimator and controller they name.
  param_service.load_stored();
  if (estimator_param != last_estimator_param_) {
    last_estimator_param_ = 0xFF;  // force the switch below
  }
  apply_switch();
}

void Stack::apply_switch() {
  // A written stabilizer.estimator switches estimators at the next tick, and then reads
  // back the one that runs (stabilizer.c: estimatorType = stateEstimatorGetType()). 0 is
  // stateEstimatorSwitchTo's default, complementary: the deck's required estimator counts
  // only at boot.
  if (estimator_param != last_estimator_param_) {
    std::uint8_t wanted = estimator_param;
    if (wanted == StateEstimatorTypeAutoSelect) wanted = StateEstimatorTypeComplementary;
    if (estimator_forced_oot_) wanted = StateEstimatorTypeOutOfTree;
    if (wanted == StateEstimatorTypeOutOfTree && estimator_oot.installed()) {
      estimator_ = &estimator_oot;
      measurements.clear();
      estimator_->init();
      estimator_param = StateEstimatorTypeOutOfTree;
    } else if (Estimator* e = estimator_of(wanted)) {
      estimator_ = e;
      measurements.clear();
      estimator_->init();
      estimator_param = wanted;
    } else {
      // Not an estimator of this build: nothing changes and the param reads back the one
      // that runs (stabilizer.c: estimatorType = stateEstimatorGetType()).
      estimator_param = running_estimator_type();
    }
    last_estimator_param_ = estimator_param;
  }
  // A written stabilizer.controller, as updateStateEstimatorAndControllerTypes and
  // controllerInit: a change initialises the chosen controller (0 = the default, PID);
  // an unknown value (or 6 with no out-of-tree controller installed) changes nothing,
  // and the param reads back the controller that runs.
  if (controller_param != active_controller_) {
    std::uint8_t wanted = controller_param;
    if (wanted == ControllerTypeAutoSelect) wanted = ControllerTypePID;
    if (wanted < ControllerType_COUNT && controllers_[wanted] != nullptr) {
      controller_ = controllers_[wanted];
      controller_->init();
      active_controller_ = wanted;
    }
    controller_param = active_controller_;
  }
}

std::uint8_t Stack::running_estimator_type() const {
  if (estimator_ == &estimator_kalman) return StateEstimatorTypeKalman;
  if (estimator_ == &estimator_ukf) return StateEstimatorTypeUkf;
  if (estimator_ == &estimator_oot) return StateEstimatorTypeOutOfTree;
  return StateEstimatorTypeComplementary;
}

Estimator* Stack::estimator_of(std::uint8_t type) {
  switch (type) {
    case StateEstimatorTypeComplementary:
      return &estimator_complementary;
    case StateEstimatorTypeKalman:
      return &estimator_kalman;
    case StateEstimatorTypeUkf:
      return &estimator_ukf;
    default:
      return nullptr;
  }
}

// The UKF's share of the tick. The sensors task queues every new barometer sample for it
// (it fuses the sea-level altitude; the other estimators read sensors.baro, so nothing is
// queued for them). The real stabilizer loop starts only once the gyro bias is found and
// the UKF's own bias average assumes calibrated samples, so it waits for that here too
// (the other estimators run from boot: sensor_calibration.h).
void Stack::update_ukf(const SensorInput& in) {
  if (!calibration.gyro_bias_found()) {
    measurements.clear();
    return;
  }
  if (in.baro_fresh) {
    Measurement m;
    m.type = MeasurementType::Barometer;
    m.distance = in.baro_asl_m;
    m.timestamp_ms = tick_count();
    measurements.push(m);
  }
  estimator_ukf.update(&state, sensors, measurements, supervisor.is_flying(), step_);
}

void Stack::offer_perfect_pose(const float pos_m[3], const float quat_xyzw[4]) {
  if (!perfect_pose_to_estimator_) return;
  if (tick_count() % 10 != 0) return;  // 100 Hz, as a motion-capture system
  Measurement m;
  m.type = MeasurementType::Pose;
  for (int i = 0; i < 3; ++i) m.pos[i] = pos_m[i];
  for (int i = 0; i < 4; ++i) m.quat[i] = quat_xyzw[i];
  for (float v : m.pos) {
    if (!std::isfinite(v)) return;
  }
  m.std_dev = localization.extPosStdDev;
  m.std_dev_quat = localization.extQuatStdDev;
  m.timestamp_ms = tick_count();
  measurements.push(m);
}

void Stack::install_out_of_tree_controller(const OutOfTreeController& c) {
  controller_oot.install(c);
  controllers_[ControllerTypeOot] = &controller_oot;
  if (active_controller_ == ControllerTypeOot) {
    controller_ = &controller_oot;
    controller_->init();
  }
}

void Stack::install_out_of_tree_estimator(const OutOfTreeEstimator& e) {
  estimator_oot.install(e);
  estimator_forced_oot_ = e.update != nullptr;
  if (!estimator_forced_oot_) {
    if (estimator_ == &estimator_oot) {
      estimator_ = &estimator_complementary;
      estimator_param = StateEstimatorTypeComplementary;
      estimator_->init();
      last_estimator_param_ = estimator_param;
    }
    return;
  }
  estimator_param = StateEstimatorTypeOutOfTree;
  last_estimator_param_ = 0xFF;  // the next tick's switch initialises it
}

void Stack::set_setpoint(const setpoint_t& sp, int priority) {
  if (commander.set_setpoint(sp, priority, tick_count()) &&
      priority > kCommanderPriorityHighLevel) {
    hlc.disable();
  }
}

void Stack::tick(const SensorInput& in) {
  trace_size_ = 0;
  const std::uint32_t step = step_;

  trace(StabilizerStage::SensorsAcquire);
  sensors.acc = {in.acc_g[0], in.acc_g[1], in.acc_g[2]};
  sensors.gyro = {in.gyro_dps[0], in.gyro_dps[1], in.gyro_dps[2]};
  calibration.apply(&sensors.acc, &sensors.gyro);
  // The sensors task enqueues every IMU sample (gyro, then acceleration) and each fresh
  // barometer reading for the estimator; here the estimators read them from sensorData, but
  // estimator.rtApnd counts them as the real one does (the UKF's own barometer push counts
  // itself).
  measurements.appended.events(in.baro_fresh && estimator_ != &estimator_ukf ? 3 : 2);
  if (in.baro_fresh) {
    sensors.baro.asl = in.baro_asl_m;
    // The pressure that altitude means in the standard atmosphere (the driver's inverse).
    baro_pressure_mbar = 1013.25f * std::pow(1.0f - in.baro_asl_m / 44330.0f, 5.255f);
  }
  baro_asl_ = sensors.baro.asl;
  // The VL53L1x's out-of-range reading: 8190 mm beneath the down-looking ToF (zranger2.c and
  // the flow deck log it as it comes); the Multi-ranger's driver writes 32767 for any reading
  // whose status is not valid.
  constexpr float kTofOutOfRangeMm = 8190.0f, kRangerInvalidMm = 32767.0f;
  auto to_mm = [](float m, float invalid_mm) {
    return static_cast<std::uint16_t>(std::isfinite(m) && m >= 0 ? std::fmin(m * 1000.0f, 65535.0f)
                                                                 : invalid_mm);
  };
  if (in.tof_fresh) range_zrange_mm = to_mm(in.tof_m, kTofOutOfRangeMm);
  if (in.ranges_fresh && multiranger_)
    for (int i = 0; i < 5; ++i) range_mm[i] = to_mm(in.ranges_m[i], kRangerInvalidMm);
  sensors.interruptTimestamp = static_cast<std::uint64_t>(step) * 1000u;
  pm.update(in.vbat_v, step - 1, step);
  const std::uint32_t ms = step - 1;
  radio.isConnected = radio.any_packet && ms - radio.last_packet_ms < kRadioActivityTimeoutMs;
  if (flow_deck_ || zranger_) queue_deck_measurements(in);

  trace(StabilizerStage::ApplySwitch);
  apply_switch();

  trace(StabilizerStage::Estimator);
  if (estimator_ == &estimator_oot) estimator_oot.set_baro_fresh(in.baro_fresh);
  if (estimator_ != &estimator_ukf) {
    estimator_->update(&state, sensors, measurements, supervisor.is_flying(), step);
  } else {
    update_ukf(in);
  }

  // stateEstimateZ is read only by log blocks: compressed each tick while one exists,
  // otherwise when read (refresh_logs); the state does not change after the estimator.
  if (log_service.any_block())
    compress_state();
  else
    state_z_stale_ = true;

  trace(StabilizerStage::SupervisorCanFly);
  const bool can_fly = supervisor.can_fly();
  hlc.set_blocked(!can_fly);  // crtpCommanderBlock(!canFly)

  if (can_fly && rate_do_execute(kHighLevelCommanderRateHz, step)) {
    trace(StabilizerStage::HighLevelCommander);
    setpoint_t hl;
    if (hlc.get_setpoint(&hl, state, step)) {
      commander.set_setpoint(hl, kCommanderPriorityHighLevel, tick_count());
    }
  }

  trace(StabilizerStage::CommanderGetSetpoint);
  commander.get_setpoint(&setpoint, state);
  if (!can_fly) setpoint = setpoint_t{};
  // ctrltargetZ likewise: the setpoint as the commander gave it, compressed now or when read.
  setpoint_for_z_ = {setpoint.position.x,     setpoint.position.y,     setpoint.position.z,
                     setpoint.velocity.x,     setpoint.velocity.y,     setpoint.velocity.z,
                     setpoint.acceleration.x, setpoint.acceleration.y, setpoint.acceleration.z};
  if (log_service.any_block())
    compress_setpoint();
  else
    setpoint_z_stale_ = true;

  trace(StabilizerStage::SupervisorUpdate);
  const std::uint32_t now_ms = tick_count();
  supervisor.update(sensors, motor_pwm.list, power.idleThrust, commander.inactivity_ms(now_ms),
                    now_ms, step);

  trace(StabilizerStage::SupervisorOverride);
  supervisor.override_setpoint(&setpoint);

  trace(StabilizerStage::Controller);
  controller_->update(&control, &setpoint, &sensors, &state, step);

  if (supervisor.motors_allowed()) {
    trace(StabilizerStage::PowerDistribution);
    power.distribute(control, &motor_uncapped);
    trace(StabilizerStage::BatteryCompensation);
    // stabilizer.c's batteryCompensation: the low-pass runs only while the motors do.
    supply_voltage += 0.01f * (pm.vbat - supply_voltage);
    battery_compensation.apply(motor_uncapped, supply_voltage, &motor_compensated);
    trace(StabilizerStage::Cap);
    power.cap(motor_compensated, &motor_pwm);
    for (int i = 0; i < 4; ++i) motor_requested[i] = motor_compensated.list[i];
  } else {
    trace(StabilizerStage::MotorsStop);
    motor_pwm = motors_thrust_pwm_t{};
  }
  for (int i = 0; i < 4; ++i) motor_ratios[i] = motor_pwm.list[i];
  // motorsSetRatio's override: the motors run what motorPowerSet says.
  if (motor_power_enable == 1 || motor_power_enable == 2) {
    for (int i = 0; i < 4; ++i) {
      motor_ratios[i] = motor_power_set[motor_power_enable == 1 ? i : 0];
      motor_pwm.list[i] = motor_ratios[i];
    }
  }
  sys_canfly = supervisor.can_fly() ? 1 : 0;
  sys_isFlying = supervisor.is_flying() ? 1 : 0;
  sys_isTumbled = supervisor.is_tumbled() ? 1 : 0;
  if (rate_do_execute(kSupervisorRateHz, step)) supervisor.set_info(supervisor_bitfield());

  stabilizer_rate_.event();

  log_service.tick(tick_count(), outbox);  // its blocks count as sent through its hook
  ++step_;
}

void Stack::update_rate_logs(std::uint32_t now_ms) {
  stabilizer_rate_.update(now_ms);
  measurements.appended.update(now_ms);
  measurements.rejected.update(now_ms);
  estimator_kalman.update_rates(now_ms);
  estimator_ukf.update_rates(now_ms);
}

void Stack::compress_state() {
  state_z_stale_ = false;
  auto mm = [](float v) {
    return static_cast<std::int16_t>(std::fmax(-32768.0f, std::fmin(32767.0f, v * 1000.0f)));
  };
  state_z.x = mm(state.position.x);
  state_z.y = mm(state.position.y);
  state_z.z = mm(state.position.z);
  state_z.vx = mm(state.velocity.x);
  state_z.vy = mm(state.velocity.y);
  state_z.vz = mm(state.velocity.z);
  state_z.ax = mm(state.acc.x * 9.81f);
  state_z.ay = mm(state.acc.y * 9.81f);
  state_z.az = mm((state.acc.z + 1.0f) * 9.81f);
  const float q[4] = {state.attitudeQuaternion.x, state.attitudeQuaternion.y,
                      state.attitudeQuaternion.z, state.attitudeQuaternion.w};
  state_z.quat = quat_compress(q);
  const float deg2mrad = kPi * 1000.0f / 180.0f / 1000.0f;  // mm() multiplies by 1000 again
  state_z.rateRoll = mm(sensors.gyro.x * deg2mrad);
  state_z.ratePitch = mm(-sensors.gyro.y * deg2mrad);
  state_z.rateYaw = mm(sensors.gyro.z * deg2mrad);
}

void Stack::compress_setpoint() {
  setpoint_z_stale_ = false;
  auto mm = [](float v) {
    return static_cast<std::int16_t>(std::fmax(-32768.0f, std::fmin(32767.0f, v * 1000.0f)));
  };
  const auto& f = setpoint_for_z_;
  setpoint_z.x = mm(f[0]);
  setpoint_z.y = mm(f[1]);
  setpoint_z.z = mm(f[2]);
  setpoint_z.vx = mm(f[3]);
  setpoint_z.vy = mm(f[4]);
  setpoint_z.vz = mm(f[5]);
  setpoint_z.ax = mm(f[6]);
  setpoint_z.ay = mm(f[7]);
  setpoint_z.az = mm(f[8]);
}

void Stack::queue_deck_measurements(const SensorInput& in) {
  const std::uint32_t now_ms = tick_count();
  if (in.tof_fresh && std::isfinite(in.tof_m)) {
    // VL53L1x noise model of the zranger2 driver: grows exponentially with range.
    constexpr float kPointA = 2.5f, kStdA = 0.0025f, kPointB = 4.0f, kStdB = 0.2f;
    const float coeff = std::log(kStdB / kStdA) / (kPointB - kPointA);
    Measurement m;
    m.type = MeasurementType::Tof;
    m.distance = in.tof_m;
    m.std_dev = kStdA * (1.0f + std::exp(coeff * (in.tof_m - kPointA)));
    m.timestamp_ms = now_ms;
    measurements.push(m);
  }
  if (in.flow_fresh && std::isfinite(in.flow_dpixel_x) && std::isfinite(in.flow_dpixel_y) &&
      in.flow_dt_s > 0) {
    Measurement m;
    m.type = MeasurementType::Flow;
    m.dpixel_x = in.flow_dpixel_x;
    m.dpixel_y = in.flow_dpixel_y;
    m.dt = in.flow_dt_s;
    m.std_dev_flow = 2.0f;  // the flow deck's fixed standard deviation (pixels)
    m.timestamp_ms = now_ms;
    measurements.push(m);
  }
}

std::uint16_t Stack::supervisor_bitfield() const {
  return supervisor.bitfield(hlc.control_active(), hlc.trajectory_finished(time_s()),
                             hlc.control_disabled());
}

}  // namespace crazysim::fw
