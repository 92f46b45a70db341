// The seed corpus of the CRTP fuzz targets (tests/firmware/fuzz/fuzz_crtp.cpp), built from
// the protocol: the packets a cflib session sends, in the order it sends them (connect:
// link echo, protocol version, the log and param TOCs item by item, the memory list;
// then param reads and writes, log blocks created, started, stopped and deleted, setpoint
// streams, high-level takeoff/go-to/land, a trajectory uploaded to memory and started,
// motion-capture positions, the app channel), one file per session, plus issue 23's five
// datagrams. Commands are packed by the project's cflib-equivalent packers
// (runtime/client/packets.h), the rest as cflib's struct.pack does.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "firmware/crtp.h"
#include "runtime/client/packets.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw::fuzz {

// One record of the fuzz input: [size | ticks << 5] [header] [payload].
inline void append_record(std::vector<std::uint8_t>& out, const CrtpPacket& p, int ticks = 1) {
  out.push_back(static_cast<std::uint8_t>((p.size & 0x1F) | ((ticks & 7) << 5)));
  out.push_back(p.header);
  out.insert(out.end(), p.data.begin(), p.data.begin() + p.size);
}

inline std::vector<std::uint8_t> session(const std::vector<CrtpPacket>& packets, int ticks = 1) {
  std::vector<std::uint8_t> out;
  for (const auto& p : packets) append_record(out, p, ticks);
  return out;
}

inline std::vector<std::pair<std::string, std::vector<std::uint8_t>>> crtp_seeds() {
  using testing::Pack;
  namespace pk = crazysim::client::packets;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> s;

  // cflib's Crazyflie.open_link: link echo, null packet, protocol and firmware version,
  // then the TOCs (info v2, then every item v2), then the memory list.
  std::vector<CrtpPacket> connect = {
      Pack().u8(0).to(CrtpPort::Link, 0),     CrtpPacket::make(CrtpPort::Link, 3, {}),
      Pack().u8(0).to(CrtpPort::Platform, 1), Pack().u8(1).to(CrtpPort::Platform, 1),
      Pack().u8(2).to(CrtpPort::Platform, 1), Pack().u8(3).to(CrtpPort::Log, 0),
  };
  for (std::uint16_t id = 0; id < 6; ++id)
    connect.push_back(Pack().u8(2).u16(id).to(CrtpPort::Log, 0));
  connect.push_back(Pack().u8(3).to(CrtpPort::Param, 0));
  for (std::uint16_t id = 0; id < 6; ++id) {
    connect.push_back(Pack().u8(2).u16(id).to(CrtpPort::Param, 0));
  }
  connect.push_back(Pack().u8(1).to(CrtpPort::Mem, 0));
  connect.push_back(Pack().u8(2).u8(0).to(CrtpPort::Mem, 0));
  s.emplace_back("cflib_connect", session(connect, 0));

  // Params: read, write (u8, float), set by name, extended type, persistent store and
  // state, default value, the v1 TOC commands.
  s.emplace_back(
      "cflib_params",
      session({
          Pack().u16(5).to(CrtpPort::Param, 1),
          Pack().u16(5).u8(1).to(CrtpPort::Param, 2),
          Pack().u16(9).f(0.5f).to(CrtpPort::Param, 2),
          Pack().u8(0).str("stabilizer").str("estimator").u8(8).u8(2).to(CrtpPort::Param, 3),
          Pack().u8(0).str("posCtlPid").str("thrustBase").u8(9).u16(1).to(CrtpPort::Param, 3),
          Pack().u8(2).u16(5).to(CrtpPort::Param, 3),
          Pack().u8(3).u16(5).to(CrtpPort::Param, 3),
          Pack().u8(4).u16(5).to(CrtpPort::Param, 3),
          Pack().u8(5).u16(5).to(CrtpPort::Param, 3),
          Pack().u8(6).u16(5).to(CrtpPort::Param, 3),
          Pack().u8(0).u8(5).to(CrtpPort::Param, 0),
          Pack().u8(1).to(CrtpPort::Param, 0),
      }));

  // Log blocks as cflib's LogConfig: reset, create (v2: type, u16 id), append, start (v2
  // period in ms and v1 in 10 ms), stop, delete; then a second block left running.
  s.emplace_back("cflib_logs",
                 session(
                     {
                         Pack().u8(5).to(CrtpPort::Log, 1),
                         Pack().u8(6).u8(1).u8(7).u16(3).u8(2).u16(40).to(CrtpPort::Log, 1),
                         Pack().u8(7).u8(1).u8(7).u16(4).to(CrtpPort::Log, 1),
                         Pack().u8(8).u8(1).u16(10).to(CrtpPort::Log, 1),
                         Pack().u8(3).u8(1).u8(1).to(CrtpPort::Log, 1),
                         Pack().u8(4).u8(1).to(CrtpPort::Log, 1),
                         Pack().u8(2).u8(1).to(CrtpPort::Log, 1),
                         Pack().u8(6).u8(2).u8(0x78).u16(7).to(CrtpPort::Log, 1),
                         Pack().u8(8).u8(2).u16(5).to(CrtpPort::Log, 1),
                     },
                     4));

  // The high-level commander as cflib's HighLevelCommander and a trajectory upload.
  std::vector<CrtpPacket> hl = {
      Pack().u8(1).u8(1).to(CrtpPort::Platform, 0),  // request arming
      pk::hl_set_group_mask(1),
      pk::hl_takeoff(1.0, 2.0),
      pk::hl_go_to(0.5, 0.0, 1.0, 0.0, 2.0),
      pk::hl_go_to(0.1, 0.1, 0.0, 0.0, 1.0, true, true),
      pk::hl_takeoff_with_velocity(1.0, 0.5, false),
      Pack().u8(0).u32(0).u8(1).u8(2).u8(3).u8(4).u8(5).u8(6).u8(7).u8(8).to(CrtpPort::Mem, 2),
      pk::hl_define_trajectory(1, 0, 1),
      pk::hl_start_trajectory(1, 1.0, true),
      pk::hl_land(0.0, 2.0),
      pk::hl_land_with_velocity(0.0, 0.5, false),
      pk::hl_stop(),
      Pack().u8(0).u32(0).u8(20).to(CrtpPort::Mem, 1),
  };
  s.emplace_back("cflib_high_level", session(hl, 7));

  // Setpoint streams (Commander, MotionCommander) and the notify-stop that ends them.
  s.emplace_back("cflib_setpoints", session(
                                        {
                                            pk::setpoint_rpyt(0, 0, 0, 0),
                                            pk::setpoint_rpyt(2.0, -1.0, 10.0, 38000),
                                            pk::setpoint_velocity_world(0.1, 0.0, 0.2, 0.0),
                                            pk::setpoint_zdistance(0, 0, 0, 0.5),
                                            pk::setpoint_hover(0.1, 0, 5, 0.4),
                                            pk::setpoint_position(0.1, 0.2, 0.5, 10),
                                            pk::notify_setpoints_stop(100),
                                            pk::setpoint_stop(),
                                        },
                                        7));

  // A motion-capture system's positions and poses, packed positions, emergency stops.
  s.emplace_back("cflib_localization",
                 session(
                     {
                         pk::ext_position(0.0, 0.0, 0.01),
                         pk::ext_pose(0.0, 0.0, 0.01, {0, 0, 0, 1}),
                         Pack()
                             .u8(9)
                             .u8(0)
                             .i16(1)
                             .i16(2)
                             .i16(3)
                             .u32(0xC0000000u)
                             .to(CrtpPort::Localization, 1),
                         Pack().u8(0).i16(1).i16(2).i16(3).to(CrtpPort::Localization, 2),
                         Pack().u8(4).u32(100).to(CrtpPort::Localization, 1),
                         Pack().u8(3).to(CrtpPort::Localization, 1),
                     },
                     5));

  // The app channel and the supervisor.
  s.emplace_back("cflib_app_channel", session({
                                          Pack().u8(1).u8(2).u8(3).to(CrtpPort::Platform, 2),
                                          Pack().str("hello app").to(CrtpPort::Platform, 2),
                                          Pack().u8(0x0C).to(CrtpPort::Supervisor, 0),
                                          Pack().u8(1).u8(1).to(CrtpPort::Supervisor, 1),
                                          Pack().u8(2).to(CrtpPort::Supervisor, 1),
                                          Pack().u8(2).to(CrtpPort::Platform, 0),
                                      }));

  // Issue 23: reset, a block, three appends of nine ops of type 0 (once a write past the
  // block's op array).
  Pack zero_ops;
  zero_ops.u8(7).u8(1);
  for (int i = 0; i < 9; ++i) zero_ops.u8(0).u16(3);
  const CrtpPacket z = zero_ops.to(CrtpPort::Log, 1);
  s.emplace_back("issue23_five_datagrams", session(
                                               {
                                                   Pack().u8(5).to(CrtpPort::Log, 1),
                                                   Pack().u8(6).u8(1).to(CrtpPort::Log, 1),
                                                   z,
                                                   z,
                                                   z,
                                               },
                                               0));
  return s;
}

// Writes every seed into `dir` (created); returns how many.
inline int write_crtp_seeds(const std::string& dir) {
  std::filesystem::create_directories(dir);
  int n = 0;
  for (const auto& [name, bytes] : crtp_seeds()) {
    const std::string path = dir + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    ++n;
  }
  return n;
}

}  // namespace crazysim::fw::fuzz
