#include "runtime/client/crazyflie.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <thread>

#include "runtime/client/packets.h"
#include "runtime/client/udp_link.h"

namespace crazysim::client {

namespace {

using fw::CrtpPacket;
using fw::CrtpPort;

constexpr std::uint8_t kTocItemV2 = 2, kTocInfoV2 = 3;
constexpr std::uint8_t kLogDelete = 2, kLogStart = 3, kLogStop = 4, kLogReset = 5, kLogCreateV2 = 6;
constexpr std::uint8_t kMemCount = 1, kMemInfo = 2;
constexpr std::uint8_t kMemTypeTrajectory = 0x12;
constexpr std::uint8_t kParamReadOnly = 0x40, kParamExtended = 0x10;
constexpr std::size_t kMemWriteChunk = 25, kMemReadChunk = 20;

bool on(const CrtpPacket& p, CrtpPort port, int channel) {
  return p.port() == static_cast<std::uint8_t>(port) && p.channel() == channel;
}

std::uint16_t u16_at(const CrtpPacket& p, int i) {
  return static_cast<std::uint16_t>(p.data[i] | (p.data[i + 1] << 8));
}
std::uint32_t u32_at(const CrtpPacket& p, int i) {
  std::uint32_t v;
  std::memcpy(&v, p.data.data() + i, 4);
  return v;
}

CrtpPacket bytes_packet(CrtpPort port, int channel, const std::vector<std::uint8_t>& b) {
  return CrtpPacket::make(port, static_cast<std::uint8_t>(channel), b.data(), b.size());
}

void push_u16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(v & 0xFF);
  b.push_back(v >> 8);
}
void push_u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back((v >> (8 * i)) & 0xFF);
}

std::string errno_text(int e) {
  switch (e) {
    case 2:
      return "ENOENT";
    case 7:
      return "E2BIG";
    case 8:
      return "ENOEXEC";
    case 12:
      return "ENOMEM";
    case 16:
      return "EBUSY";
    case 17:
      return "EEXIST";
    default:
      return "error " + std::to_string(e);
  }
}

struct LogBlock {
  std::vector<std::uint8_t> types;  // wire types in order
  LogCallback callback;
};

}  // namespace

struct Crazyflie::Impl {
  std::unique_ptr<Link> link;
  ClientOptions options;

  // The receiver thread and the one outstanding request.
  std::thread receiver;
  std::atomic<bool> running{true};
  std::mutex request_mutex;  // one request at a time
  mutable std::mutex mutex;  // everything below
  std::condition_variable replied;
  std::function<bool(const CrtpPacket&)> waiting_for;
  std::optional<CrtpPacket> reply;
  std::map<int, std::shared_ptr<LogBlock>> blocks;
  std::string console_text;
  std::uint64_t unclaimed = 0;

  // What connect() learned.
  bool is_connected = false;
  int protocol = -1;
  Toc log_toc, param_toc;
  bool log_cached = false, param_cached = false;
  std::vector<MemoryInfo> mems;
  std::map<std::uint16_t, double> param_values;
  int next_block = 1;

  void receive_loop() {
    CrtpPacket p;
    while (running.load()) {
      if (!link->receive(p, 20)) continue;
      dispatch(p);
    }
  }

  void dispatch(const CrtpPacket& p) {
    std::unique_lock<std::mutex> lock(mutex);
    if (waiting_for && !reply && waiting_for(p)) {
      reply = p;
      replied.notify_all();
      return;
    }
    if (on(p, CrtpPort::Log, 2) && p.size >= 4) {
      auto it = blocks.find(p.data[0]);
      if (it == blocks.end()) {
        ++unclaimed;
        return;
      }
      std::shared_ptr<LogBlock> block = it->second;
      lock.unlock();
      deliver_log(*block, p);
      return;
    }
    if (on(p, CrtpPort::Console, 0)) {
      console_text.append(reinterpret_cast<const char*>(p.data.data()), p.size);
      return;
    }
    if (on(p, CrtpPort::Param, 3) && p.size >= 3 && p.data[0] == 1) {
      // Value-updated push from the firmware: [1, u16 id, value].
      const std::uint16_t id = u16_at(p, 1);
      if (const TocElement* e = param_toc.by_id(id)) {
        double v;
        if (p.size >= 3 + param_type_size(e->type) && decode_param(e->type, &p.data[3], v))
          param_values[id] = v;
      }
      return;
    }
    ++unclaimed;
  }

  static void deliver_log(const LogBlock& block, const CrtpPacket& p) {
    const std::uint32_t ts = p.data[1] | (p.data[2] << 8) | (p.data[3] << 16);
    std::vector<double> values;
    values.reserve(block.types.size());
    int at = 4;
    for (std::uint8_t t : block.types) {
      const int n = log_type_size(t);
      double v = 0;
      if (at + n > p.size || !decode_log(t, &p.data[at], v)) return;  // short: not ours
      values.push_back(v);
      at += n;
    }
    if (block.callback) block.callback(ts, values);
  }

  // Sends `out` until a packet accepted by `match` comes back.
  CrtpPacket request(const CrtpPacket& out, std::function<bool(const CrtpPacket&)> match,
                     const std::string& what) {
    std::lock_guard<std::mutex> one_at_a_time(request_mutex);
    std::unique_lock<std::mutex> lock(mutex);
    waiting_for = std::move(match);
    reply.reset();
    for (int attempt = 0; attempt < options.attempts; ++attempt) {
      lock.unlock();
      link->send(out);
      lock.lock();
      if (replied.wait_for(lock, std::chrono::milliseconds(options.request_timeout_ms),
                           [&] { return reply.has_value(); })) {
        CrtpPacket r = *reply;
        waiting_for = nullptr;
        reply.reset();
        return r;
      }
    }
    waiting_for = nullptr;
    throw ClientError(what + ": no answer after " + std::to_string(options.attempts) +
                      (options.attempts == 1 ? " try" : " tries") + " of " +
                      std::to_string(options.request_timeout_ms) + " ms");
  }

  // GET_INFO_V2, then (unless the cache knows the CRC) GET_ITEM_V2 for every id.
  Toc fetch_toc(CrtpPort port, const std::string& kind, bool& from_cache) {
    const CrtpPacket info = request(
        bytes_packet(port, 0, {kTocInfoV2}),
        [port](const CrtpPacket& p) {
          return on(p, port, 0) && p.size >= 7 && p.data[0] == kTocInfoV2;
        },
        kind + " TOC info");
    const std::uint16_t count = u16_at(info, 1);
    const std::uint32_t crc = u32_at(info, 3);
    if (auto cached = options.cache->get(kind, crc)) {
      if (cached->elements.size() == count) {
        from_cache = true;
        return *cached;
      }
    }
    from_cache = false;
    Toc toc;
    toc.crc = crc;
    for (std::uint16_t id = 0; id < count; ++id) {
      std::vector<std::uint8_t> q = {kTocItemV2};
      push_u16(q, id);
      const CrtpPacket item = request(
          bytes_packet(port, 0, q),
          [port, id](const CrtpPacket& p) {
            return on(p, port, 0) && p.size >= 4 && p.data[0] == kTocItemV2 && u16_at(p, 1) == id;
          },
          kind + " TOC item " + std::to_string(id));
      TocElement e;
      e.id = id;
      e.type = item.data[3];
      const char* text = reinterpret_cast<const char*>(item.data.data()) + 4;
      const std::size_t left = item.size - 4;
      const std::size_t g = strnlen(text, left);
      e.group.assign(text, g);
      if (g + 1 < left) e.name.assign(text + g + 1, strnlen(text + g + 1, left - g - 1));
      toc.elements.push_back(e);
    }
    options.cache->put(kind, toc);
    return toc;
  }

  const TocElement& param_element(const std::string& name) const {
    const TocElement* e = param_toc.find(name);
    if (!e) throw ClientError("no param named '" + name + "'");
    return *e;
  }

  double read_param(const TocElement& e) {
    std::vector<std::uint8_t> q;
    push_u16(q, e.id);
    const std::uint16_t id = e.id;
    const CrtpPacket r = request(
        bytes_packet(CrtpPort::Param, 1, q),
        [id](const CrtpPacket& p) {
          return on(p, CrtpPort::Param, 1) && p.size >= 3 && u16_at(p, 0) == id;
        },
        "read of param " + e.full_name());
    if (r.data[2] != 0)
      throw ClientError("read of param " + e.full_name() + ": " + errno_text(r.data[2]));
    double v = 0;
    if (r.size < 3 + param_type_size(e.type) || !decode_param(e.type, &r.data[3], v))
      throw ClientError("read of param " + e.full_name() + ": short or undecodable reply");
    std::lock_guard<std::mutex> lock(mutex);
    param_values[e.id] = v;
    return v;
  }

  std::uint8_t log_control(std::vector<std::uint8_t> q, const std::string& what) {
    const std::uint8_t cmd = q[0], id = q.size() > 1 ? q[1] : 0;
    const CrtpPacket r = request(
        bytes_packet(CrtpPort::Log, 1, q),
        [cmd, id](const CrtpPacket& p) {
          return on(p, CrtpPort::Log, 1) && p.size >= 1 && p.data[0] == cmd &&
                 (cmd == kLogReset || (p.size >= 3 && p.data[1] == id));
        },
        what);
    return r.size >= 3 ? r.data[2] : 0;
  }

  const MemoryInfo& trajectory_memory() const {
    for (const auto& m : mems)
      if (m.type == kMemTypeTrajectory) return m;
    throw ClientError("the drone lists no trajectory memory");
  }
};

Crazyflie::Crazyflie(const std::string& uri, ClientOptions options)
    : Crazyflie(std::make_unique<UdpLink>(uri), std::move(options)) {}

Crazyflie::Crazyflie(std::unique_ptr<Link> link, ClientOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->link = std::move(link);
  impl_->options = std::move(options);
  if (!impl_->options.cache) impl_->options.cache = std::make_shared<TocCache>();
  impl_->receiver = std::thread([this] { impl_->receive_loop(); });
}

Crazyflie::~Crazyflie() {
  impl_->running = false;
  if (impl_->receiver.joinable()) impl_->receiver.join();
}

void Crazyflie::connect() {
  Impl& impl = *impl_;
  // 1. Link source text: proves this is a Crazyflie that speaks protocol versioning.
  const CrtpPacket source = impl.request(
      CrtpPacket::make(CrtpPort::Link, 1, {0}),
      [](const CrtpPacket& p) { return on(p, CrtpPort::Link, 1); }, "link source request");
  const char kText[] = "Bitcraze Crazyflie";
  if (source.size < 18 || std::memcmp(source.data.data(), kText, 18) != 0)
    throw ClientError("link source: the reply is not 'Bitcraze Crazyflie'");
  // 2. Protocol version (cflib reads byte 1).
  const CrtpPacket version = impl.request(
      CrtpPacket::make(CrtpPort::Platform, 1, {0}),
      [](const CrtpPacket& p) {
        return on(p, CrtpPort::Platform, 1) && p.size >= 2 && p.data[0] == 0;
      },
      "protocol version request");
  impl.protocol = version.data[1];
  if (impl.protocol < 4)
    throw ClientError("protocol version " + std::to_string(impl.protocol) +
                      " is too old for the v2 TOC protocol");
  // 3. Log: reset, then the TOC.
  impl.log_control({kLogReset}, "log reset");
  Toc log_toc = impl.fetch_toc(CrtpPort::Log, "log", impl.log_cached);
  // 4. Memories: count, then the info of each.
  const CrtpPacket count = impl.request(
      CrtpPacket::make(CrtpPort::Mem, 0, {kMemCount}),
      [](const CrtpPacket& p) {
        return on(p, CrtpPort::Mem, 0) && p.size >= 2 && p.data[0] == kMemCount;
      },
      "memory count");
  std::vector<MemoryInfo> mems;
  for (std::uint8_t id = 0; id < count.data[1]; ++id) {
    const CrtpPacket info = impl.request(
        CrtpPacket::make(CrtpPort::Mem, 0, {kMemInfo, id}),
        [id](const CrtpPacket& p) {
          return on(p, CrtpPort::Mem, 0) && p.size >= 7 && p.data[0] == kMemInfo && p.data[1] == id;
        },
        "memory info " + std::to_string(id));
    mems.push_back(MemoryInfo{id, info.data[2], u32_at(info, 3)});
  }
  // 5. Params: the TOC, then every value.
  Toc param_toc = impl.fetch_toc(CrtpPort::Param, "param", impl.param_cached);
  {
    std::lock_guard<std::mutex> lock(impl.mutex);
    impl.log_toc = std::move(log_toc);
    impl.param_toc = std::move(param_toc);
    impl.mems = std::move(mems);
  }
  for (auto& e : impl.param_toc.elements) {
    if (e.type & kParamExtended) {
      // cflib asks for the extended type (persistence) of such params: misc cmd 7.
      std::vector<std::uint8_t> q = {7};
      push_u16(q, e.id);
      const std::uint16_t id = e.id;
      impl.request(
          bytes_packet(CrtpPort::Param, 3, q),
          [id](const CrtpPacket& p) {
            return on(p, CrtpPort::Param, 3) && p.size >= 3 && p.data[0] == 7 && u16_at(p, 1) == id;
          },
          "extended type of param " + e.full_name());
    }
    impl.read_param(e);
  }
  std::lock_guard<std::mutex> lock(impl.mutex);
  impl.is_connected = true;
}

bool Crazyflie::connected() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->is_connected;
}
int Crazyflie::protocol_version() const { return impl_->protocol; }
const Toc& Crazyflie::log_toc() const { return impl_->log_toc; }
const Toc& Crazyflie::param_toc() const { return impl_->param_toc; }
const std::vector<MemoryInfo>& Crazyflie::memories() const { return impl_->mems; }
bool Crazyflie::log_toc_from_cache() const { return impl_->log_cached; }
bool Crazyflie::param_toc_from_cache() const { return impl_->param_cached; }

std::optional<double> Crazyflie::param(const std::string& name) const {
  const TocElement* e = impl_->param_toc.find(name);
  if (!e) return std::nullopt;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = impl_->param_values.find(e->id);
  if (it == impl_->param_values.end()) return std::nullopt;
  return it->second;
}

double Crazyflie::read_param(const std::string& name) {
  return impl_->read_param(impl_->param_element(name));
}

void Crazyflie::set_param(const std::string& name, double value) {
  const TocElement& e = impl_->param_element(name);
  if (e.type & kParamReadOnly) throw ClientError("param " + name + " is read-only");
  std::vector<std::uint8_t> q;
  push_u16(q, e.id);
  std::uint8_t bytes[8];
  if (!encode_param(e.type, value, bytes))
    throw ClientError("param " + name + ": cannot encode its type");
  q.insert(q.end(), bytes, bytes + param_type_size(e.type));
  const std::uint16_t id = e.id;
  const CrtpPacket r = impl_->request(
      bytes_packet(CrtpPort::Param, 2, q),
      [id](const CrtpPacket& p) {
        return on(p, CrtpPort::Param, 2) && p.size >= 2 && u16_at(p, 0) == id;
      },
      "write of param " + name);
  double echoed = value;
  if (r.size >= 2 + param_type_size(e.type)) decode_param(e.type, &r.data[2], echoed);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->param_values[e.id] = echoed;
}

std::vector<std::string> Crazyflie::param_names() const {
  std::vector<std::string> names;
  for (const auto& e : impl_->param_toc.elements) names.push_back(e.full_name());
  return names;
}

int Crazyflie::start_log_block(const std::vector<std::string>& variables, int period_ms,
                               LogCallback callback) {
  Impl& impl = *impl_;
  auto block = std::make_shared<LogBlock>();
  block->callback = std::move(callback);
  int id;
  {
    std::lock_guard<std::mutex> lock(impl.mutex);
    id = impl.next_block++;
  }
  std::vector<std::uint8_t> q = {kLogCreateV2, static_cast<std::uint8_t>(id)};
  int bytes = 0;
  for (const auto& name : variables) {
    const TocElement* e = impl.log_toc.find(name);
    if (!e) throw ClientError("no log variable named '" + name + "'");
    bytes += log_type_size(e->type);
    block->types.push_back(e->type & 0x0F);
    q.push_back(static_cast<std::uint8_t>((e->type & 0x0F) | ((e->type & 0x0F) << 4)));
    push_u16(q, e->id);
  }
  if (bytes > 26) throw ClientError("log block of " + std::to_string(bytes) + " bytes (max 26)");
  if (q.size() > fw::kCrtpMaxPayload) throw ClientError("too many variables for one log block");
  // cflib's period: 10 ms units, 1..255.
  const int period = std::max(1, std::min(255, period_ms / 10));
  {
    std::lock_guard<std::mutex> lock(impl.mutex);
    impl.blocks[id] = block;
  }
  const std::uint8_t created = impl.log_control(q, "creating log block " + std::to_string(id));
  if (created != 0)
    throw ClientError("creating log block " + std::to_string(id) + ": " + errno_text(created));
  const std::uint8_t started = impl.log_control(
      {kLogStart, static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(period)},
      "starting log block " + std::to_string(id));
  if (started != 0)
    throw ClientError("starting log block " + std::to_string(id) + ": " + errno_text(started));
  return id;
}

void Crazyflie::stop_log_block(int id) {
  impl_->log_control({kLogStop, static_cast<std::uint8_t>(id)}, "stopping log block");
}

void Crazyflie::delete_log_block(int id) {
  impl_->log_control({kLogDelete, static_cast<std::uint8_t>(id)}, "deleting log block");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->blocks.erase(id);
}

void Crazyflie::takeoff(double h, double d, std::optional<double> yaw, std::uint8_t g) {
  send(packets::hl_takeoff(h, d, yaw, g));
}
void Crazyflie::land(double h, double d, std::optional<double> yaw, std::uint8_t g) {
  send(packets::hl_land(h, d, yaw, g));
}
void Crazyflie::go_to(double x, double y, double z, double yaw, double d, bool rel, bool lin,
                      std::uint8_t g) {
  send(packets::hl_go_to(x, y, z, yaw, d, rel, lin, g));
}
void Crazyflie::stop(std::uint8_t g) { send(packets::hl_stop(g)); }
void Crazyflie::set_group_mask(std::uint8_t mask) { send(packets::hl_set_group_mask(mask)); }
void Crazyflie::start_trajectory(std::uint8_t id, double ts, bool rel, bool rev, std::uint8_t g) {
  send(packets::hl_start_trajectory(id, ts, rel, false, rev, g));
}
void Crazyflie::define_trajectory(std::uint8_t id, std::uint32_t offset, std::uint8_t pieces) {
  send(packets::hl_define_trajectory(id, offset, pieces));
}

void Crazyflie::send_setpoint(double r, double p, double y, std::uint16_t t) {
  send(packets::setpoint_rpyt(r, p, y, t));
}
void Crazyflie::send_hover_setpoint(double vx, double vy, double yr, double z) {
  send(packets::setpoint_hover(vx, vy, yr, z));
}
void Crazyflie::send_position_setpoint(double x, double y, double z, double yaw) {
  send(packets::setpoint_position(x, y, z, yaw));
}
void Crazyflie::send_velocity_world_setpoint(double vx, double vy, double vz, double yr) {
  send(packets::setpoint_velocity_world(vx, vy, vz, yr));
}
void Crazyflie::send_stop_setpoint() { send(packets::setpoint_stop()); }
void Crazyflie::send_notify_setpoints_stop(std::uint32_t ms) {
  send(packets::notify_setpoints_stop(ms));
}
void Crazyflie::send_extpos(double x, double y, double z) { send(packets::ext_position(x, y, z)); }
void Crazyflie::send_extpose(double x, double y, double z, const std::array<double, 4>& q) {
  send(packets::ext_pose(x, y, z, q));
}

void Crazyflie::write_memory(std::uint8_t id, std::uint32_t address,
                             const std::vector<std::uint8_t>& data) {
  // cflib writes in chunks of 25 bytes, each acknowledged before the next.
  for (std::size_t at = 0; at < data.size(); at += kMemWriteChunk) {
    const std::uint32_t addr = address + static_cast<std::uint32_t>(at);
    std::vector<std::uint8_t> q = {id};
    push_u32(q, addr);
    const std::size_t n = std::min(kMemWriteChunk, data.size() - at);
    q.insert(q.end(), data.begin() + at, data.begin() + at + n);
    const CrtpPacket r = impl_->request(
        bytes_packet(CrtpPort::Mem, 2, q),
        [id, addr](const CrtpPacket& p) {
          return on(p, CrtpPort::Mem, 2) && p.size >= 6 && p.data[0] == id && u32_at(p, 1) == addr;
        },
        "memory write at " + std::to_string(addr));
    if (r.data[5] != 0)
      throw ClientError("memory write at " + std::to_string(addr) + ": " + errno_text(r.data[5]));
  }
}

std::vector<std::uint8_t> Crazyflie::read_memory(std::uint8_t id, std::uint32_t address,
                                                 std::uint32_t n) {
  std::vector<std::uint8_t> out;
  while (out.size() < n) {
    const std::uint32_t addr = address + static_cast<std::uint32_t>(out.size());
    const std::uint8_t len =
        static_cast<std::uint8_t>(std::min<std::size_t>(kMemReadChunk, n - out.size()));
    std::vector<std::uint8_t> q = {id};
    push_u32(q, addr);
    q.push_back(len);
    const CrtpPacket r = impl_->request(
        bytes_packet(CrtpPort::Mem, 1, q),
        [id, addr](const CrtpPacket& p) {
          return on(p, CrtpPort::Mem, 1) && p.size >= 6 && p.data[0] == id && u32_at(p, 1) == addr;
        },
        "memory read at " + std::to_string(addr));
    if (r.data[5] != 0)
      throw ClientError("memory read at " + std::to_string(addr) + ": " + errno_text(r.data[5]));
    if (r.size < 6 + len)
      throw ClientError("memory read at " + std::to_string(addr) + ": short reply");
    out.insert(out.end(), r.data.begin() + 6, r.data.begin() + 6 + len);
  }
  return out;
}

std::uint32_t Crazyflie::upload_trajectory(const std::vector<Poly4dPiece>& pieces,
                                           std::uint32_t offset) {
  const MemoryInfo& mem = impl_->trajectory_memory();
  std::vector<std::uint8_t> data;
  auto put = [&data](float f) {
    std::uint8_t b[4];
    std::memcpy(b, &f, 4);
    data.insert(data.end(), b, b + 4);
  };
  for (const auto& piece : pieces) {
    for (float c : piece.x) put(c);
    for (float c : piece.y) put(c);
    for (float c : piece.z) put(c);
    for (float c : piece.yaw) put(c);
    put(piece.duration_s);
  }
  if (offset + data.size() > mem.size)
    throw ClientError("trajectory of " + std::to_string(data.size()) + " bytes at " +
                      std::to_string(offset) + " exceeds the memory (" + std::to_string(mem.size) +
                      " bytes)");
  write_memory(mem.id, offset, data);
  return static_cast<std::uint32_t>(data.size());
}

std::string Crazyflie::console() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->console_text;
}

void Crazyflie::send(const fw::CrtpPacket& packet) { impl_->link->send(packet); }

std::uint64_t Crazyflie::unclaimed_packets() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->unclaimed;
}

}  // namespace crazysim::client
