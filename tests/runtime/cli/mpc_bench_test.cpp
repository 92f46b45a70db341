#include "runtime/cli/mpc_bench.h"

#include <gtest/gtest.h>

#include "tests/runtime/ground/mpc/mpc_fixture.h"

namespace crazysim::rt::mpc {
namespace {

using testing::hover_at;
using testing::lemniscate;

TEST(MpcBench, ClosedLoopOnItsOwnModelConvergesToTheReference) {
  MpcConfig c;
  State x0 = hover_at(0.3, -0.2, 0.8);  // 0.4 m off the start of the lemniscate
  const ModelLoopResult r = fly_on_model(c, lemniscate(), x0, 20, 100);
  EXPECT_EQ(r.failed_solves, 0);
  EXPECT_GT(r.error_m.front(), 0.3);
  EXPECT_LT(r.error_m[300], 0.02);  // within 3 s
  EXPECT_LT(r.max_error_m, 0.02);   // second half
  EXPECT_LT(r.rms_error_m, 0.01);
}

}  // namespace
}  // namespace crazysim::rt::mpc
