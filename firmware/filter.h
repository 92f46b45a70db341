// Second-order Butterworth low-pass (the firmware's lpf2p), used on PID D terms.
#pragma once

#include <cmath>

namespace crazysim::fw {

class Lpf2p {
 public:
  // Sets the cutoff for a filter run at `sample_hz`; clears the history.
  void init(float sample_hz, float cutoff_hz) {
    if (cutoff_hz <= 0.0f || sample_hz <= 0.0f) {
      b0_ = 1.0f, b1_ = b2_ = a1_ = a2_ = 0.0f;
    } else {
      const float fr = sample_hz / cutoff_hz;
      const float ohm = std::tan(3.14159265f / fr);
      const float k = 2.0f * std::cos(3.14159265f / 4.0f) * ohm;
      const float c = 1.0f + k + ohm * ohm;
      b0_ = ohm * ohm / c;
      b1_ = 2.0f * b0_;
      b2_ = b0_;
      a1_ = 2.0f * (ohm * ohm - 1.0f) / c;
      a2_ = (1.0f - k + ohm * ohm) / c;
    }
    reset();
  }
  void reset() { d1_ = d2_ = 0.0f; }
  float apply(float sample) {
    float d0 = sample - d1_ * a1_ - d2_ * a2_;
    if (!std::isfinite(d0)) d0 = sample;
    const float out = d0 * b0_ + d1_ * b1_ + d2_ * b2_;
    d2_ = d1_;
    d1_ = d0;
    return out;
  }

 private:
  float b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  float d1_ = 0, d2_ = 0;
};

}  // namespace crazysim::fw
