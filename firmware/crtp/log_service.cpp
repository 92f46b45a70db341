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
  if (cmd == 3 || cmd == 1) {  // GET_INFO_V2 / GET_INFO
    w.u8(cmd);
    if (cmd == 3)
      w.u16(static_cast<std::uint16_t>(count));
    else
      w.u8(static_cast<std::uint8_t>(count > 255 ? 255 : count));
    w.u32(crc_).u8(kMaxBlocks).u8(kMaxOps);
  } else if (cmd == 2 || cmd == 0) {  // GET_ITEM_V2 / GET_ITEM
    const std::uint32_t id = cmd == 2 ? r.u16() : r.u8();
    if (!r.ok()) return;
    w.u8(cmd);
    if (id < count) {
      const LogEntry& e = logs[id];
      if (cmd == 2)
        w.u16(static_cast<std::uint16_t>(id));
      else
        w.u8(static_cast<std::uint8_t>(id));
      w.u8(log_type_code(e.type)).str(e.group.c_str()).str(e.name.c_str());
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

std::uint8_t LogService::add_ops(Block& b, const CrtpPacket& p, int offset, bool v2) {
  const int op_len = v2 ? 3 : 2;
  const auto& logs = registry_.logs();
  // Validate everything first so a refused append leaves the block as it was.
  int n_new = 0, bytes = b.bytes;
  for (int i = offset; i + op_len <= p.size; i += op_len) {
    const std::uint8_t type = p.data[i];
    const std::uint32_t var =
        v2 ? (p.data[i + 1] | (static_cast<std::uint32_t>(p.data[i + 2]) << 8)) : p.data[i + 1];
    const std::uint8_t wire = type & 0x0F;
    if (var >= logs.size() || wire_size(wire) == 0) return kENOENT;
    bytes += wire_size(wire);
    ++n_new;
  }
  if ((p.size - offset) % op_len != 0) return kEINVAL;
  if (bytes > kMaxBlockBytes) return kE2BIG;
  if (ops_used_ + n_new > kMaxOps) return kENOMEM;
  for (int i = offset; i + op_len <= p.size; i += op_len) {
    const std::uint32_t var =
        v2 ? (p.data[i + 1] | (static_cast<std::uint32_t>(p.data[i + 2]) << 8)) : p.data[i + 1];
    Op& op = b.ops[b.n_ops++];
    op.ptr = logs[var].ptr;
    op.storage = logs[var].type;
    op.wire = p.data[i] & 0x0F;
  }
  b.bytes = static_cast<std::uint8_t>(bytes);
  ops_used_ += n_new;
  return 0;
}

void LogService::control(const CrtpPacket& p, std::uint32_t now_ms, std::vector<CrtpPacket>& out) {
  if (p.size < 1) return;
  const std::uint8_t cmd = p.data[0];
  const std::uint8_t id = p.size >= 2 ? p.data[1] : 0;
  std::uint8_t err = 0;
  switch (cmd) {
    case kCreateBlock:
    case kCreateBlockV2: {
      if (p.size < 2) return;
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
      Block fresh;
      fresh.id = id;
      err = add_ops(fresh, p, 2, cmd == kCreateBlockV2);
      if (err == 0) {
        fresh.used = true;
        *slot = fresh;
      }
      break;
    }
    case kAppendBlock:
    case kAppendBlockV2: {
      if (p.size < 2) return;
      Block* b = find(id);
      if (!b) {
        err = kENOENT;
        break;
      }
      err = add_ops(*b, p, 2, cmd == kAppendBlockV2);
      break;
    }
    case kDeleteBlock: {
      if (p.size < 2) return;
      Block* b = find(id);
      if (!b) {
        err = kENOENT;
        break;
      }
      ops_used_ -= b->n_ops;
      *b = Block{};
      break;
    }
    case kStartBlock:
    case kStartBlockV2: {
      Block* b = find(id);
      if (p.size < (cmd == kStartBlock ? 3 : 4)) return;
      if (!b) {
        err = kENOENT;
        break;
      }
      const std::uint32_t period =
          cmd == kStartBlock ? p.data[2] * 10u : (p.data[2] | (p.data[3] << 8u));
      b->period_ms = period;
      b->running = true;
      b->next_ms = now_ms + (period == 0 ? 0 : period);
      break;
    }
    case kStopBlock: {
      if (p.size < 2) return;
      Block* b = find(id);
      if (!b) {
        err = kENOENT;
        break;
      }
      b->running = false;
      break;
    }
    case kReset:
      for (auto& b : blocks_) b = Block{};
      ops_used_ = 0;
      break;
    default:
      return;  // unknown control command: silence
  }
  WireWriter w(p.header);
  w.u8(cmd).u8(id).u8(err);
  out.push_back(w.packet());
}

void LogService::send(const Block& b, std::uint32_t now_ms, std::vector<CrtpPacket>& out) const {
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
    std::uint8_t buf[4];
    int size = wire_size(op.wire);
    if (op.storage == VarType::Float && op.wire == kFloat) {
      std::memcpy(buf, op.ptr, 4);
    } else {
      const double v = read_var(op.storage, op.ptr);
      switch (op.wire) {
        case kU8:
          buf[0] = saturate<std::uint8_t>(v);
          break;
        case kI8: {
          std::int8_t t = saturate<std::int8_t>(v);
          std::memcpy(buf, &t, 1);
          break;
        }
        case kU16: {
          std::uint16_t t = saturate<std::uint16_t>(v);
          std::memcpy(buf, &t, 2);
          break;
        }
        case kI16: {
          std::int16_t t = saturate<std::int16_t>(v);
          std::memcpy(buf, &t, 2);
          break;
        }
        case kU32: {
          std::uint32_t t = saturate<std::uint32_t>(v);
          std::memcpy(buf, &t, 4);
          break;
        }
        case kI32: {
          std::int32_t t = saturate<std::int32_t>(v);
          std::memcpy(buf, &t, 4);
          break;
        }
        case kFloat: {
          float t = static_cast<float>(v);
          std::memcpy(buf, &t, 4);
          break;
        }
        case kFp16: {
          std::uint16_t t = float_to_half(static_cast<float>(v));
          std::memcpy(buf, &t, 2);
          break;
        }
        default:
          size = 0;
      }
    }
    std::memcpy(pk.data.data() + n, buf, static_cast<std::size_t>(size));
    n += size;
  }
  pk.size = static_cast<std::uint8_t>(n);
  out.push_back(pk);
}

void LogService::tick(std::uint32_t now_ms, std::vector<CrtpPacket>& out) {
  now_ms_ = now_ms;
  for (auto& b : blocks_) {
    if (!b.used || !b.running || now_ms < b.next_ms) continue;
    send(b, now_ms, out);
    if (b.period_ms == 0) {
      b.running = false;  // one shot
    } else {
      b.next_ms += b.period_ms;
      if (b.next_ms <= now_ms) b.next_ms = now_ms + b.period_ms;
    }
  }
}

}  // namespace crazysim::fw
