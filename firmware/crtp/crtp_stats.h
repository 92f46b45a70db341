// crtp.c's link statistics (crtp.rxRate, crtp.txRate): packets the CRTP layer took from the
// link and handed to it, as packets per second. Both rates are taken together, at a packet
// in either direction once more than 500 ms passed since the last ones (the first at the
// first packet), so a silent link keeps its last rates, as on the real firmware.
#pragma once

#include <cstdint>

#include "firmware/stats_counter.h"

namespace crazysim::fw {

class Registry;

class CrtpStats {
 public:
  static constexpr std::uint32_t kIntervalMs = 500;  // crtp.c's STATS_INTERVAL

  // A packet received from the link (null packets included: the nRF hands them over).
  void on_rx(std::uint32_t now_ms) {
    rx_.event();
    update(now_ms);
  }
  // `n` packets sent to the link at `now_ms`, one after the other.
  void on_tx(std::uint32_t n, std::uint32_t now_ms) {
    if (n == 0) return;
    tx_.event();
    update(now_ms);
    tx_.events(n - 1);  // the same millisecond: the rates, if just taken, are not due again
  }
  void register_logs(Registry& r);
  // Packets counted so far each way.
  std::uint32_t rx_count() const { return rx_.count(); }
  std::uint32_t tx_count() const { return tx_.count(); }

  std::uint16_t rxRate = 0, txRate = 0;  // packets/s

 private:
  void update(std::uint32_t now_ms) {
    if (rx_.update(now_ms)) rxRate = to_u16(rx_.rate());
    if (tx_.update(now_ms)) txRate = to_u16(tx_.rate());
  }
  // A burst (a client's hundred packets in the first millisecond) is a rate past what a u16
  // holds: crtp.c's cast is undefined there; here it reads 65535.
  static std::uint16_t to_u16(float rate) {
    return rate >= 65535.0f ? std::uint16_t{65535} : static_cast<std::uint16_t>(rate);
  }
  RateCounter rx_{kIntervalMs, 0}, tx_{kIntervalMs, 0};
};

}  // namespace crazysim::fw
