// Flies a fleet served by `crazysim serve` with the C++ client, as a cflib script
// would: connect to every drone at once, log each one's height, take off, fly a
// small square in formation, land.
//
//   crazysim serve scenarios/fleet.scn &          # prints udp://127.0.0.1:19850 ...
//   example_fly_fleet --drones 16 --base-port 19850
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "runtime/client/crazyflie.h"

using crazysim::client::ClientError;
using crazysim::client::ClientOptions;
using crazysim::client::Crazyflie;
using crazysim::client::TocCache;

namespace {

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fly a fleet served by `crazysim serve` with the C++ client"};
  int drones = 4;
  int base_port = 19850;
  std::string host = "127.0.0.1";
  double height_m = 1.0;
  app.add_option("--drones", drones, "how many drones (ports base .. base + n - 1)");
  app.add_option("--base-port", base_port, "UDP port of the first drone");
  app.add_option("--host", host, "address of the server");
  app.add_option("--height", height_m, "flight height, m");
  CLI11_PARSE(app, argc, argv);

  // Written by the clients' receiver threads: declared before the fleet, so it outlives it.
  std::mutex mutex;
  std::vector<double> z(drones, 0.0), z_max(drones, 0.0);

  // One TOC cache for the fleet: every drone runs the same firmware, so after the first
  // download the others only ask for the CRC (as cflib does with its cache directory).
  ClientOptions options;
  options.cache = std::make_shared<TocCache>();
  std::vector<std::unique_ptr<Crazyflie>> fleet;
  for (int k = 0; k < drones; ++k)
    fleet.push_back(std::make_unique<Crazyflie>(
        "udp://" + host + ":" + std::to_string(base_port + k), options));

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::future<void>> connecting;
  for (auto& cf : fleet)
    connecting.push_back(std::async(std::launch::async, [&cf] { cf->connect(); }));
  try {
    for (auto& c : connecting) c.get();
  } catch (const ClientError& e) {
    std::fprintf(stderr, "fly_fleet: %s\n", e.what());
    return 1;
  }
  std::printf("connected to %d drones in %.2f s\n", drones,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  // Height of every drone at 10 Hz, from its own estimate.
  for (int k = 0; k < drones; ++k)
    fleet[k]->start_log_block({"stateEstimate.z"}, 100,
                              [&, k](std::uint32_t, const std::vector<double>& v) {
                                std::lock_guard<std::mutex> lock(mutex);
                                z[k] = v[0];
                                z_max[k] = std::max(z_max[k], v[0]);
                              });

  for (auto& cf : fleet) cf->takeoff(height_m, 2.0);
  sleep_s(2.5);
  const double side = 0.3;  // m, relative moves around a square
  const double moves[4][2] = {{side, 0}, {0, side}, {-side, 0}, {0, -side}};
  for (const auto& m : moves) {
    for (auto& cf : fleet) cf->go_to(m[0], m[1], 0, 0, 1.0, /*relative=*/true);
    sleep_s(1.2);
  }
  for (auto& cf : fleet) cf->land(0.0, 2.0);
  sleep_s(2.5);

  int ok = 0;
  std::lock_guard<std::mutex> lock(mutex);
  for (int k = 0; k < drones; ++k) {
    const bool flew = z_max[k] > 0.8 * height_m && z[k] < 0.1;
    ok += flew;
    std::printf("drone %2d: highest %.2f m, now %.2f m%s\n", k, z_max[k], z[k],
                flew ? "" : "  (did not fly and land)");
  }
  std::printf("%d of %d drones took off and landed\n", ok, drones);
  return ok == drones ? 0 : 1;
}
