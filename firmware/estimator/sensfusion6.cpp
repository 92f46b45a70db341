#include "firmware/estimator/sensfusion6.h"

#include <cmath>

#include "firmware/math_util.h"
#include "firmware/registry.h"

namespace crazysim::fw {

void Sensfusion6::init() {
  qw_ = 1, qx_ = qy_ = qz_ = 0;
  int_fb_x_ = int_fb_y_ = int_fb_z_ = 0;
  grav_x_ = grav_y_ = 0, grav_z_ = 1;
  baseZacc = 1.0f;
  calibrated_ = false;
  calibrated_log_ = 0;
}

void Sensfusion6::update_q(float gx, float gy, float gz, float ax, float ay, float az, float dt) {
  gx = radians(gx);
  gy = radians(gy);
  gz = radians(gz);
  // Feedback only with a valid accelerometer sample (a zero vector cannot be normalised).
  if (!(ax == 0.0f && ay == 0.0f && az == 0.0f)) {
    const float n = 1.0f / std::sqrt(ax * ax + ay * ay + az * az);
    ax *= n, ay *= n, az *= n;
    // Half the estimated gravity direction.
    const float hvx = qx_ * qz_ - qw_ * qy_;
    const float hvy = qw_ * qx_ + qy_ * qz_;
    const float hvz = qw_ * qw_ - 0.5f + qz_ * qz_;
    // Error: cross product of measured and estimated gravity.
    const float hex = ay * hvz - az * hvy;
    const float hey = az * hvx - ax * hvz;
    const float hez = ax * hvy - ay * hvx;
    if (twoKi > 0.0f) {
      int_fb_x_ += twoKi * hex * dt;
      int_fb_y_ += twoKi * hey * dt;
      int_fb_z_ += twoKi * hez * dt;
      gx += int_fb_x_, gy += int_fb_y_, gz += int_fb_z_;
    } else {
      int_fb_x_ = int_fb_y_ = int_fb_z_ = 0;
    }
    gx += twoKp * hex, gy += twoKp * hey, gz += twoKp * hez;
  }
  gx *= 0.5f * dt, gy *= 0.5f * dt, gz *= 0.5f * dt;
  const float qa = qw_, qb = qx_, qc = qy_;
  qw_ += -qb * gx - qc * gy - qz_ * gz;
  qx_ += qa * gx + qc * gz - qz_ * gy;
  qy_ += qa * gy - qb * gz + qz_ * gx;
  qz_ += qa * gz + qb * gy - qc * gx;
  const float n = std::sqrt(qw_ * qw_ + qx_ * qx_ + qy_ * qy_ + qz_ * qz_);
  if (n > 0 && std::isfinite(n)) {
    qw_ /= n, qx_ /= n, qy_ /= n, qz_ /= n;
  } else {
    qw_ = 1, qx_ = qy_ = qz_ = 0;  // recover from a non-finite input
  }
  grav_x_ = 2.0f * (qx_ * qz_ - qw_ * qy_);
  grav_y_ = 2.0f * (qw_ * qx_ + qy_ * qz_);
  grav_z_ = qw_ * qw_ - qx_ * qx_ - qy_ * qy_ + qz_ * qz_;
  if (!calibrated_) {
    baseZacc = acc_z(ax, ay, az);
    calibrated_ = true;
    calibrated_log_ = 1;
  }
}

void Sensfusion6::euler_rpy(float* roll, float* pitch, float* yaw) const {
  const float gx = constrain(grav_x_, -1.0f, 1.0f);
  *yaw = degrees(
      std::atan2(2.0f * (qw_ * qz_ + qx_ * qy_), qw_ * qw_ + qx_ * qx_ - qy_ * qy_ - qz_ * qz_));
  *pitch = degrees(std::asin(gx));  // legacy sign
  *roll = degrees(std::atan2(grav_y_, grav_z_));
}

void Sensfusion6::quaternion(float* qx, float* qy, float* qz, float* qw) const {
  *qx = qx_, *qy = qy_, *qz = qz_, *qw = qw_;
}

float Sensfusion6::acc_z_without_gravity(float ax, float ay, float az) const {
  return acc_z(ax, ay, az) - baseZacc;
}

void Sensfusion6::register_params(Registry& r) {
  const char* g = "sensfusion6";
  r.param_float(g, "kp", &twoKp, kParamCore | kParamPersistent);
  r.param_float(g, "ki", &twoKi, kParamCore | kParamPersistent);
  r.param_float(g, "baseZacc", &baseZacc);
  r.log_float(g, "qw", &qw_);
  r.log_float(g, "qx", &qx_);
  r.log_float(g, "qy", &qy_);
  r.log_float(g, "qz", &qz_);
  r.log_float(g, "gravityX", &grav_x_);
  r.log_float(g, "gravityY", &grav_y_);
  r.log_float(g, "gravityZ", &grav_z_);
  r.log_float(g, "accZbase", &baseZacc);
  r.add_log(g, "isInit", VarType::Uint8, &is_init_);
  r.add_log(g, "isCalibrated", VarType::Uint8, &calibrated_log_);
}

}  // namespace crazysim::fw
