// The link step's pieces that need no checkout: the generated version file and the
// linker's undefined references turned into located errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "runtime/fwbuild/firmware_build.h"

namespace crazysim::rt::fwbuild {
namespace {

namespace fs = std::filesystem;

TEST(FirmwareLink, UndefinedReferencesNameTheSymbolAndItsObject) {
  const std::string log =
      "/usr/bin/ld: /c/h.tmp-1/obj/src/modules/src/system.c.o: in function `systemInit':\n"
      "/w/src/modules/src/system.c:120: undefined reference to `motorsInit'\n"
      "/usr/bin/ld: /c/h.tmp-1/obj/src/modules/src/system.c.o: in function `systemTask':\n"
      "/w/src/modules/src/system.c:200: undefined reference to `motorsInit'\n"
      "/usr/bin/ld: /c/h.tmp-1/obj/src/hal/src/sensors.c.o:(.data.rel+0x8): undefined "
      "reference to `sensorsBmi088Bmp3xxInit_I2C'\n"
      "collect2: error: ld returned 1 exit status\n";
  const auto errors = undefined_symbols(log, "/c/h.tmp-1");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "link: undefined symbol motorsInit (used by src/modules/src/system.c)");
  EXPECT_EQ(errors[1],
            "link: undefined symbol sensorsBmi088Bmp3xxInit_I2C (used by src/hal/src/sensors.c)");
}

TEST(FirmwareLink, VersionOfACheckoutWithoutGitOrBuildInfo) {
  const fs::path dir = fs::temp_directory_path() / "crazysim_version_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string v = version_source(dir);
  EXPECT_NE(v.find("const char *V_STAG = \"NA\";"), std::string::npos) << v;
  EXPECT_NE(v.find("const bool V_PRODUCTION_RELEASE = false;"), std::string::npos);
  EXPECT_NE(v.find("const uint32_t V_REVISION_0 = 0x0;"), std::string::npos);
  EXPECT_NE(v.find("PARAM_ADD_CORE(PARAM_UINT8 | PARAM_RONLY, modified, &V_MODIFIED)"),
            std::string::npos);

  std::ofstream(dir / "build_info.json") << "{\n  \"tag\": \"2026.08\"\n}\n";
  v = version_source(dir);
  EXPECT_NE(v.find("const char *V_STAG = \"2026.08\";"), std::string::npos) << v;
  EXPECT_NE(v.find("const bool V_PRODUCTION_RELEASE = true;"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crazysim::rt::fwbuild
