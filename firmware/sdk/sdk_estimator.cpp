// estimator.h: the active estimator's type and name, and measurements from an app into
// the drone's measurement queue (the kinds crazysim's Kalman filter fuses).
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
  return &c->stack->estimator() == &c->stack->estimator_kalman ? StateEstimatorTypeKalman
                                                               : StateEstimatorTypeComplementary;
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

}  // extern "C"
