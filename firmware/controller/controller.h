// The controller seam, shaped like the real firmware's controller table and its
// out-of-tree API: init / test / update / name over setpoint, sensors, state, control.
#pragma once

#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

// Values of `stabilizer.controller`.
enum ControllerType : std::uint8_t {
  ControllerTypeAutoSelect = 0,
  ControllerTypePID,
  ControllerTypeMellinger,
  ControllerTypeINDI,
  ControllerTypeBrescianini,
  ControllerTypeLee,
  ControllerType_COUNT,
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Resets the controller's state and gains-derived values (controllerXInit).
  virtual void init() = 0;
  // True when the controller is ready (controllerXTest).
  virtual bool test() = 0;
  // One 1 kHz call; the controller runs its own rate divisions on `tick`. The setpoint
  // is mutable as in the real firmware (the PID position loop writes its velocities).
  virtual void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
                      const state_t* state, std::uint32_t tick) = 0;
  virtual const char* name() const = 0;
};

}  // namespace crazysim::fw
