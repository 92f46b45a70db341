// Hostile packets, service by service: every field a service uses to index an array or a
// memory (op types, variable and block ids, trajectory ids and offsets, memory addresses and
// lengths, queue counts) is taken at its worst, and the service must answer within its real
// range and keep working. Issue 23's five datagrams that crashed `serve` are the first test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "firmware/crtp/platform_service.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::Pack;
using testing::payload;

constexpr std::uint8_t kENOENTv = 2, kE2BIGv = 7, kENOMEMv = 12, kEINVALv = 22;

std::uint16_t log_id(Crazyflie& cf, const char* name) {
  return static_cast<std::uint16_t>(cf.stack().registry.find_log(name));
}

// The one answer of a log control command: [cmd, block, error].
std::uint8_t log_control(Crazyflie& cf, const Pack& pk) {
  const auto r = exchange(cf, pk.to(CrtpPort::Log, LogService::kControl));
  EXPECT_EQ(r.size(), 1u);
  if (r.size() != 1) return 0xFF;
  EXPECT_EQ(r[0].size, 3);
  EXPECT_EQ(r[0].data[0], pk.b[0]);
  return r[0].data[2];
}

// An append of `n` ops of the raw type byte `type`, each naming variable `var`.
Pack append_ops(std::uint8_t cmd, std::uint8_t block, std::uint8_t type, std::uint16_t var, int n) {
  Pack pk;
  pk.u8(cmd).u8(block);
  for (int i = 0; i < n; ++i) pk.u8(type).u16(var);
  return pk;
}

// The data packets of block `block` over `ms` ticks.
std::vector<CrtpPacket> log_data(Crazyflie& cf, std::uint8_t block, int ms) {
  std::vector<CrtpPacket> data;
  SensorInput in;
  for (int i = 0; i < ms; ++i) {
    cf.outbox().clear();
    cf.tick(in);
    for (const auto& p : cf.outbox()) {
      EXPECT_LE(p.size, kCrtpMaxPayload);
      if (p.port() == 5 && p.channel() == LogService::kData && p.data[0] == block)
        data.push_back(p);
    }
  }
  cf.outbox().clear();
  return data;
}

// Whether the drone still answers: a link echo and the log TOC info.
void expect_still_answers(Crazyflie& cf) {
  const auto echo = exchange(cf, Pack().u8(0x5A).to(CrtpPort::Link, 0));
  ASSERT_EQ(echo.size(), 1u);
  EXPECT_EQ(payload(echo[0]), (std::vector<std::uint8_t>{0x5A}));
  const auto info = exchange(cf, Pack().u8(3).to(CrtpPort::Log, 0));
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].size, 9);
}

// Every first byte on every channel of `port`, at a few sizes, the rest 0xFF (the largest
// ids, addresses and counts): every answer fits a CRTP packet and the drone still answers.
void sweep_port(Crazyflie& cf, CrtpPort port) {
  testing::ToyQuad quad;
  for (std::uint8_t ch = 0; ch < 4; ++ch) {
    for (int first = 0; first < 256; ++first) {
      for (int size : {0, 1, 2, 3, 4, 7, 8, 12, 29, 30}) {
        CrtpPacket p;
        p.header = static_cast<std::uint8_t>((static_cast<std::uint8_t>(port) << 4) | 0x0C | ch);
        p.size = static_cast<std::uint8_t>(size);
        p.data.fill(0xFF);
        p.data[0] = static_cast<std::uint8_t>(first);
        cf.outbox().clear();
        cf.receive(p);
        for (const auto& out : cf.outbox()) ASSERT_LE(out.size, kCrtpMaxPayload);
      }
      if (first % 64 == 0) testing::fly(cf, quad, 1);
    }
  }
  cf.outbox().clear();
  expect_still_answers(cf);
}

TEST(HostileLog, TheFiveDatagramsOfIssue23AreRefusedAndCounted) {
  Crazyflie cf{PlatformConfig{}};
  const std::uint16_t var = log_id(cf, "pm.vbat");
  // reset, create block 1 (no variables), three appends of 9 type-0 ops each.
  EXPECT_EQ(log_control(cf, Pack().u8(LogService::kReset)), 0);
  EXPECT_EQ(log_control(cf, Pack().u8(LogService::kCreateBlockV2).u8(1)), 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 1, 0x00, var, 9)), kEINVALv);
  }
  EXPECT_EQ(cf.stack().log_service.op_count(), 0);
  EXPECT_EQ(cf.stack().log_service.malformed_ops(), 3u);
  // The block is intact and usable: a float added, started, and sent with 4 bytes of data.
  EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 1, LogService::kFloat, var, 1)),
            0);
  EXPECT_EQ(log_control(cf, Pack().u8(LogService::kStartBlockV2).u8(1).u16(10)), 0);
  const auto data = log_data(cf, 1, 25);
  ASSERT_EQ(data.size(), 2u);
  EXPECT_EQ(data[0].size, 4 + 4);
}

TEST(HostileLog, EveryTypeOutsideTheEightLogTypesIsRefused) {
  Crazyflie cf{PlatformConfig{}};
  const std::uint16_t var = log_id(cf, "pm.vbat");
  ASSERT_EQ(log_control(cf, Pack().u8(LogService::kCreateBlockV2).u8(2)), 0);
  std::uint32_t refused = 0;
  for (int high = 0; high < 16; ++high) {
    for (int low : {0, 9, 10, 11, 12, 13, 14, 15}) {
      const auto type = static_cast<std::uint8_t>(high << 4 | low);
      // Many of them in one packet and in a create: never an op, whatever the count.
      EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 2, type, var, 9)), kEINVALv);
      EXPECT_EQ(log_control(cf, append_ops(LogService::kCreateBlockV2, 3, type, var, 9)), kEINVALv);
      EXPECT_EQ(log_control(cf, Pack().u8(LogService::kDeleteBlock).u8(3)), 0);
      refused += 2;
    }
  }
  EXPECT_EQ(cf.stack().log_service.op_count(), 0);
  EXPECT_EQ(cf.stack().log_service.malformed_ops(), refused);
  // A valid op after refused ones in the same packet is not reached; before them it stays.
  Pack mixed = append_ops(LogService::kAppendBlockV2, 2, LogService::kU8, var, 2);
  mixed.u8(0x0F).u16(var).u8(LogService::kU8).u16(var);
  EXPECT_EQ(log_control(cf, mixed), kEINVALv);
  EXPECT_EQ(cf.stack().log_service.op_count(), 2);
  // The high nibble (a memory variable's storage type) is ignored for a TOC variable, as
  // log.c masks it: a valid low nibble is accepted.
  EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 2, 0xF1, var, 1)), 0);
  EXPECT_EQ(cf.stack().log_service.op_count(), 3);
}

TEST(HostileLog, TheBlockBudgetThePoolAndTheIdsAnswerAsLogC) {
  Crazyflie cf{PlatformConfig{}};
  const std::uint16_t var = log_id(cf, "pm.vbat");
  // 26 one-byte ops fill a block; the 27th is E2BIG, and so is a 2-byte op.
  ASSERT_EQ(log_control(cf, append_ops(LogService::kCreateBlockV2, 1, LogService::kU8, var, 9)), 0);
  ASSERT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 1, LogService::kI8, var, 9)), 0);
  EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 1, LogService::kU8, var, 9)),
            kE2BIGv);  // 8 of the 9 fit
  EXPECT_EQ(cf.stack().log_service.op_count(), 26);
  EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 1, LogService::kU8, var, 1)),
            kE2BIGv);
  EXPECT_EQ(log_control(cf, append_ops(LogService::kAppendBlockV2, 1, LogService::kU16, var, 1)),
            kE2BIGv);
  EXPECT_EQ(cf.stack().log_service.op_count(), 26);
  // Its data packet is exactly 4 + 26 bytes.
  ASSERT_EQ(log_control(cf, Pack().u8(LogService::kStartBlockV2).u8(1).u16(5)), 0);
  const auto data = log_data(cf, 1, 6);
  ASSERT_FALSE(data.empty());
  EXPECT_EQ(data[0].size, kCrtpMaxPayload);
  // The pool of 128 ops: 4 more full blocks reach 130 > 128, so the last gets ENOMEM.
  for (std::uint8_t b = 2; b <= 5; ++b) {
    std::uint8_t err = 0;
    err = log_control(cf, append_ops(LogService::kCreateBlockV2, b, LogService::kU8, var, 9));
    if (err == 0)
      err = log_control(cf, append_ops(LogService::kAppendBlockV2, b, LogService::kU8, var, 9));
    if (err == 0)
      err = log_control(cf, append_ops(LogService::kAppendBlockV2, b, LogService::kU8, var, 8));
    EXPECT_EQ(err, b < 5 ? 0 : kENOMEMv) << "block " << int{b};
  }
  EXPECT_EQ(cf.stack().log_service.op_count(), LogService::kMaxOps);
  // Unknown variables (the last id + 1, 0xFFFF's raw memory) and unknown blocks: ENOENT.
  ASSERT_EQ(log_control(cf, Pack().u8(LogService::kReset)), 0);
  const auto n_logs = static_cast<std::uint16_t>(cf.stack().registry.logs().size());
  ASSERT_EQ(log_control(cf, Pack().u8(LogService::kCreateBlockV2).u8(7)), 0);
  for (std::uint16_t bad : {n_logs, static_cast<std::uint16_t>(0xFFFF)}) {
    EXPECT_EQ(
        log_control(cf, append_ops(LogService::kAppendBlockV2, 7, LogService::kFloat, bad, 1)),
        kENOENTv);
  }
  for (std::uint8_t cmd :
       {LogService::kAppendBlockV2, LogService::kDeleteBlock, LogService::kStartBlock,
        LogService::kStartBlockV2, LogService::kStopBlock}) {
    EXPECT_EQ(log_control(cf, Pack().u8(cmd).u8(0xFF).u8(LogService::kU8).u16(var)), kENOENTv);
  }
  // 16 blocks at most: the 17th is ENOMEM.
  for (int b = 8; b < 8 + 15; ++b) {
    EXPECT_EQ(
        log_control(cf, Pack().u8(LogService::kCreateBlockV2).u8(static_cast<std::uint8_t>(b))), 0);
  }
  EXPECT_EQ(log_control(cf, Pack().u8(LogService::kCreateBlockV2).u8(0xFE)), kENOMEMv);
  EXPECT_EQ(cf.stack().log_service.block_count(), LogService::kMaxBlocks);
}

TEST(HostileLog, EveryCommandAndSizeIsBounded) {
  Crazyflie cf{PlatformConfig{}};
  sweep_port(cf, CrtpPort::Log);
  EXPECT_LE(cf.stack().log_service.op_count(), LogService::kMaxOps);
  EXPECT_LE(cf.stack().log_service.block_count(), LogService::kMaxBlocks);
}

TEST(HostileParam, IdsTypesAndNamesOutOfRangeAreAnsweredNotUsed) {
  Crazyflie cf{PlatformConfig{}};
  const auto n = static_cast<std::uint16_t>(cf.stack().registry.params().size());
  const double ro_before = *cf.param("deck.bcFlow2");
  for (std::uint16_t id :
       {n, static_cast<std::uint16_t>(n + 1), static_cast<std::uint16_t>(0xFFFF)}) {
    auto r = exchange(cf, Pack().u8(2).u16(id).to(CrtpPort::Param, 0));  // TOC item
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].size, 1);
    r = exchange(cf, Pack().u16(id).to(CrtpPort::Param, 1));  // read
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].data[2], kENOENTv);
    r = exchange(cf, Pack().u16(id).u32(0xFFFFFFFF).u32(1).to(CrtpPort::Param, 2));  // write
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].size, 3);
    for (int misc = 0; misc < 256; ++misc) {
      r = exchange(cf, Pack().u8(static_cast<std::uint8_t>(misc)).u16(id).to(CrtpPort::Param, 3));
      for (const auto& out : r) EXPECT_LE(out.size, kCrtpMaxPayload);
    }
  }
  // Set by name without its terminators, with a wrong type, with a short value.
  CrtpPacket unterminated = Pack().u8(0).to(CrtpPort::Param, 3);
  unterminated.size = kCrtpMaxPayload;
  unterminated.data.fill('a');
  unterminated.data[0] = 0;
  EXPECT_TRUE(exchange(cf, unterminated).empty());
  auto r = exchange(cf, Pack().u8(0).str("deck").str("bcFlow2").u8(8).u8(1).to(CrtpPort::Param, 3));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].data[r[0].size - 1], 0);  // refused: read-only or wrong type
  r = exchange(cf, Pack().u8(0).str("stabilizer").str("estimator").u8(8).to(CrtpPort::Param, 3));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].data[r[0].size - 1], kEINVALv);  // no value bytes
  sweep_port(cf, CrtpPort::Param);
  EXPECT_EQ(*cf.param("deck.bcFlow2"), ro_before);
}

TEST(HostileMem, AddressesAndLengthsPastTheMemoryAreEio) {
  Crazyflie cf{PlatformConfig{}};
  constexpr std::uint8_t kEIOv = 5;
  struct Case {
    std::uint8_t id;
    std::uint32_t addr;
    std::uint8_t len;
  };
  for (const Case c :
       {Case{0, 0xFFFFFFFFu, 1}, Case{0, 0xFFFFFFF0u, 24}, Case{0, 4095, 2}, Case{0, 4096, 1},
        Case{0, 0, 25}, Case{0, 0, 255}, Case{1, 0, 1}, Case{0xFF, 0, 1}}) {
    auto r = exchange(cf, Pack().u8(c.id).u32(c.addr).u8(c.len).to(CrtpPort::Mem, 1));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].size, 6) << c.addr << " " << int{c.len};
    EXPECT_EQ(r[0].data[5], kEIOv);
  }
  // Writes that would end past 4096 bytes (or wrap the 32-bit address) touch nothing.
  const auto before = cf.stack().hlc.memory.bytes;
  for (std::uint32_t addr : {4096u - 24u, 4096u, 0xFFFFFFFFu, 0xFFFFFFE8u}) {
    Pack w;
    w.u8(0).u32(addr);
    for (int i = 0; i < 25; ++i) w.u8(0xAB);
    auto r = exchange(cf, w.to(CrtpPort::Mem, 2));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].data[5], kEIOv) << addr;
  }
  EXPECT_TRUE(cf.stack().hlc.memory.bytes == before);
  auto r = exchange(cf, Pack().u8(2).u8(0xFF).to(CrtpPort::Mem, 0));  // details of no memory
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].size, 2);
  sweep_port(cf, CrtpPort::Mem);
}

TEST(HostileLocalization, PartialEntriesAndNonFiniteValuesAreDropped) {
  Crazyflie cf{PlatformConfig{}};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  cf.receive(Pack().f(nan).f(inf).f(1).to(CrtpPort::Localization, 0));
  cf.receive(Pack().u8(8).f(nan).f(0).f(0).f(0).f(0).f(0).f(1).to(CrtpPort::Localization, 1));
  cf.receive(Pack().u8(8).f(1).f(2).to(CrtpPort::Localization, 1));  // short
  EXPECT_TRUE(std::isfinite(*cf.param("locSrv.extPosStdDev")));
  sweep_port(cf, CrtpPort::Localization);
  EXPECT_TRUE(std::isfinite(cf.stack().localization.x));
  EXPECT_TRUE(std::isfinite(cf.stack().localization.qw));
  EXPECT_TRUE(std::isfinite(cf.stack().state.position.z));
}

TEST(HostileHighLevelCommander, TrajectoryIdsAndOffsetsOutOfRangeAreRefused) {
  Crazyflie cf{PlatformConfig{}};
  auto hlc = [&](const Pack& pk) {
    const auto r = exchange(cf, pk.to(CrtpPort::HighLevelCommander, 0));
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? std::uint8_t{0xFF} : r[0].data[3];
  };
  constexpr std::uint8_t kDefine = 6, kStart2 = 13;
  // define: id 31 and 255 are past the 31 definitions; a poly4d past the memory is E2BIG.
  EXPECT_NE(hlc(Pack().u8(kDefine).u8(31).u8(1).u8(0).u32(0).u8(1)), 0);
  EXPECT_NE(hlc(Pack().u8(kDefine).u8(255).u8(1).u8(0).u32(0).u8(1)), 0);
  EXPECT_EQ(hlc(Pack().u8(kDefine).u8(0).u8(1).u8(0).u32(0xFFFFFFFF).u8(255)), kE2BIGv);
  EXPECT_EQ(hlc(Pack().u8(kDefine).u8(0).u8(1).u8(0).u32(4000).u8(1)), kE2BIGv);
  // A compressed trajectory at the last offsets (its reader is bounded by the memory).
  for (std::uint32_t off : {0xFFFFFFFFu, 4095u, 4096u}) {
    EXPECT_EQ(hlc(Pack().u8(kDefine).u8(1).u8(1).u8(1).u32(off).u8(255)), 0);
    hlc(Pack().u8(kStart2).u8(0).u8(0).u8(0).u8(0).u8(1).f(1));
  }
  // Starting ids past the definitions does nothing.
  for (std::uint8_t id : {31, 200, 255}) {
    EXPECT_EQ(hlc(Pack().u8(kStart2).u8(0).u8(0).u8(0).u8(0).u8(id).f(1)), 0);
  }
  testing::ToyQuad quad;
  testing::fly(cf, quad, 200);
  EXPECT_TRUE(std::isfinite(cf.stack().state.position.z));
  sweep_port(cf, CrtpPort::HighLevelCommander);
}

TEST(HostileAppChannel, AFloodKeepsTheQueueAtTenAndTheOverflowFlagged) {
  Crazyflie cf{PlatformConfig{}};
  CrtpPacket full = Pack().u8(1).to(CrtpPort::Platform, PlatformService::kAppChannel);
  full.size = kCrtpMaxPayload;
  full.data.fill(0xEE);
  for (int i = 0; i < 1000; ++i) cf.receive(full);
  AppChannel& ch = cf.stack().app_channel;
  EXPECT_EQ(ch.queued(), AppChannel::kQueueSize);
  EXPECT_TRUE(ch.has_overflow_occurred());
  // A reader with a small buffer gets at most its size; the rest of the packet is dropped.
  std::uint8_t small[4] = {};
  EXPECT_EQ(ch.receive(small, sizeof small), sizeof small);
  std::uint8_t big[64] = {};
  EXPECT_EQ(ch.receive(big, sizeof big), std::size_t{kCrtpMaxPayload});
  EXPECT_EQ(big[kCrtpMaxPayload], 0);
  // An app sending more than the MTU sends the MTU.
  std::vector<CrtpPacket> out;
  ch.send(big, sizeof big, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].size, kCrtpMaxPayload);
  sweep_port(cf, CrtpPort::Platform);
  EXPECT_EQ(ch.queued(), AppChannel::kQueueSize);
}

TEST(HostileSupervisorSetpointsAndLink, EveryCommandAndSizeIsBounded) {
  for (CrtpPort port : {CrtpPort::Supervisor, CrtpPort::Setpoint, CrtpPort::GenericSetpoint,
                        CrtpPort::Link, CrtpPort::Console, static_cast<CrtpPort>(10)}) {
    Crazyflie cf{PlatformConfig{}};
    sweep_port(cf, port);
    testing::ToyQuad quad;
    testing::fly(cf, quad, 20);
    EXPECT_TRUE(std::isfinite(cf.stack().state.position.z));
  }
}

}  // namespace
}  // namespace crazysim::fw
