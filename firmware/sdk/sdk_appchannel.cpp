// app_channel.h: packets of up to 30 bytes on CRTP port 13 channel 2, both directions.
// The packets go through the drone's AppChannel (firmware/crtp/app_channel.h: the real
// queue of 10); receiving waits on simulated time (the calling task sleeps a tick at a time).
#include <algorithm>
#include <cstring>

#include "app_channel.h"
#include "firmware/crtp.h"
#include "firmware/crtp/platform_service.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"
#include "task.h"

using crazysim::fw::CrtpPacket;
using crazysim::fw::CrtpPort;
using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;

namespace {

int send(void* data, std::size_t length) {
  AppContext* c = current();
  if (c == nullptr || c->stack == nullptr || data == nullptr) return 0;
  const std::size_t before = c->stack->outbox.size();
  c->stack->app_channel.send(data, length, c->stack->outbox);
  c->stack->count_sent(before);
  return 1;
}

}  // namespace

extern "C" {

// The simulated link queues every packet (the radio model applies its bandwidth), so a
// send never finds the queue full.
int appchannelSendDataPacket(void* data, size_t length) { return send(data, length); }
void appchannelSendDataPacketBlock(void* data, size_t length) { send(data, length); }
void appchannelSendPacket(void* data, size_t length) { send(data, length); }

size_t appchannelReceiveDataPacket(void* buffer, size_t max_length, int timeout_ms) {
  AppContext* c = current();
  if (c == nullptr || c->stack == nullptr) return 0;
  const std::uint32_t start = c->stack->tick_count();
  auto& channel = c->stack->app_channel;
  while (channel.queued() == 0) {
    const bool forever = timeout_ms < 0;
    if (!forever && c->stack->tick_count() - start >= static_cast<std::uint32_t>(timeout_ms)) {
      return 0;
    }
    if (c->tasks == nullptr || !c->tasks->in_task()) return 0;  // cannot wait here
    vTaskDelay(1);
  }
  if (buffer == nullptr) return 0;
  return channel.receive(buffer, max_length);
}

size_t appchannelReceivePacket(void* buffer, size_t max_length, int timeout_ms) {
  return appchannelReceiveDataPacket(buffer, max_length, timeout_ms);
}

bool appchannelHasOverflowOccurred(void) {
  AppContext* c = current();
  if (c == nullptr || c->stack == nullptr) return false;
  return c->stack->app_channel.has_overflow_occurred();
}

bool appchannelHasOverflowOccured(void) { return appchannelHasOverflowOccurred(); }

}  // extern "C"
