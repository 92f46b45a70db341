#include "tests/firmware/differential/real_firmware.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "runtime/fwbuild/firmware_build.h"

namespace crazysim::test {

namespace {
namespace fs = std::filesystem;

// The module, built once per process (under a lock shared by the test processes, which
// may run in parallel against the same cache).
const rt::fwbuild::FirmwareBuildResult& built(const std::string& checkout) {
  static const rt::fwbuild::FirmwareBuildResult result = [&] {
    const fs::path cache = rt::fwbuild::default_firmware_cache_dir();
    std::error_code ec;
    fs::create_directories(cache, ec);
    const int lock = ::open((cache / "differential_tests.lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (lock >= 0) ::flock(lock, LOCK_EX);
    rt::fwbuild::FirmwareBuildOptions options;
    options.jobs = 2;
    auto r = rt::fwbuild::build_firmware(checkout, options);
    if (lock >= 0) ::close(lock);  // releases the lock
    return r;
  }();
  return result;
}

const rt::fwbuild::TocEntry* find(const std::vector<rt::fwbuild::TocEntry>& table,
                                  const std::string& name) {
  for (const auto& e : table) {
    if (e.full_name() == name) return &e;
  }
  return nullptr;
}
}  // namespace

std::string RealFirmware::checkout() {
  std::vector<fs::path> candidates;
  if (const char* src = std::getenv("CRAZYSIM_SOURCE_DIR")) {
    candidates.push_back(fs::path(src) / ".." / "shared" / "vendor" / "crazyflie-firmware");
  }
#ifdef CRAZYSIM_SOURCE_DIR
  candidates.push_back(fs::path(CRAZYSIM_SOURCE_DIR) / ".." / "shared" / "vendor" /
                       "crazyflie-firmware");
#endif
  candidates.push_back("/work/shared/vendor/crazyflie-firmware");
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::exists(c / "Kconfig", ec)) return fs::weakly_canonical(c, ec).string();
  }
  return "";
}

std::unique_ptr<RealFirmware> RealFirmware::load(std::string* why) {
  const std::string dir = checkout();
  if (dir.empty()) {
    *why =
        "SKIP: no vendored crazyflie-firmware release (../shared/vendor/crazyflie-firmware); "
        "the real firmware is not compared";
    return nullptr;
  }
  const auto& r = built(dir);
  if (!r.ok || r.module.empty()) {
    *why = "the vendored release " + dir + " does not build:\n" + r.log;
    for (const auto& e : r.errors) *why += e + "\n";
    return nullptr;
  }
  auto fw = std::make_unique<RealFirmware>();
  if (!fw->module_.open(r.module, why)) return nullptr;
  if (!fw->module_.read_toc(&fw->toc_, why)) return nullptr;
  return fw;
}

void* RealFirmware::param(const std::string& name) const {
  const auto* e = find(toc_.params, name);
  return e == nullptr ? nullptr : e->address;
}

void* RealFirmware::log(const std::string& name) const {
  const auto* e = find(toc_.logs, name);
  return e == nullptr ? nullptr : e->address;
}

float RealFirmware::log_float(const std::string& name) const {
  const void* p = log(name);
  EXPECT_NE(p, nullptr) << "the real firmware has no log " << name;
  float v = 0;
  if (p != nullptr) std::memcpy(&v, p, sizeof v);
  return v;
}

void RealFirmware::set_param_float(const std::string& name, float v) const {
  void* p = param(name);
  EXPECT_NE(p, nullptr) << "the real firmware has no param " << name;
  if (p != nullptr) std::memcpy(p, &v, sizeof v);
}

}  // namespace crazysim::test
