#include "runtime/fwbuild/module_loader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace crazysim::rt::fwbuild {
namespace {

template <typename F>
F fn(const LoadedModule& m, const char* name) {
  return reinterpret_cast<F>(m.symbol(name));
}

std::unique_ptr<LoadedModule> load_probe() {
  std::string error;
  auto m = LoadedModule::load(CRAZYSIM_LOADER_PROBE, &error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

TEST(ModuleLoader, ACopyIsRelocatedInitialisedAndCallsIntoTheProcess) {
  auto m = load_probe();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(*static_cast<int*>(m->symbol("probe_data")), 42);
  EXPECT_EQ(*static_cast<int*>(m->symbol("probe_bss")), 0);
  EXPECT_EQ(*static_cast<int*>(m->symbol("probe_constructed")), 7);  // its constructor ran
  const auto names = *static_cast<const char* const* const*>(m->symbol("probe_names"));
  EXPECT_STREQ(names[1], "beta");  // a pointer table, relocated
  EXPECT_EQ(fn<int (*)(int, int)>(*m, "probe_add")(1, 2), 7);
  EXPECT_FLOAT_EQ(fn<float (*)(float)>(*m, "probe_sqrt")(9.0f), 3.0f);  // libm
  char text[16];
  EXPECT_EQ(fn<int (*)(char*, int, int)>(*m, "probe_format")(text, sizeof text, 5), 3);  // libc
  EXPECT_STREQ(text, "v=5");
  EXPECT_EQ(m->symbol("no_such_symbol"), nullptr);
}

// Every C global is the copy's own; the code is one: both copies' code segments are the
// same physical pages (the kernel counts them as mapped more than once).
TEST(ModuleLoader, CopiesHaveTheirOwnDataAndShareTheirCode) {
  auto a = load_probe();
  auto b = load_probe();
  ASSERT_TRUE(a && b);
  *static_cast<int*>(a->symbol("probe_data")) = 1;
  EXPECT_EQ(fn<int (*)()>(*a, "probe_bump")(), 1);
  EXPECT_EQ(fn<int (*)()>(*a, "probe_bump")(), 2);
  EXPECT_EQ(fn<int (*)()>(*b, "probe_bump")(), 1);
  EXPECT_EQ(*static_cast<int*>(b->symbol("probe_data")), 42);
  EXPECT_EQ(fn<int (*)(int, int)>(*b, "probe_add")(2, 2), 8);

  // The executable mapping that holds b's probe_add, from /proc/self/smaps.
  const auto code = reinterpret_cast<std::uintptr_t>(b->symbol("probe_add"));
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false, found = false;
  // Shared: mapped more than once (dirty too while the linker's pages are not written
  // back); private: a copy of its own, which code must never get.
  long shared_kib = 0, private_kib = 0;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char perms[8] = {};
    if (std::sscanf(line.c_str(), "%lx-%lx %7s", &lo, &hi, perms) == 3 && line.find(':') > 10) {
      inside = code >= lo && code < hi;
      if (inside) {
        found = true;
        EXPECT_EQ(perms[2], 'x') << line;
        EXPECT_NE(line.find("loader_probe"), std::string::npos) << line;  // file-backed
      }
      continue;
    }
    if (!inside) continue;
    if (line.rfind("Shared_Clean:", 0) == 0 || line.rfind("Shared_Dirty:", 0) == 0)
      shared_kib += std::stol(line.substr(13));
    if (line.rfind("Private_Clean:", 0) == 0 || line.rfind("Private_Dirty:", 0) == 0)
      private_kib += std::stol(line.substr(14));
  }
  ASSERT_TRUE(found);
  EXPECT_GT(shared_kib, 0);  // the page of probe_add, mapped by both copies
  EXPECT_EQ(private_kib, 0);
}

// Below 2 GiB, where the firmware's casts of pointers to uint32_t keep them.
TEST(ModuleLoader, ACopyLiesInTheLowAddressSpace) {
  auto m = load_probe();
  ASSERT_NE(m, nullptr);
  for (const char* s : {"probe_data", "probe_bss", "probe_add"}) {
    const auto p = reinterpret_cast<std::uintptr_t>(m->symbol(s));
    EXPECT_LT(p, std::uintptr_t{1} << 31) << s;
    EXPECT_TRUE(m->contains(m->symbol(s))) << s;
  }
  int on_the_stack = 0;
  EXPECT_FALSE(m->contains(&on_the_stack));
}

TEST(ModuleLoader, AFaultsAddressIsDescribedByItsFunctionStaticOnesToo) {
  auto m = load_probe();
  ASSERT_NE(m, nullptr);
  auto* add = static_cast<char*>(m->symbol("probe_add"));
  EXPECT_EQ(m->describe(add), "probe_add+0x0");
  EXPECT_EQ(m->describe(add + 1), "probe_add+0x1");
  void* private_fn = fn<void* (*)()>(*m, "probe_private_function")();
  EXPECT_EQ(m->describe(private_fn), "add_in_private+0x0");
  int outside = 0;
  EXPECT_EQ(m->describe(&outside), "");
}

TEST(ModuleLoader, AMissingSymbolOrFileIsNamed) {
  std::string error;
  EXPECT_EQ(LoadedModule::load(CRAZYSIM_LOADER_UNDEFINED, &error), nullptr);
  EXPECT_EQ(error, "undefined symbol: crazysim_test_no_such_function");
  EXPECT_EQ(LoadedModule::load("/nonexistent/firmware.so", &error), nullptr);
  EXPECT_NE(error.find("cannot open /nonexistent/firmware.so"), std::string::npos) << error;
  // Not a shared object: a text file.
  EXPECT_EQ(LoadedModule::load(CRAZYSIM_SOURCE_DIR "/CMakeLists.txt", &error), nullptr);
  EXPECT_NE(error.find("not an x86-64 shared object"), std::string::npos) << error;
}

}  // namespace
}  // namespace crazysim::rt::fwbuild
