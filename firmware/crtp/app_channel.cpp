#include "firmware/crtp/app_channel.h"

#include <cstring>

#include "firmware/crtp/platform_service.h"

namespace crazysim::fw {

void AppChannel::incoming(const CrtpPacket& p) {
  if (count_ == kQueueSize) {
    overflow_ = true;
    return;
  }
  queue_[(head_ + count_) % kQueueSize] = p;
  ++count_;
}

std::size_t AppChannel::receive(void* buffer, std::size_t max_length) {
  if (count_ == 0) return 0;
  const CrtpPacket& p = queue_[head_];
  const std::size_t n = max_length < p.size ? max_length : p.size;
  std::memcpy(buffer, p.data.data(), n);
  head_ = (head_ + 1) % kQueueSize;
  --count_;
  return n;
}

void AppChannel::send(const void* data, std::size_t length, std::vector<CrtpPacket>& out) const {
  out.push_back(CrtpPacket::make(CrtpPort::Platform, PlatformService::kAppChannel, data,
                                 length > kMtu ? kMtu : length));
}

bool AppChannel::has_overflow_occurred() {
  const bool o = overflow_;
  overflow_ = false;
  return o;
}

}  // namespace crazysim::fw
