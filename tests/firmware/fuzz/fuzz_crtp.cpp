// libFuzzer target over the simulated firmware's CRTP services: the input is a sequence
// of packets, each followed by a few ticks of flight; any bytes in, never a crash, a
// hang, a sanitizer report or a broken invariant of the services.
//
// Input format (tests/firmware/fuzz/crtp_seeds.h writes the same): repeated records
//   [control] [header] [payload: control & 0x1F bytes]
// control & 0x1F is the payload size 0..31 (31 is one past the radio's 30: the stack must
// drop it), control >> 5 the ticks (ms) flown after the packet (0..7). The target's
// FUZZ_PORTS (a list of CRTP ports) replaces the header's port by one of them, so that a
// target spends its time on one service; the link bits and channel stay as fuzzed.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"
#include "tests/firmware/fuzz/crtp_seeds.h"
#include "tests/firmware/toy_quad.h"

#ifndef FUZZ_PORTS
#define FUZZ_PORTS -1  // any port: the header as fuzzed
#endif

namespace {

using namespace crazysim::fw;

constexpr int kPorts[] = {FUZZ_PORTS};
constexpr int kMaxTicks = 400;  // flight per input, so that an input stays cheap

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_crtp: invariant broken: %s\n", what);
  std::abort();
}

std::uint8_t retarget(std::uint8_t header, std::uint8_t selector) {
  if (kPorts[0] < 0) return header;
  const int n = static_cast<int>(sizeof(kPorts) / sizeof(kPorts[0]));
  const int port = kPorts[selector % n];
  return static_cast<std::uint8_t>((port << 4) | (header & 0x0F));
}

}  // namespace

// CRAZYSIM_FUZZ_WRITE_SEEDS=DIR: writes the protocol-built seed corpus into DIR and exits.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("CRAZYSIM_FUZZ_WRITE_SEEDS")) {
    const int n = crazysim::fw::fuzz::write_crtp_seeds(dir);
    std::printf("fuzz_crtp: wrote %d seeds to %s\n", n, dir);
    std::exit(n > 0 ? 0 : 1);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;  // the estimator that takes port 6's positions
  Crazyflie cf{config};
  testing::ToyQuad quad;
  const double read_only_before = *cf.param("deck.bcFlow2");
  const std::size_t params_before = cf.stack().registry.params().size();
  const std::size_t logs_before = cf.stack().registry.logs().size();
  int ticks = 0;
  std::size_t at = 0;
  while (at + 2 <= size) {
    const std::uint8_t control = data[at];
    CrtpPacket p;
    p.header = retarget(data[at + 1], control);
    const std::size_t want = control & 0x1F;
    const std::size_t have = std::min(want, size - at - 2);
    p.size = static_cast<std::uint8_t>(want == 31 ? 31 : have);
    std::memcpy(p.data.data(), data + at + 2, std::min<std::size_t>(have, kCrtpMaxPayload));
    at += 2 + have;
    cf.receive(p);
    const int fly = std::min(control >> 5, kMaxTicks - ticks);
    if (fly > 0) {
      testing::fly(cf, quad, fly);
      ticks += fly;
    }
    for (const auto& out : cf.outbox()) {
      if (out.size > kCrtpMaxPayload) fail("an answer longer than 30 bytes");
    }
    cf.outbox().clear();
  }
  const Stack& s = cf.stack();
  if (s.log_service.block_count() > LogService::kMaxBlocks) fail("more log blocks than 16");
  if (s.log_service.op_count() > LogService::kMaxOps) fail("more log ops than 128");
  if (*cf.param("deck.bcFlow2") != read_only_before) fail("a read-only param changed");
  if (s.registry.params().size() != params_before || s.registry.logs().size() != logs_before) {
    fail("the TOC changed size");
  }
  // Still answering: a log reset is acknowledged, a block of pm.vbat is created, the param
  // TOC's info is its full 7 bytes.
  auto r = testing::exchange(cf, testing::Pack().u8(LogService::kReset).to(CrtpPort::Log, 1));
  if (r.size() != 1 || r[0].data[2] != 0) fail("the log service no longer resets");
  const auto vbat = static_cast<std::uint16_t>(s.registry.find_log("pm.vbat"));
  r = testing::exchange(cf, testing::Pack().u8(6).u8(9).u8(7).u16(vbat).to(CrtpPort::Log, 1));
  if (r.size() != 1 || r[0].data[2] != 0) fail("the log service no longer creates a block");
  r = testing::exchange(cf, testing::Pack().u8(3).to(CrtpPort::Param, 0));
  if (r.size() != 1 || r[0].size != 7) fail("the param TOC info is not 7 bytes");
  return 0;
}
