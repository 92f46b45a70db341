// The firmware's low-pass filters (filter.h): lpf2p, used on PID D terms, and the
// second-order low-pass of the INDI controllers (init_butterworth_2_low_pass).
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

// A second-order low-pass by the bilinear transform, with its input and output history
// exposed (the INDI controllers difference o[0] - o[1] and log o[0]); the real
// SecondOrderLowPass. Butterworth when Q = 1/sqrt(2).
struct SecondOrderLowPass {
  float a[2] = {0, 0};  // denominator
  float b[2] = {0, 0};  // numerator
  float i[2] = {0, 0};  // inputs, newest first
  float o[2] = {0, 0};  // outputs, newest first

  // tau: time constant (s), sample_time: period (s), value: the history's start.
  void init(float tau, float q, float sample_time, float value) {
    const float k = std::tan(sample_time / (2.0f * tau));
    const float poly = k * k + k / q + 1.0f;
    a[0] = 2.0f * (k * k - 1.0f) / poly;
    a[1] = (k * k - k / q + 1.0f) / poly;
    b[0] = k * k / poly;
    b[1] = 2.0f * b[0];
    i[0] = i[1] = o[0] = o[1] = value;
  }
  void init_butterworth(float tau, float sample_time, float value) {
    init(tau, 0.7071f, sample_time, value);
  }
  float update(float value) {
    const float out = b[0] * value + b[1] * i[0] + b[0] * i[1] - a[0] * o[0] - a[1] * o[1];
    i[1] = i[0];
    i[0] = value;
    o[1] = o[0];
    o[0] = out;
    return out;
  }
};

}  // namespace crazysim::fw
