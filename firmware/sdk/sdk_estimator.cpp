// estimator.h: the active estimator's type and name, measurements from an app into the
// drone's measurement queue (the kinds crazysim's Kalman filter fuses), and, for an
// out-of-tree estimator, estimatorDequeue: the tick's IMU sample, then the queue.
#include "estimator.h"
#include "firmware/estimator/measurements.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"

using crazysim::fw::Measurement;
using crazysim::fw::sdk::current;

extern "C" {

StateEstimatorType stateEstimatorGetType(void) {
  auto* c = current();
  if (c == nullptr || c->stack == nullptr) return StateEstimatorTypeAutoSelect;
  const crazysim::fw::Estimator* e = &c->stack->estimator();
  if (e == &c->stack->estimator_kalman) return StateEstimatorTypeKalman;
  if (e == &c->stack->estimator_oot) return static_cast<StateEstimatorType>(4);
  return StateEstimatorTypeComplementary;
}

const char* stateEstimatorGetName(void) {
  auto* c = current();
  return c && c->stack ? c->stack->estimator().name() : "";
}

void estimatorEnqueue(const measurement_t* m) {
  auto* c = current();
  if (c == nullptr || c->stack == nullptr || m == nullptr) return;
  Measurement out;
  out.timestamp_ms = c->stack->tick_count();
  switch (m->type) {
    case MeasurementTypePosition:
      out.type = crazysim::fw::MeasurementType::Position;
      for (int i = 0; i < 3; ++i) out.pos[i] = m->data.position.pos[i];
      out.std_dev = m->data.position.stdDev;
      break;
    case MeasurementTypePose:
      out.type = crazysim::fw::MeasurementType::Pose;
      for (int i = 0; i < 3; ++i) out.pos[i] = m->data.pose.pos[i];
      out.quat[0] = m->data.pose.quat.x;
      out.quat[1] = m->data.pose.quat.y;
      out.quat[2] = m->data.pose.quat.z;
      out.quat[3] = m->data.pose.quat.w;
      out.std_dev = m->data.pose.stdDevPos;
      out.std_dev_quat = m->data.pose.stdDevQuat;
      break;
    case MeasurementTypeTOF:
      out.type = crazysim::fw::MeasurementType::Tof;
      out.distance = m->data.tof.distance;
      out.std_dev = m->data.tof.stdDev;
      break;
    case MeasurementTypeAbsoluteHeight:
      out.type = crazysim::fw::MeasurementType::Height;
      out.distance = m->data.height.height;
      out.std_dev = m->data.height.stdDev;
      break;
    case MeasurementTypeFlow:
      out.type = crazysim::fw::MeasurementType::Flow;
      out.dpixel_x = m->data.flow.dpixelx;
      out.dpixel_y = m->data.flow.dpixely;
      out.dt = m->data.flow.dt;
      out.std_dev_flow = m->data.flow.stdDevX;
      break;
    default:
      return;  // not fused by crazysim's estimators: dropped
  }
  c->stack->measurements.push(out);
}

bool estimatorDequeue(measurement_t* m) {
  auto* c = current();
  if (c == nullptr || c->stack == nullptr || m == nullptr) return false;
  using Input = crazysim::fw::EstimatorOutOfTree::Input;
  Input in;
  if (!c->stack->estimator_oot.dequeue(&in)) return false;
  switch (in.kind) {
    case Input::Kind::Gyroscope:
      m->type = MeasurementTypeGyroscope;
      m->data.gyroscope.gyro.x = in.gyro_dps.x;
      m->data.gyroscope.gyro.y = in.gyro_dps.y;
      m->data.gyroscope.gyro.z = in.gyro_dps.z;
      return true;
    case Input::Kind::Acceleration:
      m->type = MeasurementTypeAcceleration;
      m->data.acceleration.acc.x = in.acc_g.x;
      m->data.acceleration.acc.y = in.acc_g.y;
      m->data.acceleration.acc.z = in.acc_g.z;
      return true;
    case Input::Kind::Barometer: {
      m->type = MeasurementTypeBarometer;
      const auto& b = c->stack->sensors.baro;
      m->data.barometer.baro.pressure = b.pressure;
      m->data.barometer.baro.temperature = b.temperature;
      m->data.barometer.baro.asl = in.baro_asl_m;
      return true;
    }
    case Input::Kind::Queued:
      break;
  }
  const Measurement& q = in.queued;
  switch (q.type) {
    case crazysim::fw::MeasurementType::Position:
      m->type = MeasurementTypePosition;
      for (int i = 0; i < 3; ++i) m->data.position.pos[i] = q.pos[i];
      m->data.position.stdDev = q.std_dev;
      break;
    case crazysim::fw::MeasurementType::Pose:
      m->type = MeasurementTypePose;
      for (int i = 0; i < 3; ++i) m->data.pose.pos[i] = q.pos[i];
      m->data.pose.quat.x = q.quat[0];
      m->data.pose.quat.y = q.quat[1];
      m->data.pose.quat.z = q.quat[2];
      m->data.pose.quat.w = q.quat[3];
      m->data.pose.stdDevPos = q.std_dev;
      m->data.pose.stdDevQuat = q.std_dev_quat;
      break;
    case crazysim::fw::MeasurementType::Tof:
      m->type = MeasurementTypeTOF;
      m->data.tof.distance = q.distance;
      m->data.tof.stdDev = q.std_dev;
      m->data.tof.timestamp = q.timestamp_ms;
      break;
    case crazysim::fw::MeasurementType::Height:
      m->type = MeasurementTypeAbsoluteHeight;
      m->data.height.height = q.distance;
      m->data.height.stdDev = q.std_dev;
      m->data.height.timestamp = q.timestamp_ms;
      break;
    case crazysim::fw::MeasurementType::Flow:
      m->type = MeasurementTypeFlow;
      m->data.flow.dpixelx = q.dpixel_x;
      m->data.flow.dpixely = q.dpixel_y;
      m->data.flow.dt = q.dt;
      m->data.flow.stdDevX = q.std_dev_flow;
      m->data.flow.stdDevY = q.std_dev_flow;
      m->data.flow.timestamp = q.timestamp_ms;
      break;
    case crazysim::fw::MeasurementType::Barometer:  // queued for the UKF only
      m->type = MeasurementTypeBarometer;
      m->data.barometer.baro.asl = q.distance;
      break;
    case crazysim::fw::MeasurementType::Yaw:
      m->type = MeasurementTypeYawError;
      m->data.yawError.yawError = q.distance;
      m->data.yawError.stdDev = q.std_dev;
      m->data.yawError.timestamp = q.timestamp_ms;
      break;
  }
  return true;
}

}  // extern "C"
