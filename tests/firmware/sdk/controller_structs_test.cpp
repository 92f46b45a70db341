// The SDK's caller-owned controllerMellinger_t and controllerLee_t (the real headers'
// structs, field for field) and the functions over them: Init copies the drone's instance
// (here, without an app's drone, the defaults) and clears the integrators; a call runs the
// same controller as crazysim's own on the struct's state.
#include <gtest/gtest.h>

#include <cstddef>

#include "firmware/controller/controller_lee.h"
#include "firmware/controller/controller_mellinger.h"
#include "firmware/sdk/include/controller_lee.h"
#include "firmware/sdk/include/controller_mellinger.h"

namespace {

// The sizes and offsets the release's own headers give (measured by compiling them with
// the host's GCC: 160, 72, 88, 116; 248, 32, 176 bytes).
TEST(SdkControllerStructs, TheRealLayouts) {
  // controller_mellinger.h: 29 floats, the desired z axis, 8 logged floats.
  EXPECT_EQ(sizeof(controllerMellinger_t), 40 * sizeof(float));
  EXPECT_EQ(offsetof(controllerMellinger_t, kd_omega_rp), 18 * sizeof(float));
  EXPECT_EQ(offsetof(controllerMellinger_t, prev_omega_roll), 22 * sizeof(float));
  EXPECT_EQ(offsetof(controllerMellinger_t, z_axis_desired), 29 * sizeof(float));
  // controller_lee.h: 16 vectors, 5 floats and the desired rotation.
  EXPECT_EQ(sizeof(controllerLee_t), 62 * sizeof(float));
  EXPECT_EQ(offsetof(controllerLee_t, Kpos_P_limit), 8 * sizeof(float));
  EXPECT_EQ(offsetof(controllerLee_t, R_des), 44 * sizeof(float));
}

TEST(SdkControllerStructs, MellingerOnTheCallersStruct) {
  controllerMellinger_t self;
  controllerMellingerInit(&self);
  EXPECT_FLOAT_EQ(self.kp_xy, 0.4f);
  EXPECT_FLOAT_EQ(self.massThrust, 132000.0f);
  EXPECT_EQ(self.i_error_m_z, 0.0f);
  crazysim::fw::ControllerMellinger mine;
  mine.init();
  setpoint_t sp{};
  sp.mode.x = sp.mode.y = sp.mode.z = sp.mode.yaw = modeAbs;
  sp.position.z = 1.0f;
  sp.position.x = 0.2f;
  state_t st{};
  st.attitudeQuaternion.w = 1;
  sensorData_t se{};
  crazysim::fw::setpoint_t msp{};
  msp.mode.x = msp.mode.y = msp.mode.z = msp.mode.yaw = crazysim::fw::modeAbs;
  msp.position.z = 1.0f;
  msp.position.x = 0.2f;
  crazysim::fw::state_t mst;
  crazysim::fw::sensorData_t mse;
  for (std::uint32_t tick = 1; tick <= 40; ++tick) {
    se.gyro.x = mse.gyro.x = 0.5f * tick;
    control_t c{};
    crazysim::fw::control_t mc;
    controllerMellinger(&self, &c, &sp, &se, &st, tick);
    mine.update(&mc, &msp, &mse, &mst, tick);
    ASSERT_EQ(c.thrust, mc.thrust) << tick;
    ASSERT_EQ(c.roll, mc.roll) << tick;
    ASSERT_EQ(c.pitch, mc.pitch) << tick;
  }
  EXPECT_EQ(self.prev_omega_roll, mine.prev_omega_roll);
  EXPECT_EQ(self.i_error_x, mine.i_err_x);
  EXPECT_NE(self.i_error_x, 0.0f);
  EXPECT_EQ(self.z_axis_desired.x, mine.zdx);
}

TEST(SdkControllerStructs, LeeOnTheCallersStruct) {
  controllerLee_t self;
  controllerLeeInit(&self);
  EXPECT_FLOAT_EQ(self.Kpos_P.x, 7.0f);
  EXPECT_FLOAT_EQ(self.KR.z, 0.008f);
  crazysim::fw::ControllerLee mine(0.029f, 4 * 0.12f);
  mine.init();
  setpoint_t sp{};
  sp.mode.x = sp.mode.y = sp.mode.z = sp.mode.yaw = modeAbs;
  sp.position.z = 1.0f;
  sp.position.y = -0.3f;
  state_t st{};
  st.attitudeQuaternion.w = 1;
  sensorData_t se{};
  crazysim::fw::setpoint_t msp{};
  msp.mode.x = msp.mode.y = msp.mode.z = msp.mode.yaw = crazysim::fw::modeAbs;
  msp.position.z = 1.0f;
  msp.position.y = -0.3f;
  crazysim::fw::state_t mst;
  crazysim::fw::sensorData_t mse;
  for (std::uint32_t tick = 1; tick <= 40; ++tick) {
    control_t c{};
    crazysim::fw::control_t mc;
    controllerLee(&self, &c, &sp, &se, &st, tick);
    mine.update(&mc, &msp, &mse, &mst, tick);
    ASSERT_EQ(c.thrustSi, mc.thrustSi) << tick;
    ASSERT_EQ(c.torqueX, mc.torqueX) << tick;
  }
  EXPECT_EQ(self.i_error_pos.y, mine.i_error_pos.y);
  controllerLeeReset(&self);
  EXPECT_EQ(self.i_error_pos.y, 0.0f);
}

}  // namespace
