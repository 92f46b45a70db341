// The real firmware beside crazysim's re-implementation, for differential tests: the
// vendored crazyflie-firmware release (../shared/vendor/crazyflie-firmware from the source
// tree, or /work/shared/vendor/...) built by runtime/fwbuild into firmware.so (cached; one
// build at a time across test processes) and loaded as a private copy, so that each test
// starts from the module's initial globals. Only pure functions are called: nothing of the
// firmware's tasks runs. Its params and logs are reached through its own TOC (the
// addresses its PARAM_ADD/LOG_ADD entries hold), so a test reads what a client of the real
// drone would read.
//
// Without the vendored release a test says "SKIP: ..." (GTEST_SKIP; CTest reports the test
// as skipped).
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

#include "runtime/fwbuild/firmware_module.h"

namespace crazysim::test {

class RealFirmware {
 public:
  // A fresh private copy of the real firmware's module, or nullptr with *why set: "SKIP: ..."
  // when the vendored release is absent, otherwise why it could not be built or loaded.
  static std::unique_ptr<RealFirmware> load(std::string* why);
  // The vendored checkout's folder ("" when absent).
  static std::string checkout();

  // A function or global of the module by its C name (nullptr if absent).
  void* symbol(const char* name) const { return module_.symbol(name); }
  template <typename F>
  F function(const char* name) const {
    return reinterpret_cast<F>(symbol(name));
  }
  // The variable behind a param or log ("group.name"), nullptr if the TOC has no such entry.
  void* param(const std::string& name) const;
  void* log(const std::string& name) const;
  float log_float(const std::string& name) const;
  void set_param_float(const std::string& name, float v) const;

 private:
  rt::fwbuild::FirmwareModule module_;
  rt::fwbuild::FirmwareToc toc_;
};

}  // namespace crazysim::test

// In a TEST body: `REAL_FIRMWARE(fw);` declares `fw` (a std::unique_ptr<RealFirmware>), or
// skips the test without the vendored release, or fails it when the release does not build.
#define REAL_FIRMWARE(fw)                                         \
  std::string fw##_why;                                           \
  auto fw = ::crazysim::test::RealFirmware::load(&fw##_why);      \
  if (!fw) {                                                      \
    if (fw##_why.rfind("SKIP", 0) == 0) GTEST_SKIP() << fw##_why; \
    FAIL() << fw##_why;                                           \
  }
