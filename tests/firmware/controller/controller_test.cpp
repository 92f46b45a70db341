#include "firmware/controller/controller.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"

namespace crazysim::fw {
namespace {

// An out-of-tree controller written against the real entry points: a constant thrust.
struct MyOot {
  int inits = 0;
  int updates = 0;
  static void init(void* c) { ++static_cast<MyOot*>(c)->inits; }
  static bool test(void*) { return true; }
  static void update(void* c, control_t* control, const setpoint_t* setpoint,
                     const sensorData_t* sensors, const state_t* state, std::uint32_t tick) {
    ++static_cast<MyOot*>(c)->updates;
    control->controlMode = controlModeLegacy;
    control->thrust = 20000;
    control->roll = control->pitch = control->yaw = 0;
  }
};

TEST(ControllerTable, OutOfTreeControllerSelectedByParam) {
  Crazyflie cf{PlatformConfig{}};
  MyOot mine;
  OutOfTreeController oot;
  oot.init = &MyOot::init;
  oot.test = &MyOot::test;
  oot.update = &MyOot::update;
  oot.context = &mine;
  oot.name = "MyOot";
  cf.set_out_of_tree_controller(oot);
  EXPECT_STREQ(cf.stack().controller().name(), "PID");
  ASSERT_TRUE(cf.set_param("stabilizer.controller", 6));
  SensorInput in;
  for (int i = 0; i < 200; ++i) cf.tick(in);  // ready to fly from step 160
  EXPECT_STREQ(cf.stack().controller().name(), "MyOot");
  EXPECT_EQ(mine.inits, 1);
  EXPECT_EQ(mine.updates, 200);
  EXPECT_GT(cf.motor_pwm()[0], 0);  // its thrust reaches the motors (supervisor allows)
  ASSERT_TRUE(cf.set_param("stabilizer.controller", 0));  // auto = PID
  cf.tick(in);
  EXPECT_STREQ(cf.stack().controller().name(), "PID");
  EXPECT_EQ(*cf.param("stabilizer.controller"), 1);  // reads back what runs
}

// stabilizer.controller as the real stabilizer and controllerInit treat it: each known
// value selects its controller (reset on change); 0 is the default, PID; an unknown value
// (and 6 without an out-of-tree controller) changes nothing and reads back the one running.
TEST(ControllerTable, SelectsEveryRealControllerAndIgnoresUnknownValues) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  cf.tick(in);
  EXPECT_STREQ(cf.stack().controller().name(), "PID");
  const char* names[] = {"", "PID", "Mellinger", "INDI", "Brescianini", "Lee"};
  for (int c : {2, 3, 4, 5, 1, 5, 4, 3, 2}) {
    ASSERT_TRUE(cf.set_param("stabilizer.controller", c));
    cf.tick(in);
    EXPECT_STREQ(cf.stack().controller().name(), names[c]);
    EXPECT_EQ(*cf.param("stabilizer.controller"), c);
  }
  ASSERT_TRUE(cf.set_param("stabilizer.controller", 5));
  cf.tick(in);
  for (int unknown : {6, 7, 200}) {
    ASSERT_TRUE(cf.set_param("stabilizer.controller", unknown));
    cf.tick(in);
    EXPECT_STREQ(cf.stack().controller().name(), "Lee") << unknown;
    EXPECT_EQ(*cf.param("stabilizer.controller"), 5) << unknown;
  }
  ASSERT_TRUE(cf.set_param("stabilizer.controller", 0));
  cf.tick(in);
  EXPECT_STREQ(cf.stack().controller().name(), "PID");
  EXPECT_EQ(*cf.param("stabilizer.controller"), 1);
}

}  // namespace
}  // namespace crazysim::fw
