// Mahony quaternion filter (sensfusion6.c): gyro integration with proportional and
// integral feedback from the accelerometer's gravity direction. Gyro in deg/s, acc in g.
#pragma once

#include <cstdint>

namespace crazysim::fw {

class Registry;

class Sensfusion6 {
 public:
  void init();
  // One update over dt seconds.
  void update_q(float gx, float gy, float gz, float ax, float ay, float az, float dt);
  // Roll, pitch (legacy sign), yaw in degrees.
  void euler_rpy(float* roll, float* pitch, float* yaw) const;
  void quaternion(float* qx, float* qy, float* qz, float* qw) const;
  // Vertical acceleration without gravity (g): acc . gravity - the first sample's value.
  float acc_z_without_gravity(float ax, float ay, float az) const;
  void register_params(Registry& r);

  float twoKp = 0.8f;    // 2 * proportional gain (sensfusion6.kp)
  float twoKi = 0.002f;  // 2 * integral gain (sensfusion6.ki)
  float baseZacc = 1.0f;

 private:
  float acc_z(float ax, float ay, float az) const {
    return ax * grav_x_ + ay * grav_y_ + az * grav_z_;
  }
  float qw_ = 1, qx_ = 0, qy_ = 0, qz_ = 0;
  float int_fb_x_ = 0, int_fb_y_ = 0, int_fb_z_ = 0;
  float grav_x_ = 0, grav_y_ = 0, grav_z_ = 1;
  bool calibrated_ = false;
  std::uint8_t is_init_ = 1, calibrated_log_ = 0;  // sensfusion6.isInit, .isCalibrated
};

}  // namespace crazysim::fw
