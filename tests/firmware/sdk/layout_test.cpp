// An app's setpoint_t, state_t, control_t... are the firmware's own structs: every size and
// offset of the SDK headers, compiled as C and as C++, equals firmware/stabilizer_types.h's.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "firmware/stabilizer_types.h"

extern "C" const std::size_t crazysim_sdk_layout_c[];
extern "C" const std::size_t crazysim_sdk_layout_c_count;
extern const std::size_t crazysim_sdk_layout_cxx[];
extern const std::size_t crazysim_sdk_layout_cxx_count;

namespace {

using namespace crazysim::fw;

#define SIZE(T) sizeof(T),
#define FIELD(T, M) offsetof(T, M),
const std::size_t firmware_layout[] = {
#include "tests/firmware/sdk/layout_fields.h"
};
#undef SIZE
#undef FIELD

#define SIZE(T) #T,
#define FIELD(T, M) #T "." #M,
const char* const layout_names[] = {
#include "tests/firmware/sdk/layout_fields.h"
};

constexpr std::size_t kCount = sizeof(firmware_layout) / sizeof(firmware_layout[0]);

TEST(SdkLayout, CAppSeesTheFirmwareStructs) {
  ASSERT_EQ(crazysim_sdk_layout_c_count, kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    EXPECT_EQ(crazysim_sdk_layout_c[i], firmware_layout[i]) << layout_names[i];
  }
}

TEST(SdkLayout, CxxAppSeesTheFirmwareStructs) {
  ASSERT_EQ(crazysim_sdk_layout_cxx_count, kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    EXPECT_EQ(crazysim_sdk_layout_cxx[i], firmware_layout[i]) << layout_names[i];
  }
}

TEST(SdkLayout, TheRealFirmwaresSizes) {
  // What the Crazyflie's own build gives (one-byte enums): a quaternion without timestamp,
  // a 20-byte control_t whose modes share 16 bytes.
  EXPECT_EQ(sizeof(quaternion_t), 16u);
  EXPECT_EQ(sizeof(control_t), 20u);
  EXPECT_EQ(offsetof(control_t, controlMode), 16u);
  EXPECT_EQ(offsetof(control_t, thrust), 8u);
  EXPECT_EQ(offsetof(control_t, torqueY), 8u);
  EXPECT_EQ(sizeof(stab_mode_t), 1u);
  EXPECT_EQ(offsetof(setpoint_t, velocity_body), 4u + 16 + 16 + 16 + 4 + 16 * 4);
}

}  // namespace
