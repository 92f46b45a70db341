// Built against an installed crazysim: the client library links, and asking a port where
// no simulated drone listens fails as a named ClientError (not a hang, not a crash).
#include <cstdio>

#include "runtime/client/crazyflie.h"

int main() {
  crazysim::client::ClientOptions options;
  options.request_timeout_ms = 20;
  options.attempts = 2;
  crazysim::client::Crazyflie cf("udp://127.0.0.1:19849", options);
  try {
    cf.connect();
  } catch (const crazysim::client::ClientError& e) {
    std::printf("no drone: %s\n", e.what());
    return 0;
  }
  std::printf("connected to nothing?\n");
  return 1;
}
