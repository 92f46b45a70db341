#include "firmware/crtp/param_service.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "firmware/registry.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::f32_at;
using testing::Pack;
using testing::payload;
using testing::u16_at;
using testing::u32_at;

int id_of(Crazyflie& cf, const char* name) { return cf.stack().registry.find_param(name); }

TEST(ParamToc, InfoV2AndItemsLikeCflibReadsThem) {
  Crazyflie cf{PlatformConfig{}};
  const auto& reg = cf.stack().registry;
  auto r = exchange(cf, Pack().u8(3).to(CrtpPort::Param, 0));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size, 7);
  EXPECT_EQ(r[0].data[0], 3);
  EXPECT_EQ(u16_at(r[0], 1), reg.params().size());
  EXPECT_EQ(u32_at(r[0], 3), reg.param_toc_crc());

  const int id = id_of(cf, "posCtlPid.thrustBase");
  ASSERT_GE(id, 0);
  r = exchange(cf, Pack().u8(2).u16(static_cast<std::uint16_t>(id)).to(CrtpPort::Param, 0));
  ASSERT_EQ(r.size(), 1u);
  std::vector<std::uint8_t> want = {2, static_cast<std::uint8_t>(id),
                                    static_cast<std::uint8_t>(id >> 8), 0x09 | 0x10};
  for (char c : std::string("posCtlPid")) want.push_back(static_cast<std::uint8_t>(c));
  want.push_back(0);
  for (char c : std::string("thrustBase")) want.push_back(static_cast<std::uint8_t>(c));
  want.push_back(0);
  EXPECT_EQ(payload(r[0]), want);

  r = exchange(cf, Pack().u8(2).u16(0xFFFF).to(CrtpPort::Param, 0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), std::vector<std::uint8_t>{2});  // out of range: 1 byte

  const int ro = id_of(cf, "deck.bcFlow2");
  r = exchange(cf, Pack().u8(2).u16(static_cast<std::uint16_t>(ro)).to(CrtpPort::Param, 0));
  EXPECT_EQ(r[0].data[3], 0x08 | 0x20 | 0x40);  // uint8, core, read-only
  const int pers = id_of(cf, "pm.lowVoltage");
  r = exchange(cf, Pack().u8(2).u16(static_cast<std::uint16_t>(pers)).to(CrtpPort::Param, 0));
  EXPECT_EQ(r[0].data[3], 0x06 | 0x10 | 0x20);  // float, extended (persistent), core
  // The v1 TOC commands: silence.
  EXPECT_TRUE(exchange(cf, Pack().u8(1).to(CrtpPort::Param, 0)).empty());
  const int fl = id_of(cf, "pid_rate.roll_kp");
  r = exchange(cf, Pack().u8(2).u16(static_cast<std::uint16_t>(fl)).to(CrtpPort::Param, 0));
  EXPECT_EQ(r[0].data[3], 0x06 | 0x10);  // float, persistent
}

TEST(ParamToc, CrcChangesWithTheToc) {
  Registry a, b;
  std::uint8_t x = 0;
  a.add_param("g", "x", VarType::Uint8, &x);
  b.add_param("g", "y", VarType::Uint8, &x);
  EXPECT_NE(a.param_toc_crc(), b.param_toc_crc());
  Registry c;
  c.add_param("g", "x", VarType::Uint8, &x);
  EXPECT_EQ(a.param_toc_crc(), c.param_toc_crc());
}

TEST(ParamReadWrite, ReadWriteEchoReadOnlySilenceUnknownId) {
  Crazyflie cf{PlatformConfig{}};
  const auto id = static_cast<std::uint16_t>(id_of(cf, "posCtlPid.thrustBase"));
  auto r = exchange(cf, Pack().u16(id).to(CrtpPort::Param, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{static_cast<std::uint8_t>(id),
                                                      static_cast<std::uint8_t>(id >> 8), 0,
                                                      36000 & 0xFF, 36000 >> 8}));
  const CrtpPacket w = Pack().u16(id).u16(38000).to(CrtpPort::Param, 2);
  r = exchange(cf, w);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), payload(w));  // echo
  EXPECT_EQ(*cf.param("posCtlPid.thrustBase"), 38000);

  const auto kp = static_cast<std::uint16_t>(id_of(cf, "pid_rate.roll_kp"));
  r = exchange(cf, Pack().u16(kp).f(123.5f).to(CrtpPort::Param, 2));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(*cf.param("pid_rate.roll_kp")), 123.5f);
  r = exchange(cf, Pack().u16(kp).to(CrtpPort::Param, 1));
  EXPECT_FLOAT_EQ(f32_at(r[0], 3), 123.5f);

  const auto ro = static_cast<std::uint16_t>(id_of(cf, "deck.bcFlow2"));
  EXPECT_TRUE(exchange(cf, Pack().u16(ro).u8(1).to(CrtpPort::Param, 2)).empty());
  EXPECT_EQ(*cf.param("deck.bcFlow2"), 0);

  r = exchange(cf, Pack().u16(0xFFF0).to(CrtpPort::Param, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0xF0, 0xFF, 2}));
  r = exchange(cf, Pack().u16(0xFFF0).u8(1).to(CrtpPort::Param, 2));
  ASSERT_EQ(r.size(), 1u);  // an unknown id: [id, PARAM_NOT_FOUND]
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0xF0, 0xFF, 2}));
  EXPECT_TRUE(exchange(cf, Pack().u16(id).u8(1).to(CrtpPort::Param, 2)).empty());  // too short
}

TEST(ParamMisc, SetByNameDefaultValueExtendedTypePush) {
  Crazyflie cf{PlatformConfig{}};
  auto r = exchange(
      cf,
      Pack().u8(0).str("posCtlPid").str("thrustBase").u8(0x09).u16(40000).to(CrtpPort::Param, 3));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].data[r[0].size - 1], 0);
  EXPECT_EQ(*cf.param("posCtlPid.thrustBase"), 40000);
  r = exchange(cf, Pack().u8(0).str("no").str("such").u8(0x08).u8(1).to(CrtpPort::Param, 3));
  EXPECT_EQ(r[0].data[r[0].size - 1], 2);  // ENOENT

  const auto id = static_cast<std::uint16_t>(id_of(cf, "posCtlPid.thrustBase"));
  const auto lo = static_cast<std::uint8_t>(id), hi = static_cast<std::uint8_t>(id >> 8);
  // Default value: v2 with its status byte, v1 without.
  r = exchange(cf, Pack().u8(8).u16(id).to(CrtpPort::Param, 3));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{8, lo, hi, 0, 36000 & 0xFF, 36000 >> 8}));
  r = exchange(cf, Pack().u8(6).u16(id).to(CrtpPort::Param, 3));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{6, lo, hi, 36000 & 0xFF, 36000 >> 8}));
  const auto ro = static_cast<std::uint16_t>(id_of(cf, "deck.bcFlow2"));
  r = exchange(cf, Pack().u8(8).u16(ro).to(CrtpPort::Param, 3));  // read-only: no default
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{8, static_cast<std::uint8_t>(ro),
                                                      static_cast<std::uint8_t>(ro >> 8), 2}));
  // Extended type: a param that is not persistent has none (ENOENT in v2, 2 in v1).
  const auto np = static_cast<std::uint16_t>(id_of(cf, "stabilizer.controller"));
  r = exchange(cf, Pack().u8(7).u16(np).to(CrtpPort::Param, 3));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{7, static_cast<std::uint8_t>(np),
                                                      static_cast<std::uint8_t>(np >> 8), 2}));
  const auto pers = static_cast<std::uint16_t>(id_of(cf, "pm.lowVoltage"));
  const auto plo = static_cast<std::uint8_t>(pers), phi = static_cast<std::uint8_t>(pers >> 8);
  r = exchange(cf, Pack().u8(7).u16(pers).to(CrtpPort::Param, 3));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{7, plo, phi, 0, 1}));
  r = exchange(cf, Pack().u8(2).u16(pers).to(CrtpPort::Param, 3));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{2, plo, phi, 1}));
  // Set by name checks the exact type byte, then read-only.
  r = exchange(cf, Pack().u8(0).str("deck").str("bcFlow2").u8(0x08).u8(1).to(CrtpPort::Param, 3));
  EXPECT_EQ(r[0].data[r[0].size - 1], 13);  // EACCES
  r = exchange(cf, Pack().u8(0).str("deck").str("bcFlow2").u8(0x09).u16(1).to(CrtpPort::Param, 3));
  EXPECT_EQ(r[0].data[r[0].size - 1], 22);  // EINVAL
  std::vector<CrtpPacket> out;
  cf.stack().param_service.push_value_updated(id, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].channel(), 3);
  EXPECT_EQ(out[0].data[0], 1);
  EXPECT_EQ(u16_at(out[0], 1), id);
  EXPECT_EQ(u16_at(out[0], 3), 40000);
}

TEST(ParamPersistent, StoreGetStateClearSurviveAReboot) {
  auto store = std::make_shared<ParamStore>();
  PlatformConfig config;
  config.storage = store;
  std::uint16_t id = 0;
  {
    Crazyflie cf{config};
    id = static_cast<std::uint16_t>(id_of(cf, "pm.lowVoltage"));
    const auto lo = static_cast<std::uint8_t>(id), hi = static_cast<std::uint8_t>(id >> 8);
    auto r = exchange(cf, Pack().u8(4).u16(id).to(CrtpPort::Param, 3));  // get state
    ASSERT_EQ(r.size(), 1u);
    ASSERT_EQ(r[0].size, 8);
    EXPECT_EQ(r[0].data[3], 0);  // not stored
    EXPECT_FLOAT_EQ(f32_at(r[0], 4), 3.2f);
    exchange(cf, Pack().u16(id).f(3.4f).to(CrtpPort::Param, 2));
    r = exchange(cf, Pack().u8(3).u16(id).to(CrtpPort::Param, 3));  // store
    EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{3, lo, hi, 0}));
    r = exchange(cf, Pack().u8(4).u16(id).to(CrtpPort::Param, 3));
    ASSERT_EQ(r[0].size, 12);
    EXPECT_EQ(r[0].data[3], 1);  // stored: default then stored value
    EXPECT_FLOAT_EQ(f32_at(r[0], 4), 3.2f);
    EXPECT_FLOAT_EQ(f32_at(r[0], 8), 3.4f);
    // A param that is not persistent cannot be stored.
    const auto np = static_cast<std::uint16_t>(id_of(cf, "stabilizer.controller"));
    r = exchange(cf, Pack().u8(3).u16(np).to(CrtpPort::Param, 3));
    EXPECT_EQ(r[0].data[3], 2);
    r = exchange(cf, Pack().u8(3).u16(0xFFFF).to(CrtpPort::Param, 3));
    EXPECT_EQ(r[0].data[3], 2);
  }
  {
    Crazyflie cf{config};  // rebooted on the same storage
    EXPECT_FLOAT_EQ(static_cast<float>(*cf.param("pm.lowVoltage")), 3.4f);
    auto r = exchange(cf, Pack().u8(8).u16(id).to(CrtpPort::Param, 3));
    EXPECT_FLOAT_EQ(f32_at(r[0], 4), 3.2f);  // the default is still the firmware's
    r = exchange(cf, Pack().u8(5).u16(id).to(CrtpPort::Param, 3));  // clear
    EXPECT_EQ(r[0].data[3], 0);
  }
  Crazyflie cf{config};
  EXPECT_FLOAT_EQ(static_cast<float>(*cf.param("pm.lowVoltage")), 3.2f);
}

TEST(ParamCallback, RunsOnWritesFromOutside) {
  Registry r;
  std::uint8_t x = 0;
  int calls = 0;
  r.add_param("g", "x", VarType::Uint8, &x)
      .on_change([](void* c) { ++*static_cast<int*>(c); }, &calls);
  EXPECT_TRUE(r.set_param_value(0, 3));
  EXPECT_EQ(calls, 1);
  ParamStore store;
  ParamService service(r, store);
  std::vector<CrtpPacket> out;
  service.handle(Pack().u16(0).u8(5).to(CrtpPort::Param, 2), out);
  EXPECT_EQ(x, 5);
  EXPECT_EQ(calls, 2);
  service.handle(Pack().u8(0).str("g").str("x").u8(0x08).u8(7).to(CrtpPort::Param, 3), out);
  EXPECT_EQ(x, 7);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace crazysim::fw

namespace crazysim::fw {
namespace {

TEST(Toc, EveryItemFitsInOnePacketAndNamesAreUnique) {
  Crazyflie cf{PlatformConfig{}};
  const Registry& r = cf.stack().registry;
  std::set<std::string> seen;
  for (const auto& p : r.params()) {
    EXPECT_LE(4 + p.group.size() + 1 + p.name.size() + 1, 30u) << p.full_name();
    EXPECT_TRUE(seen.insert("p:" + p.full_name()).second) << p.full_name();
  }
  for (const auto& l : r.logs()) {
    EXPECT_LE(4 + l.group.size() + 1 + l.name.size() + 1, 30u) << l.full_name();
    EXPECT_TRUE(seen.insert("l:" + l.full_name()).second) << l.full_name();
  }
}

}  // namespace
}  // namespace crazysim::fw
