// CRTP port 5 as log.c: the log TOC (v2 commands only) and up to 16 log blocks of at most
// 26 bytes from a shared pool of 128 variables, sent at their period with a u24 millisecond
// timestamp. Control commands are answered [cmd, block id, error] with the real error codes
// (ENOEXEC for an unknown command, EEXIST, ENOMEM, ENOENT, E2BIG; EINVAL for a variable whose
// type is no log type, which log.c leaves unchecked); a create or append takes
// (size - 2) / 3 variables, so the stray type byte cflib leaves when it fills a 30-byte
// packet is ignored, and a refused append keeps the variables added before the refused one,
// as the real one does. Blocks are fixed arrays: nothing allocates.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "firmware/crtp.h"
#include "firmware/registry.h"

namespace crazysim::fw {

class LogService {
 public:
  static constexpr int kMaxBlocks = 16;
  static constexpr int kMaxOps = 128;
  static constexpr int kMaxBlockBytes = 26;

  enum Channel : std::uint8_t { kToc = 0, kControl = 1, kData = 2 };
  enum ControlCmd : std::uint8_t {
    kCreateBlock = 0,  // v1 (u8 ids): gone from the real firmware, answered ENOEXEC
    kAppendBlock = 1,
    kDeleteBlock = 2,
    kStartBlock = 3,  // period in 10 ms units
    kStopBlock = 4,
    kReset = 5,
    kCreateBlockV2 = 6,
    kAppendBlockV2 = 7,
    kStartBlockV2 = 8,  // period in ms
  };
  // Wire types (the low nibble of an op's type byte).
  enum WireType : std::uint8_t {
    kU8 = 1,
    kU16 = 2,
    kU32 = 3,
    kI8 = 4,
    kI16 = 5,
    kI32 = 6,
    kFloat = 7,
    kFp16 = 8,
  };

  explicit LogService(const Registry& registry) : registry_(registry) {}
  // Called before each block is read and sent: log.c's by-function variables (the rate
  // counters) take their values when a block reads them, and crtp.c counts the packet.
  using SendHook = void (*)(void* context, std::uint32_t now_ms);
  void set_send_hook(SendHook hook, void* context) {
    send_hook_ = hook;
    send_context_ = context;
  }
  void handle(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  // At every 1 ms tick: sends the blocks that are due.
  void tick(std::uint32_t now_ms, std::vector<CrtpPacket>& out);

  int block_count() const;
  // Whether any block exists (only then can a logged value be read over the radio).
  bool any_block() const {
    for (const auto& b : blocks_)
      if (b.used) return true;
    return false;
  }
  int op_count() const { return ops_used_; }
  // Variables refused because their type byte names no log type (0, 9..15).
  std::uint32_t malformed_ops() const { return malformed_ops_; }

 private:
  struct Op {
    const void* ptr = nullptr;
    VarType storage = VarType::Uint8;
    std::uint8_t wire = kU8;
  };
  struct Block {
    bool used = false;
    bool running = false;   // the period timer runs
    bool one_shot = false;  // a start with period 0: sent once at the next tick
    std::uint8_t id = 0;
    std::uint8_t n_ops = 0;
    std::uint8_t bytes = 0;
    std::uint32_t period_ms = 0;
    std::uint32_t next_ms = 0;
    std::array<Op, kMaxBlockBytes> ops{};
  };

  void toc(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  void control(const CrtpPacket& p, std::uint32_t now_ms, std::vector<CrtpPacket>& out);
  std::uint8_t append(Block& b, const CrtpPacket& p);
  Block* find(std::uint8_t id);
  void send(const Block& b, std::uint32_t now_ms, std::vector<CrtpPacket>& out) const;

  const Registry& registry_;
  SendHook send_hook_ = nullptr;
  void* send_context_ = nullptr;
  std::array<Block, kMaxBlocks> blocks_{};
  int ops_used_ = 0;
  std::uint32_t malformed_ops_ = 0;
  std::uint32_t now_ms_ = 0;
  bool crc_ready_ = false;
  std::uint32_t crc_ = 0;
};

// IEEE half precision of a float (round to nearest), as the fp16 log type.
std::uint16_t float_to_half(float f);

}  // namespace crazysim::fw
