// A Crazyflie seen from the ground, as the Bitcraze Python library (cflib) sees it:
// connect() runs cflib's connection sequence (link source text, protocol version,
// log reset and log TOC, memory list, param TOC, every param value; TOCs by GET_INFO_V2
// then GET_ITEM_V2 per id, cached by CRC32), then params by name, log blocks with
// callbacks, the high-level commander, setpoints and trajectory upload through the
// memory port. Requests go one at a time, each waiting for its reply. Like cflib's UDP
// driver (needs_resending = False) a request is sent once by default, so a test that
// passes with the defaults would pass with cflib too; `attempts` > 1 resends after each
// timeout, for lossy radio profiles. A receiver thread dispatches packets; log callbacks
// run on it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/client/link.h"
#include "runtime/client/toc.h"

namespace crazysim::client {

// A request that got no (or a failing) answer; the message names the step.
class ClientError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ClientOptions {
  int request_timeout_ms = 100;     // resend a request after this long without its reply
  int attempts = 30;                // give up after this many sends
  std::shared_ptr<TocCache> cache;  // shared between clients; one of its own if null
};

struct MemoryInfo {
  std::uint8_t id = 0;
  std::uint8_t type = 0;  // 0x12 = trajectory memory
  std::uint32_t size = 0;
};

// One piece of a poly4d trajectory: coefficients constant first, yaw in rad.
struct Poly4dPiece {
  std::array<float, 8> x{}, y{}, z{}, yaw{};
  float duration_s = 0;
};

// Called with the firmware's timestamp (ms) and the block's values in the order asked.
using LogCallback = std::function<void(std::uint32_t timestamp_ms, const std::vector<double>&)>;

class Crazyflie {
 public:
  explicit Crazyflie(const std::string& uri, ClientOptions options = {});
  explicit Crazyflie(std::unique_ptr<Link> link, ClientOptions options = {});
  ~Crazyflie();
  Crazyflie(const Crazyflie&) = delete;
  Crazyflie& operator=(const Crazyflie&) = delete;

  // cflib's whole connection sequence; throws ClientError naming the step that failed.
  void connect();
  bool connected() const;
  int protocol_version() const;
  const Toc& log_toc() const;
  const Toc& param_toc() const;
  const std::vector<MemoryInfo>& memories() const;
  bool log_toc_from_cache() const;
  bool param_toc_from_cache() const;

  // --- params (names "group.name"); values as double in the firmware's units
  std::optional<double> param(const std::string& name) const;  // last known value
  double read_param(const std::string& name);                  // asks the drone
  void set_param(const std::string& name, double value);       // waits for the echo
  std::vector<std::string> param_names() const;

  // --- log blocks: returns the block id; the callback runs on the receiver thread.
  int start_log_block(const std::vector<std::string>& variables, int period_ms,
                      LogCallback callback);
  void stop_log_block(int block_id);
  void delete_log_block(int block_id);

  // --- high-level commander (fire and forget, as cflib)
  void takeoff(double height_m, double duration_s, std::optional<double> yaw_rad = {},
               std::uint8_t group_mask = 0);
  void land(double height_m, double duration_s, std::optional<double> yaw_rad = {},
            std::uint8_t group_mask = 0);
  void go_to(double x_m, double y_m, double z_m, double yaw_rad, double duration_s,
             bool relative = false, bool linear = false, std::uint8_t group_mask = 0);
  void stop(std::uint8_t group_mask = 0);
  void set_group_mask(std::uint8_t mask);
  void start_trajectory(std::uint8_t id, double time_scale = 1, bool relative = false,
                        bool reversed = false, std::uint8_t group_mask = 0);
  void define_trajectory(std::uint8_t id, std::uint32_t offset, std::uint8_t pieces);

  // --- setpoints and positions (fire and forget)
  void send_setpoint(double roll_deg, double pitch_deg, double yawrate_dps, std::uint16_t thrust);
  void send_hover_setpoint(double vx_mps, double vy_mps, double yawrate_dps, double z_m);
  void send_position_setpoint(double x_m, double y_m, double z_m, double yaw_deg);
  void send_velocity_world_setpoint(double vx, double vy, double vz, double yawrate_dps);
  void send_stop_setpoint();
  void send_notify_setpoints_stop(std::uint32_t remain_valid_ms = 0);
  void send_extpos(double x_m, double y_m, double z_m);
  void send_extpose(double x_m, double y_m, double z_m, const std::array<double, 4>& q_xyzw);

  // --- memory port
  void write_memory(std::uint8_t id, std::uint32_t address, const std::vector<std::uint8_t>& data);
  std::vector<std::uint8_t> read_memory(std::uint8_t id, std::uint32_t address, std::uint32_t n);
  // Writes the pieces to the first trajectory memory at `offset` (bytes) and returns the
  // bytes written; then call define_trajectory(id, offset, pieces.size()).
  std::uint32_t upload_trajectory(const std::vector<Poly4dPiece>& pieces, std::uint32_t offset = 0);

  // Console text received so far.
  std::string console() const;
  // Any packet, unchanged.
  void send(const fw::CrtpPacket& packet);
  // Packets received and not claimed by a request, a log block or the console.
  std::uint64_t unclaimed_packets() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crazysim::client
