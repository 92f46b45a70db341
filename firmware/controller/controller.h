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
  ControllerTypeOot,  // the out-of-tree controller (CONFIG_CONTROLLER_OOT)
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

// An out-of-tree controller with the real firmware's entry points
// (controllerOutOfTreeInit / Test / controllerOutOfTree), so existing ones port by
// renaming. `context` is passed back to each call: keep the controller's state there,
// not in file-level statics, since every simulated drone runs its own.
struct OutOfTreeController {
  void (*init)(void* context) = nullptr;
  bool (*test)(void* context) = nullptr;
  void (*update)(void* context, control_t* control, const setpoint_t* setpoint,
                 const sensorData_t* sensors, const state_t* state, std::uint32_t tick) = nullptr;
  void* context = nullptr;
  const char* name = "OutOfTree";
};

// Adapts an OutOfTreeController to the controller table.
class ControllerOutOfTree final : public Controller {
 public:
  void install(const OutOfTreeController& c) { c_ = c; }
  bool installed() const { return c_.update != nullptr; }
  void init() override {
    if (c_.init) c_.init(c_.context);
  }
  bool test() override { return c_.test ? c_.test(c_.context) : installed(); }
  void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
              const state_t* state, std::uint32_t tick) override {
    if (c_.update) c_.update(c_.context, control, setpoint, sensors, state, tick);
  }
  const char* name() const override { return c_.name; }

 private:
  OutOfTreeController c_;
};

}  // namespace crazysim::fw
