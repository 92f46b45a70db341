// The drone's TOC: the params and logs the stack holds itself (stabilizer, commander,
// sensors, state, ...) and each module's own, through its register_params.
#include "firmware/stack.h"

namespace crazysim::fw {

void Stack::register_all() {
  Registry& r = registry;
  r.param_u8("stabilizer", "estimator", &estimator_param, kParamCore);
  r.param_u8("stabilizer", "controller", &controller_param, kParamCore);
  r.param_u8("stabilizer", "stop", &supervisor.paramEmergencyStop, kParamCore);
  r.param_u8("commander", "enHighLevel", &en_high_level_, kParamCore);
  rpyt.register_params(r);
  controller_pid.register_params(r);
  controller_mellinger.register_params(r);
  controller_indi.register_params(r);
  controller_brescianini.register_params(r);
  controller_lee.register_params(r);
  power.register_params(r);
  hlc.register_params(r);
  pm.register_params(r);
  estimator_complementary.register_params(r);
  estimator_kalman.register_params(r);
  estimator_ukf.register_params(r);
  supervisor.register_params(r);
  localization.register_params(r);
  // deck.bc*: 1 for the decks this drone mounts (a flow deck v2 only, for now), 0 for the rest.
  // Most drivers register theirs as core params; a few as plain ones.
  struct Deck {
    const char* name;
    bool core;
  };
  static const Deck kDecks[] = {
      {"bcACS37800", false}, {"bcAI", true},          {"bcActiveMarker", true},
      {"bcBuzzer", true},    {"bcCPPM", false},       {"bcCam", true},
      {"bcCamLink", false},  {"bcColorLedBot", true}, {"bcColorLedTop", true},
      {"bcDWM1000", true},   {"bcFlapperDeck", true}, {"bcFlow", true},
      {"bcFlow2", true},     {"bcGTGPS", false},      {"bcLedRing", true},
      {"bcLhTester", false}, {"bcLighthouse4", true}, {"bcLoadcell", false},
      {"bcLoco", true},      {"bcMultiranger", true}, {"bcOA", false},
      {"bcServo", true},     {"bcUSD", true},         {"bcZRanger", true},
      {"bcZRanger2", true},  {"cpxOverUART2", true}};
  for (const Deck& d : kDecks) {
    const std::string name = d.name;
    const bool mounted = (name == "bcFlow2" && flow_deck_) ||
                         (name == "bcMultiranger" && multiranger_) ||
                         (name == "bcZRanger2" && zranger_);
    r.add_param("deck", d.name, VarType::Uint8, mounted ? &deck_mounted_ : &deck_none_,
                static_cast<std::uint16_t>((d.core ? kParamCore : 0) | kParamReadOnly));
  }
  r.add_param("usd", "canLog", VarType::Uint8, &usd_can_log_, kParamCore | kParamReadOnly);
  r.add_param("usd", "logging", VarType::Uint8, &usd_logging_, kParamCore);
  r.add_param("led", "bitmask", VarType::Uint8, &led_bitmask_);
  r.add_param("ring", "effect", VarType::Uint8, &ring_effect_, kParamCore | kParamPersistent);
  r.add_param("ring", "neffect", VarType::Uint32, &ring_neffect_, kParamCore | kParamReadOnly);
  r.add_param("ring", "solidRed", VarType::Uint8, &ring_solid_red_, kParamCore);
  r.add_param("ring", "solidGreen", VarType::Uint8, &ring_solid_green_, kParamCore);
  r.add_param("ring", "solidBlue", VarType::Uint8, &ring_solid_blue_, kParamCore);
  r.add_param("ring", "headlightEnable", VarType::Uint8, &ring_headlight_, kParamCore);
  r.add_param("ring", "emptyCharge", VarType::Float, &ring_empty_charge_, kParamCore);
  r.add_param("ring", "fullCharge", VarType::Float, &ring_full_charge_, kParamCore);
  r.add_param("ring", "fadeColor", VarType::Uint32, &ring_fade_color_, kParamCore);
  r.add_param("ring", "fadeTime", VarType::Float, &ring_fade_time_, kParamCore);
  r.log_float("ring", "fadeTime", &ring_fade_time_log_);
  absent_hardware.register_params(r);
  r.add_param("firmware", "revision0", VarType::Uint32, &fw_revision0_,
              kParamCore | kParamReadOnly);
  r.add_param("firmware", "revision1", VarType::Uint16, &fw_revision1_,
              kParamCore | kParamReadOnly);
  r.add_param("firmware", "modified", VarType::Uint8, &fw_modified_, kParamCore | kParamReadOnly);

  const char* g = "stateEstimate";
  r.log_float(g, "x", &state.position.x);
  r.log_float(g, "y", &state.position.y);
  r.log_float(g, "z", &state.position.z);
  r.log_float(g, "vx", &state.velocity.x);
  r.log_float(g, "vy", &state.velocity.y);
  r.log_float(g, "vz", &state.velocity.z);
  r.log_float(g, "ax", &state.acc.x);
  r.log_float(g, "ay", &state.acc.y);
  r.log_float(g, "az", &state.acc.z);
  r.log_float(g, "roll", &state.attitude.roll);
  r.log_float(g, "pitch", &state.attitude.pitch);
  r.log_float(g, "yaw", &state.attitude.yaw);
  r.log_float(g, "qx", &state.attitudeQuaternion.x);
  r.log_float(g, "qy", &state.attitudeQuaternion.y);
  r.log_float(g, "qz", &state.attitudeQuaternion.z);
  r.log_float(g, "qw", &state.attitudeQuaternion.w);

  g = "ctrltarget";
  r.log_float(g, "x", &setpoint.position.x);
  r.log_float(g, "y", &setpoint.position.y);
  r.log_float(g, "z", &setpoint.position.z);
  r.log_float(g, "vx", &setpoint.velocity.x);
  r.log_float(g, "vy", &setpoint.velocity.y);
  r.log_float(g, "vz", &setpoint.velocity.z);
  r.log_float(g, "ax", &setpoint.acceleration.x);
  r.log_float(g, "ay", &setpoint.acceleration.y);
  r.log_float(g, "az", &setpoint.acceleration.z);
  r.log_float(g, "roll", &setpoint.attitude.roll);
  r.log_float(g, "pitch", &setpoint.attitude.pitch);
  r.log_float(g, "yaw", &setpoint.attitude.yaw);
  r.log_float(g, "thrust", &setpoint.thrust);
  // stab_mode_t is one byte: the modes log as uint8.
  r.add_log(g, "mode_x", VarType::Uint8, &setpoint.mode.x);
  r.add_log(g, "mode_y", VarType::Uint8, &setpoint.mode.y);
  r.add_log(g, "mode_z", VarType::Uint8, &setpoint.mode.z);
  r.add_log(g, "mode_roll", VarType::Uint8, &setpoint.mode.roll);
  r.add_log(g, "mode_pitch", VarType::Uint8, &setpoint.mode.pitch);
  r.add_log(g, "mode_yaw", VarType::Uint8, &setpoint.mode.yaw);
  r.add_log(g, "mode_quat", VarType::Uint8, &setpoint.mode.quat);

  g = "stabilizer";
  r.log_float(g, "roll", &state.attitude.roll);
  r.log_float(g, "pitch", &state.attitude.pitch);
  r.log_float(g, "yaw", &state.attitude.yaw);
  r.log_float(g, "thrust", &control.thrust);
  r.log_float(g, "rtStab", stabilizer_rate_.rate_ptr())
      .describe("1/s", "Stabilizer loop runs per second (over 500 ms)");
  // The yaw command as stabilizer.c logs it: control.yaw, whose bytes in force/torque mode
  // (Brescianini, Lee) are half of torqueX (the union), as on the real firmware.
  r.add_log("controller", "ctr_yaw", VarType::Int16, &control.yaw)
      .describe("", "Yaw command of a legacy-output controller (meaningless otherwise)");
  r.log_float("estimator", "rtApnd", measurements.appended.rate_ptr())
      .describe("1/s", "Measurements queued for the estimator per second (over 1 s)");
  r.log_float("estimator", "rtRej", measurements.rejected.rate_ptr())
      .describe("1/s", "Measurements refused by the full estimator queue per second (over 1 s)");
  crtp_stats.register_logs(r);

  r.log_float("acc", "x", &sensors.acc.x);
  r.log_float("acc", "y", &sensors.acc.y);
  r.log_float("acc", "z", &sensors.acc.z);
  r.log_float("gyro", "x", &sensors.gyro.x);
  r.log_float("gyro", "y", &sensors.gyro.y);
  r.log_float("gyro", "z", &sensors.gyro.z);
  r.log_float("baro", "asl", &baro_asl_);
  r.log_float("baro", "temp", &baro_temp_c);
  r.log_float("baro", "pressure", &baro_pressure_mbar);
  // range.c's order: front, back, up, left, right (range_mm holds front, back, left, right, up).
  r.add_log("range", "front", VarType::Uint16, &range_mm[0]);
  r.add_log("range", "back", VarType::Uint16, &range_mm[1]);
  r.add_log("range", "up", VarType::Uint16, &range_mm[4]);
  r.add_log("range", "left", VarType::Uint16, &range_mm[2]);
  r.add_log("range", "right", VarType::Uint16, &range_mm[3]);
  r.add_log("range", "zrange", VarType::Uint16, &range_zrange_mm);
  r.add_param("motorPowerSet", "enable", VarType::Uint8, &motor_power_enable, kParamCore);
  static const char* const kMotorSet[] = {"m1", "m2", "m3", "m4"};
  for (int i = 0; i < 4; ++i)
    r.add_param("motorPowerSet", kMotorSet[i], VarType::Uint16, &motor_power_set[i], kParamCore);
  const char* gz = "stateEstimateZ";
  r.add_log(gz, "x", VarType::Int16, &state_z.x);
  r.add_log(gz, "y", VarType::Int16, &state_z.y);
  r.add_log(gz, "z", VarType::Int16, &state_z.z);
  r.add_log(gz, "vx", VarType::Int16, &state_z.vx);
  r.add_log(gz, "vy", VarType::Int16, &state_z.vy);
  r.add_log(gz, "vz", VarType::Int16, &state_z.vz);
  r.add_log(gz, "ax", VarType::Int16, &state_z.ax);
  r.add_log(gz, "ay", VarType::Int16, &state_z.ay);
  r.add_log(gz, "az", VarType::Int16, &state_z.az);
  r.add_log(gz, "quat", VarType::Uint32, &state_z.quat);
  r.add_log(gz, "rateRoll", VarType::Int16, &state_z.rateRoll);
  r.add_log(gz, "ratePitch", VarType::Int16, &state_z.ratePitch);
  r.add_log(gz, "rateYaw", VarType::Int16, &state_z.rateYaw);
  gz = "ctrltargetZ";
  r.add_log(gz, "x", VarType::Int16, &setpoint_z.x);
  r.add_log(gz, "y", VarType::Int16, &setpoint_z.y);
  r.add_log(gz, "z", VarType::Int16, &setpoint_z.z);
  r.add_log(gz, "vx", VarType::Int16, &setpoint_z.vx);
  r.add_log(gz, "vy", VarType::Int16, &setpoint_z.vy);
  r.add_log(gz, "vz", VarType::Int16, &setpoint_z.vz);
  r.add_log(gz, "ax", VarType::Int16, &setpoint_z.ax);
  r.add_log(gz, "ay", VarType::Int16, &setpoint_z.ay);
  r.add_log(gz, "az", VarType::Int16, &setpoint_z.az);
  r.log_float("ext_pos", "X", &localization.x);
  r.log_float("ext_pos", "Y", &localization.y);
  r.log_float("ext_pos", "Z", &localization.z);

  static const char* const kMotor[] = {"m1", "m2", "m3", "m4"};
  static const char* const kMotorReq[] = {"m1req", "m2req", "m3req", "m4req"};
  for (int i = 0; i < 4; ++i) {
    r.add_log("motor", kMotor[i], VarType::Uint16, &motor_ratios[i]);
    r.add_log("motor", kMotorReq[i], VarType::Int32, &motor_requested[i]);
  }

  r.add_log("radio", "rssi", VarType::Uint8, &radio.rssi);
  r.add_log("radio", "isConnected", VarType::Uint8, &radio.isConnected);
  r.add_log("radio", "numRxBc", VarType::Uint16, &radio.numRxBc);
  r.add_log("radio", "numRxUc", VarType::Uint16, &radio.numRxUc);

  r.add_log("sys", "canfly", VarType::Uint8, &sys_canfly);
  r.add_log("sys", "isFlying", VarType::Uint8, &sys_isFlying);
  r.add_log("sys", "isTumbled", VarType::Uint8, &sys_isTumbled);
}

}  // namespace crazysim::fw
