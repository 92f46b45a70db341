// All modules of one Crazyflie and the stabilizer loop that runs them (stabilizer.c).
// One object per drone; the tick allocates nothing and looks nothing up by name.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/absent_hardware.h"
#include "firmware/battery_compensation.h"
#include "firmware/commander.h"
#include "firmware/controller/controller_brescianini.h"
#include "firmware/controller/controller_indi.h"
#include "firmware/controller/controller_lee.h"
#include "firmware/controller/controller_mellinger.h"
#include "firmware/controller/controller_pid.h"
#include "firmware/crtp.h"
#include "firmware/crtp/app_channel.h"
#include "firmware/crtp/crtp_stats.h"
#include "firmware/crtp/localization_service.h"
#include "firmware/crtp/log_service.h"
#include "firmware/crtp/param_service.h"
#include "firmware/crtp/setpoint_decoders.h"
#include "firmware/estimator/estimator_complementary.h"
#include "firmware/estimator/estimator_kalman.h"
#include "firmware/estimator/estimator_out_of_tree.h"
#include "firmware/estimator/estimator_ukf.h"
#include "firmware/estimator/measurements.h"
#include "firmware/high_level_commander.h"
#include "firmware/platform/props.h"
#include "firmware/pm.h"
#include "firmware/power_distribution.h"
#include "firmware/registry.h"
#include "firmware/sensor_calibration.h"
#include "firmware/stabilizer_types.h"
#include "firmware/stats_counter.h"
#include "firmware/supervisor.h"

namespace crazysim::fw {

struct PlatformConfig;
struct SensorInput;

// The steps of one stabilizer tick, in the order the real loop runs them.
enum class StabilizerStage : std::uint8_t {
  SensorsAcquire,
  ApplySwitch,  // a pending estimator/controller change
  Estimator,
  SupervisorCanFly,
  HighLevelCommander,  // 100 Hz, only when canFly
  CommanderGetSetpoint,
  SupervisorUpdate,
  SupervisorOverride,
  Controller,
  PowerDistribution,
  BatteryCompensation,
  Cap,
  MotorsStop,
};

class Stack {
 public:
  explicit Stack(const PlatformConfig& config);
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;

  void tick(const SensorInput& in);
  void receive(const CrtpPacket& packet, bool broadcast = false);
  // Brings the values computed only when read (stateEstimateZ, ctrltargetZ, the rate
  // counters) up to date.
  void refresh_logs() {
    refresh_compressed();
    update_rate_logs(tick_count());
  }
  // The compressed state and setpoint alone (a pure function of the tick's state: reading
  // them changes nothing else).
  void refresh_compressed() {
    if (state_z_stale_) compress_state();
    if (setpoint_z_stale_) compress_setpoint();
  }
  // crtp.c's tx count: the packets put in the outbox since it held `outbox_before` (each
  // leaves at the end of the tick). Called by what queues packets outside the tick:
  // receive() and an app's console and app channel (the tick's log blocks count through
  // the log service's send hook).
  void count_sent(std::size_t outbox_before) {
    crtp_stats.on_tx(static_cast<std::uint32_t>(outbox.size() - outbox_before), tick_count());
  }
  // The supervisor bitfield as port 9 reports it.
  std::uint16_t supervisor_bitfield() const;

  // Installs the out-of-tree controller (stabilizer.controller = 6 selects it).
  void install_out_of_tree_controller(const OutOfTreeController& c);
  // CONFIG_ESTIMATOR_OOT: the app's estimator, from now on the only one (the Kconfig choice
  // forces it: a written stabilizer.estimator still ends up in it, as in estimator.c).
  void install_out_of_tree_estimator(const OutOfTreeEstimator& e);

  // set_true_pose's pose, queued for a real estimator when the config asks for it.
  void offer_perfect_pose(const float pos_m[3], const float quat_xyzw[4]);

  // A setpoint from a source at `priority`; a source above high-level stops the planner.
  void set_setpoint(const setpoint_t& sp, int priority);

  std::uint32_t tick_count() const { return step_ - 1; }
  float time_s() const { return static_cast<float>(step_) / 1000.0f; }

  // The active estimator (complementary or Kalman).
  const Estimator& estimator() const { return *estimator_; }

  // The active controller and its `stabilizer.controller` value.
  const Controller& controller() const { return *controller_; }
  std::uint8_t active_controller_type() const { return active_controller_; }

  // The stages the last tick ran, in order (for tests of the loop).
  const StabilizerStage* last_trace() const { return trace_.data(); }
  int last_trace_size() const { return trace_size_; }

  // radiolink.c's counters: packets in, the last one's time, and the nRF's RSSI.
  struct RadioLink {
    std::uint8_t rssi = 40;  // -dBm; the simulated link has no signal-strength model
    std::uint8_t isConnected = 0;
    std::uint16_t numRxBc = 0, numRxUc = 0;
    std::uint32_t last_packet_ms = 0;
    bool any_packet = false;
  };
  static constexpr std::uint32_t kRadioActivityTimeoutMs =
      1000;  // CONFIG_RADIO_ACTIVITY_TIMEOUT_MS

  Registry registry;
  std::shared_ptr<ParamStore> storage;  // before param_service, which holds a reference
  std::vector<CrtpPacket> outbox;
  std::string device_name;

  PropTable props;
  PowerManagement pm;
  Commander commander;
  HighLevelCommander hlc;
  Supervisor supervisor;
  EstimatorComplementary estimator_complementary;
  EstimatorKalman estimator_kalman;
  EstimatorOutOfTree estimator_oot;
  EstimatorUkf estimator_ukf;
  ControllerPid controller_pid;
  ControllerMellinger controller_mellinger;
  ControllerIndi controller_indi;
  ControllerBrescianini controller_brescianini;
  ControllerLee controller_lee;
  ControllerOutOfTree controller_oot;
  PowerDistribution power;
  BatteryCompensation battery_compensation;
  MeasurementQueue measurements;
  SensorCalibration calibration;  // gyro bias and accelerometer scale at rest
  ParamService param_service;
  LogService log_service;
  LocalizationService localization;
  RpytDecoder rpyt;
  AppChannel app_channel;          // port 13 channel 2, for on-board apps
  CrtpStats crtp_stats;            // crtp.rxRate, crtp.txRate
  AbsentHardware absent_hardware;  // inert names of hardware a simulation lacks

  sensorData_t sensors;
  state_t state;
  setpoint_t setpoint;
  control_t control;
  motors_thrust_uncapped_t motor_uncapped;
  motors_thrust_uncapped_t motor_compensated;
  motors_thrust_pwm_t motor_pwm;
  std::uint16_t motor_ratios[4] = {0, 0, 0, 0};    // logged as motor.m1..m4
  std::int32_t motor_requested[4] = {0, 0, 0, 0};  // motor.m1req..m4req: before the cap
  float supply_voltage = 4.2f;  // battery compensation's low-passed pm.vbat (stabilizer.c)
  RadioLink radio;
  // stabilizer.c's compressed state and setpoint (stateEstimateZ, ctrltargetZ): mm, mm/s,
  // mm/s^2, milliradian/s, the quaternion in quatcompress form.
  struct StateCompressed {
    std::int16_t x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, ax = 0, ay = 0, az = 0;
    std::uint32_t quat = 0;
    std::int16_t rateRoll = 0, ratePitch = 0, rateYaw = 0;
  } state_z;
  struct SetpointCompressed {
    std::int16_t x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, ax = 0, ay = 0, az = 0;
  } setpoint_z;
  // motors.c's motor power override (motorPowerSet.enable: 1 each motor its own, 2 all m1).
  std::uint8_t motor_power_enable = 0;
  std::uint16_t motor_power_set[4] = {0, 0, 0, 0};
  std::uint16_t range_zrange_mm = 0;  // range.zrange: the flow deck's or Z-ranger's ToF range
  // range.front/back/left/right/up (the Multi-ranger's; 0 without one), mm.
  std::uint16_t range_mm[5] = {0, 0, 0, 0, 0};
  float baro_pressure_mbar = 1013.25f, baro_temp_c = 25.0f;
  // The sys group: the supervisor's flags as uint8 logs.
  std::uint8_t sys_canfly = 0, sys_isFlying = 0, sys_isTumbled = 0;

  std::uint8_t controller_param = ControllerTypeAutoSelect;     // stabilizer.controller
  std::uint8_t estimator_param = StateEstimatorTypeAutoSelect;  // stabilizer.estimator

 private:
  void trace(StabilizerStage s) {
    if (trace_size_ < static_cast<int>(trace_.size())) trace_[trace_size_++] = s;
  }
  void apply_switch();
  void compress_state();
  void compress_setpoint();
  void queue_deck_measurements(const SensorInput& in);
  void dispatch(const CrtpPacket& packet, bool broadcast);
  // The statsCnt.c rate logs take a new rate when read (by a log block or by name).
  void update_rate_logs(std::uint32_t now_ms);
  void register_all();
  Estimator* estimator_of(std::uint8_t type);  // nullptr for an unknown value
  std::uint8_t running_estimator_type() const;
  void update_ukf(const SensorInput& in);

  // The controller table (controller.c): indexed by stabilizer.controller.
  std::array<Controller*, ControllerType_COUNT> controllers_{};
  Controller* controller_ = nullptr;
  std::uint8_t active_controller_ = 0xFF;
  Estimator* estimator_ = nullptr;
  std::uint8_t last_estimator_param_ = 0;
  std::uint8_t boot_auto_estimator_ = StateEstimatorTypeComplementary;
  bool estimator_forced_oot_ = false;  // CONFIG_ESTIMATOR_OOT
  bool flow_deck_ = false;
  bool multiranger_ = false;
  bool zranger_ = false;
  bool perfect_pose_to_estimator_ = false;
  bool state_z_stale_ = false;
  bool setpoint_z_stale_ = false;
  std::array<float, 9> setpoint_for_z_{};  // the setpoint's position, velocity, acceleration

  std::uint32_t step_ = 1;            // stabilizerStep, the real loop counts from 1
  RateCounter stabilizer_rate_{500};  // stabilizer.rtStab: loop runs, over 500 ms
  std::array<StabilizerStage, 16> trace_{};
  int trace_size_ = 0;
  // Logged copies and fixed facts.
  float baro_asl_ = 0;
  std::uint8_t deck_mounted_ = 1, deck_none_ = 0;
  // Inert: settings of hardware a simulated drone lacks (led, uSD, LED ring), stored and
  // served with their real types and defaults.
  std::uint8_t en_high_level_ = 0;  // commander.enHighLevel: deprecated, does nothing
  std::uint8_t led_bitmask_ = 0;
  std::uint8_t usd_logging_ = 0, usd_can_log_ = 0;
  std::uint8_t ring_effect_ = 6, ring_solid_red_ = 20, ring_solid_green_ = 20,
               ring_solid_blue_ = 20, ring_headlight_ = 0;
  std::uint32_t ring_neffect_ = 0, ring_fade_color_ = 0;
  float ring_empty_charge_ = 3.1f, ring_full_charge_ = 4.2f, ring_fade_time_ = 0.5f;
  float ring_fade_time_log_ = 0;
  std::uint32_t fw_revision0_ = 0;
  std::uint16_t fw_revision1_ = 0;
  std::uint8_t fw_modified_ = 0;
};

}  // namespace crazysim::fw
