// event_groups.h: 24 flag bits per group. A blocked waiter is registered with its group;
// setting bits releases every waiter they satisfy, then clears the bits those waiters asked
// to clear, so that several tasks waiting on one bit (or meeting at xEventGroupSync) are
// all released, as the kernel releases them.
#include <algorithm>
#include <cstdint>
#include <memory>

#include "event_groups.h"
#include "firmware/sdk/app_context.h"
#include "firmware/sdk/sdk_wait.h"

using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;
using crazysim::fw::sdk::SdkEventGroup;
using crazysim::fw::sdk::wait_for;

namespace {

// The top 8 of the 32 bits are the kernel's own (configUSE_16_BIT_TICKS 0).
constexpr std::uint32_t kUsableBits = 0x00ffffffu;

SdkEventGroup* as_group(EventGroupHandle_t g) { return static_cast<SdkEventGroup*>(g); }

bool satisfied(std::uint32_t value, std::uint32_t wanted, bool all) {
  return all ? (value & wanted) == wanted : (value & wanted) != 0;
}

EventGroupHandle_t create() {
  AppContext* c = current();
  if (c == nullptr) return nullptr;
  c->event_groups.push_back(std::make_unique<SdkEventGroup>());
  return c->event_groups.back().get();
}

EventBits_t set_bits(SdkEventGroup& g, std::uint32_t bits) {
  g.bits |= bits & kUsableBits;
  std::uint32_t clear = 0;
  for (SdkEventGroup::Waiter* w : g.waiters) {
    if (w->released || !satisfied(g.bits, w->bits, w->all)) continue;
    w->released = true;
    w->value = g.bits;
    if (w->clear) clear |= w->bits;
  }
  g.bits &= ~clear;
  return g.bits;
}

// Blocks until released or `ticks` run out; the group's value then (see event_groups.h).
EventBits_t block(SdkEventGroup& g, std::uint32_t wanted, bool clear, bool all, TickType_t ticks) {
  SdkEventGroup::Waiter w;
  w.bits = wanted;
  w.all = all;
  w.clear = clear;
  g.waiters.push_back(&w);
  wait_for(ticks, [&w] { return w.released; });
  if (w.group_deleted) return w.value;
  g.waiters.erase(std::find(g.waiters.begin(), g.waiters.end(), &w));
  return w.released ? w.value : g.bits;
}

}  // namespace

extern "C" {

EventGroupHandle_t xEventGroupCreate(void) { return create(); }
EventGroupHandle_t xEventGroupCreateStatic(StaticEventGroup_t*) { return create(); }

// Tasks blocked on the group are released with its bits at the time.
void vEventGroupDelete(EventGroupHandle_t handle) {
  AppContext* c = current();
  SdkEventGroup* g = as_group(handle);
  if (c == nullptr || g == nullptr) return;
  for (SdkEventGroup::Waiter* w : g->waiters) {
    w->released = true;
    w->group_deleted = true;
    w->value = g->bits;
  }
  auto& list = c->event_groups;
  list.erase(std::remove_if(list.begin(), list.end(),
                            [g](const std::unique_ptr<SdkEventGroup>& p) { return p.get() == g; }),
             list.end());
}

EventBits_t xEventGroupWaitBits(EventGroupHandle_t handle, const EventBits_t bits,
                                const BaseType_t clear_on_exit, const BaseType_t wait_for_all,
                                TickType_t ticks) {
  SdkEventGroup* g = as_group(handle);
  const std::uint32_t wanted = bits & kUsableBits;
  if (g == nullptr || wanted == 0) return 0;
  const std::uint32_t value = g->bits;
  if (satisfied(value, wanted, wait_for_all != pdFALSE)) {
    if (clear_on_exit != pdFALSE) g->bits &= ~wanted;
    return value;
  }
  if (ticks == 0) return value;
  return block(*g, wanted, clear_on_exit != pdFALSE, wait_for_all != pdFALSE, ticks);
}

EventBits_t xEventGroupSetBits(EventGroupHandle_t handle, const EventBits_t bits) {
  SdkEventGroup* g = as_group(handle);
  return g ? set_bits(*g, bits) : 0;
}

EventBits_t xEventGroupClearBits(EventGroupHandle_t handle, const EventBits_t bits) {
  SdkEventGroup* g = as_group(handle);
  if (g == nullptr) return 0;
  const std::uint32_t before = g->bits;
  g->bits &= ~(bits & kUsableBits);
  return before;
}

EventBits_t xEventGroupGetBits(EventGroupHandle_t handle) {
  SdkEventGroup* g = as_group(handle);
  return g ? g->bits : 0;
}

BaseType_t xEventGroupSetBitsFromISR(EventGroupHandle_t handle, const EventBits_t bits,
                                     BaseType_t* woken) {
  if (woken != nullptr) *woken = pdFALSE;
  SdkEventGroup* g = as_group(handle);
  if (g == nullptr) return pdFAIL;
  set_bits(*g, bits);
  return pdPASS;
}

BaseType_t xEventGroupClearBitsFromISR(EventGroupHandle_t handle, const EventBits_t bits) {
  if (as_group(handle) == nullptr) return pdFAIL;
  xEventGroupClearBits(handle, bits);
  return pdPASS;
}

EventBits_t xEventGroupGetBitsFromISR(EventGroupHandle_t handle) {
  return xEventGroupGetBits(handle);
}

EventBits_t xEventGroupSync(EventGroupHandle_t handle, const EventBits_t set,
                            const EventBits_t wait_bits, TickType_t ticks) {
  SdkEventGroup* g = as_group(handle);
  const std::uint32_t wanted = wait_bits & kUsableBits;
  if (g == nullptr) return 0;
  const std::uint32_t value = g->bits | (set & kUsableBits);
  set_bits(*g, set);
  // The last to arrive completes the rendezvous itself: it clears what it waited for.
  if (wanted != 0 && (value & wanted) == wanted) {
    g->bits &= ~wanted;
    return value;
  }
  if (ticks == 0) return g->bits;
  return block(*g, wanted, true, true, ticks);
}

}  // extern "C"
