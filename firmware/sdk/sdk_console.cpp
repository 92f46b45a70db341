// console.h and debug.h: text to the CRTP console port, sent as the firmware sends it (a
// packet at each newline or every 30 bytes).
#include <cstdarg>
#include <cstdio>
#include <string>

#include "console.h"
#include "firmware/crtp.h"
#include "firmware/sdk/app_context.h"

using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;

namespace {

void put(AppContext& c, char ch) {
  c.console_pending.push_back(ch);
  if (ch == '\n' || c.console_pending.size() >= crazysim::fw::kCrtpMaxPayload) {
    crazysim::fw::sdk::console_flush(c);
  }
}

}  // namespace

extern "C" {

int consolePutchar(int ch) {
  if (AppContext* c = current()) put(*c, static_cast<char>(ch));
  return static_cast<unsigned char>(ch);
}

int consolePutcharFromISR(int ch) { return consolePutchar(ch); }

int consolePuts(const char* str) {
  AppContext* c = current();
  if (c == nullptr || str == nullptr) return 0;
  int n = 0;
  for (; str[n] != 0; ++n) put(*c, str[n]);
  return n;
}

void consoleFlush(void) {
  if (AppContext* c = current()) crazysim::fw::sdk::console_flush(*c);
}

bool consoleTest(void) { return true; }

int consolePrintf(const char* fmt, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < 0) return n;
  if (static_cast<std::size_t>(n) < sizeof buf) return consolePuts(buf);
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(ap, fmt);
  std::vsnprintf(big.data(), big.size(), fmt, ap);
  va_end(ap);
  return consolePuts(big.c_str());
}

}  // extern "C"
