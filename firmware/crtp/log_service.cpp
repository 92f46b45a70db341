#include "firmware/crtp/log_service.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "firmware/crtp/errno_codes.h"
#include "firmware/crtp/wire.h"

namespace crazysim::fw {

namespace {

int wire_size(std::uint8_t wire) {
  switch (wire) {
    case LogService::kU8:
    case LogService::kI8:
      return 1;
    case LogService::kU16:
    case LogService::kI16:
    case LogService::kFp16:
      return 2;
    case LogService::kU32:
    case LogService::kI32:
    case LogService::kFloat:
      return 4;
    default:
      return 0;
  }
}

template <typename T>
T saturate(double v) {
  if (std::isnan(v)) return 0;
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(v < lo ? lo : (v > hi ? hi : v));
}

}  // namespace

std::uint16_t float_to_half(float f) {
  std::uint32_t x;
  std::memcpy(&x, &f, 4);
  const std::uint32_t sign = (x >> 16) & 0x8000u;
  const int exp = static_cast<int>((x >> 23) & 0xFF) - 127 + 15;
  std::uint32_t mant = x & 0x7FFFFFu;
  if (((x >> 23) & 0xFF) == 0xFF)
    return static_cast<std::uint16_t>(sign | 0x7C00u | (mant ? 0x200u : 0));
  if (exp >= 31) return static_cast<std::uint16_t>(sign | 0x7C00u);  // overflow -> inf
  if (exp <= 0) {
    if (exp < -10) return static_cast<std::uint16_t>(sign);
    mant |= 0x800000u;
    const int shift = 14 - exp;
    std::uint32_t h = mant >> shift;
    if ((mant >> (shift - 1)) & 1u) ++h;
    return static_cast<std::uint16_t>(sign | h);
  }
  std::uint32_t h = sign | (static_cast<std::uint32_t>(exp) << 10) | (mant >> 13);
  if (mant & 0x1000u) ++h;  // round half up (carries into the exponent correctly)
  return static_cast<std::uint16_t>(h);
}

int LogService::block_count() const {
  int n = 0;
  for (const auto& b : blocks_) n += b.used;
  return n;
}

void LogService::handle(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  if (p.channel() == kToc)
    toc(p, out);
  else if (p.channel() == kControl)
    control(p, now_ms_, out);
}

void LogService::toc(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  if (!crc_ready_) {
    crc_ = registry_.log_toc_crc();
    crc_ready_ = true;
  }
  WireReader r(p);
  const std::uint8_t cmd = r.u8();
  if (!r.ok()) return;
  const auto& logs = registry_.logs();
  const std::size_t count = logs.size();
  WireWriter w(p.header);
  // Only the v2 commands: the v1 ones (0, 1) are silence, as on the real firmware.
  if (cmd == 3) {  // GET_INFO_V2
    w.u8(cmd).u16(static_cast<std::uint16_t>(count)).u32(crc_).u8(kMaxBlocks).u8(kMaxOps);
  } else if (cmd == 2) {  // GET_ITEM_V2
    const std::uint16_t id = r.u16();
    if (!r.ok()) return;
    w.u8(cmd);
    if (id < count) {
      const LogEntry& e = logs[id];
      w.u16(id).u8(log_type_code(e.type)).str(e.group.c_str()).str(e.name.c_str());
    }
  } else {
    return;
  }
  out.push_back(w.packet());
}

LogService::Block* LogService::find(std::uint8_t id) {
  for (auto& b : blocks_) {
    if (b.used && b.id == id) return &b;
  }
  return nullptr;
}

std::uint8_t LogService::append(Block& b, const CrtpPacket& p) {
  // logAppendBlockV2: [type, u16 id] triples after [cmd, block]; a trailing partial triple
  // (cflib's stray type byte) is not one. Each variable is checked and added in turn.
  const auto& logs = registry_.logs();
  const int n = p.size > 2 ? (p.size - 2) / 3 : 0;
  for (int i = 0; i < n; ++i) {
    const int at = 2 + 3 * i;
    const std::uint8_t wire = p.data[at] & 0x0F;
    const std::uint32_t var = p.data[at + 1] | (static_cast<std::uint32_t>(p.data[at + 2]) << 8);
    // log.c takes the op's size from its type table without checking the type: 0 reads as
    // a 0-byte op and 9..15 index past the table. Here a type that is none of the eight
    // log types is refused (EINVAL, as param_logic.c answers a wrong type) and counted, so
    // a 0-byte op can never slip under the byte budget below.
    if (wire_size(wire) == 0) {
      ++malformed_ops_;
      return kEINVAL;
    }
    // Then log.c's checks in its order: the block's 26-byte budget, the shared op pool,
    // the variable.
    if (b.bytes + wire_size(wire) > kMaxBlockBytes) return kE2BIG;
    if (ops_used_ >= kMaxOps) return kENOMEM;
    // Every op takes at least a byte of the budget, so the block's array cannot fill
    // before it; checked anyway: an index from the wire is never trusted.
    if (b.n_ops >= b.ops.size()) return kE2BIG;
    // 0xFFFF would name a raw memory address (the next four bytes): a simulated drone has
    // no such memory, so it is refused as an unknown variable.
    if (var >= logs.size()) return kENOENT;
    Op& op = b.ops[b.n_ops++];
    op.ptr = logs[var].ptr;
    op.storage = logs[var].type;
    op.wire = wire;
    b.bytes = static_cast<std::uint8_t>(b.bytes + wire_size(wire));
    ++ops_used_;
  }
  return 0;
}

void LogService::control(const CrtpPacket& p, std::uint32_t now_ms, std::vector<CrtpPacket>& out) {
  if (p.size < 1) return;
  const std::uint8_t cmd = p.data[0];
  // Bytes a short packet lacks read as zero (the real one reads its stale buffer).
  const std::uint8_t id = p.data[1];
  std::uint8_t err = kENOEXEC;
  switch (cmd) {
    case kCreateBlockV2: {
      if (find(id)) {
        err = kEEXIST;
        break;
      }
      Block* slot = nullptr;
      for (auto& b : blocks_) {
        if (!b.used) {
          slot = &b;
          break;
        }
      }
      if (!slot) {
        err = kENOMEM;
        break;
      }
      *slot = Block{};
      slot->used = true;
      slot->id = id;
      err = append(*slot, p);  // the block stays, with what was added, even on an error
      break;
    }
    case kAppendBlockV2: {
      Block* b = find(id);
      err = b ? append(*b, p) : kENOENT;
      break;
    }
    case kDeleteBlock: {
      Block* b = find(id);
      if (!b) {
        err = kENOENT;
        break;
      }
      ops_used_ -= b->n_ops;
      *b = Block{};
      err = 0;
      break;
    }
    case kStartBlock:
    case kStartBlockV2: {
      Block* b = find(id);
      if (!b) {
        err = kENOENT;
        break;
      }
      const std::uint32_t period =
          cmd == kStartBlock ? p.data[2] * 10u : (p.data[2] | (p.data[3] << 8u));
      if (period == 0) {
        b->one_shot = true;  // logRunBlock once, from the worker
      } else {
        b->period_ms = period;
        b->running = true;  // a running timer restarts with the new period
        b->next_ms = now_ms + period;
      }
      err = 0;
      break;
    }
    case kStopBlock: {
      Block* b = find(id);
      if (!b) {
        err = kENOENT;
        break;
      }
      b->running = false;
      err = 0;
      break;
    }
    case kReset:
      for (auto& b : blocks_) b = Block{};
      ops_used_ = 0;
      err = 0;
      break;
    default:
      break;  // ENOEXEC, v1 create/append included
  }
  WireWriter w(p.header);
  w.u8(cmd).u8(id).u8(err);
  out.push_back(w.packet());
}

void LogService::send(const Block& b, std::uint32_t now_ms, std::vector<CrtpPacket>& out) const {
  if (send_hook_ != nullptr) send_hook_(send_context_, now_ms);
  CrtpPacket pk;
  pk.header =
      static_cast<std::uint8_t>((static_cast<std::uint8_t>(CrtpPort::Log) << 4) | 0x0C | kData);
  pk.data[0] = b.id;
  pk.data[1] = static_cast<std::uint8_t>(now_ms);
  pk.data[2] = static_cast<std::uint8_t>(now_ms >> 8);
  pk.data[3] = static_cast<std::uint8_t>(now_ms >> 16);
  int n = 4;
  for (int i = 0; i < b.n_ops; ++i) {
    const Op& op = b.ops[i];
    // logRunBlock: the stored value as an int (a float truncated toward zero, saturating as
    // the FPU's conversion does) and as a float; integer wire types take the int's low bytes.
    std::int32_t vi;
    float vf;
    if (op.storage == VarType::Float) {
      std::memcpy(&vf, op.ptr, 4);
      vi = saturate<std::int32_t>(vf);
    } else if (op.storage == VarType::Uint32) {
      std::uint32_t u;
      std::memcpy(&u, op.ptr, 4);
      vi = static_cast<std::int32_t>(u);
      vf = static_cast<float>(vi);
    } else {
      vi = static_cast<std::int32_t>(read_var(op.storage, op.ptr));
      vf = static_cast<float>(vi);
    }
    const int size = wire_size(op.wire);
    if (op.wire == kFloat) {
      std::memcpy(pk.data.data() + n, &vf, 4);
    } else if (op.wire == kFp16) {
      const std::uint16_t h = float_to_half(vf);
      std::memcpy(pk.data.data() + n, &h, 2);
    } else {
      const std::uint32_t u = static_cast<std::uint32_t>(vi);
      for (int k = 0; k < size; ++k) pk.data[n + k] = static_cast<std::uint8_t>(u >> (8 * k));
    }
    n += size;
  }
  pk.size = static_cast<std::uint8_t>(n);
  out.push_back(pk);
}

void LogService::tick(std::uint32_t now_ms, std::vector<CrtpPacket>& out) {
  now_ms_ = now_ms;
  for (auto& b : blocks_) {
    if (!b.used) continue;
    if (b.one_shot) {
      send(b, now_ms, out);
      b.one_shot = false;
    }
    if (!b.running || now_ms < b.next_ms) continue;
    send(b, now_ms, out);
    b.next_ms += b.period_ms;
    if (b.next_ms <= now_ms) b.next_ms = now_ms + b.period_ms;
  }
}

}  // namespace crazysim::fw
