// The app channel (app_channel.c): CRTP port 13 channel 2 carries raw packets of up to 30
// bytes between a client and an on-board app. Incoming packets wait in a queue of 10 (one
// more is dropped and sets the overflow flag, as the real queue does); an app sends with
// send(), which the stack puts in its outbox on port 13 channel 2.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

class AppChannel {
 public:
  static constexpr std::size_t kMtu = 30;        // APPCHANNEL_MTU
  static constexpr std::size_t kQueueSize = 10;  // the real rx queue

  // A packet from the radio on port 13 channel 2.
  void incoming(const CrtpPacket& p);
  // appchannelReceiveDataPacket without waiting: copies the oldest packet (at most
  // `max_length` bytes) and returns its length, or 0 when none is queued.
  std::size_t receive(void* buffer, std::size_t max_length);
  // appchannelSendDataPacket: the first kMtu bytes of `data` go to the client.
  void send(const void* data, std::size_t length, std::vector<CrtpPacket>& out) const;
  // appchannelHasOverflowOccurred: true once after a packet was dropped.
  bool has_overflow_occurred();
  std::size_t queued() const { return count_; }

 private:
  std::array<CrtpPacket, kQueueSize> queue_{};
  std::size_t head_ = 0, count_ = 0;
  bool overflow_ = false;
};

}  // namespace crazysim::fw
