// app-config and Kbuild as the firmware's build reads them.
#include "runtime/apps/app_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace crazysim::rt::apps {
namespace {

namespace fs = std::filesystem;

TEST(AppConfig, ParsesConfigLinesAndComments) {
  std::vector<std::string> errors;
  const AppConfig c = parse_app_config(
      "# comment\nCONFIG_APP_ENABLE=y\nCONFIG_APP_STACKSIZE=350\n\nCONFIG_X=n\nbad line\n",
      &errors);
  EXPECT_TRUE(c.enabled("CONFIG_APP_ENABLE"));
  EXPECT_FALSE(c.enabled("CONFIG_X"));
  EXPECT_FALSE(c.enabled("CONFIG_CONTROLLER_OOT"));
  EXPECT_EQ(c.values.at("CONFIG_APP_STACKSIZE"), "350");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("6:", 0), 0u);
  const std::string h = autoconf_header(c);
  EXPECT_NE(h.find("#define CONFIG_APP_ENABLE 1\n"), std::string::npos);
  EXPECT_NE(h.find("#define CONFIG_APP_STACKSIZE 350\n"), std::string::npos);
  EXPECT_EQ(h.find("CONFIG_X"), std::string::npos);
}

TEST(AppConfig, KbuildListsObjectsAndSubfoldersAsTheFirmwareExamples) {
  const fs::path dir = fs::temp_directory_path() / "crazysim_kbuild_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "src" / "sub");
  std::ofstream(dir / "Kbuild") << "obj-y += src/\n";
  std::ofstream(dir / "src" / "Kbuild")
      << "obj-y += main.o\nobj-y += sub/\nobj-$(CONFIG_EXTRA) += extra.o\nccflags-y += -Iinc\n";
  std::ofstream(dir / "src" / "sub" / "Kbuild") << "obj-y += helper.o\n";
  std::ofstream(dir / "src" / "main.c") << "";
  std::ofstream(dir / "src" / "extra.c") << "";
  std::ofstream(dir / "src" / "sub" / "helper.cpp") << "";
  std::ofstream(dir / "src" / "unlisted.c") << "";
  std::vector<std::string> errors;
  AppSources s = find_app_sources(dir.string(), AppConfig{}, &errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(s.files.size(), 2u);
  EXPECT_EQ(fs::path(s.files[0]).filename(), "main.c");
  EXPECT_EQ(fs::path(s.files[1]).filename(), "helper.cpp");
  ASSERT_EQ(s.cflags.size(), 1u);
  EXPECT_EQ(s.cflags[0], "-I" + (dir / "src" / "inc").string());

  AppConfig extra;
  extra.values["CONFIG_EXTRA"] = "y";
  s = find_app_sources(dir.string(), extra, &errors);
  EXPECT_EQ(s.files.size(), 3u);

  std::ofstream(dir / "src" / "Kbuild") << "obj-y += missing.o\n";
  s = find_app_sources(dir.string(), AppConfig{}, &errors);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("no source for `missing.o`"), std::string::npos);
  fs::remove_all(dir);
}

TEST(AppConfig, WithoutKbuildEverySourceUnderSrc) {
  const fs::path dir = fs::temp_directory_path() / "crazysim_nokbuild_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "src" / "a");
  std::ofstream(dir / "src" / "z.c") << "";
  std::ofstream(dir / "src" / "a" / "b.cpp") << "";
  std::ofstream(dir / "src" / "notes.txt") << "";
  std::vector<std::string> errors;
  const AppSources s = find_app_sources(dir.string(), AppConfig{}, &errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(s.files.size(), 2u);
  fs::remove_all(dir);
}

// Found by fuzz_app_config: a name with a NUL byte was cut there by the system (`\0x.o`
// found the folder itself as a source); a folder listed again was read again (`./ ./`
// read it 2^16 times). Both are located errors now.
TEST(AppConfig, NulBytesAndFoldersListedAgainAreErrors) {
  const fs::path dir = fs::temp_directory_path() / "crazysim_kbuild_hostile";
  fs::remove_all(dir);
  fs::create_directories(dir / "src");
  std::ofstream(dir / "src" / "main.c") << "";
  std::ofstream(dir / "Kbuild") << "obj-y += src/\n";
  const char kbuild[] = "obj-y += main.o \0main.o\nobj-y += ./ ./ ../\n";
  std::ofstream(dir / "src" / "Kbuild", std::ios::binary)
      << std::string(kbuild, sizeof(kbuild) - 1);
  std::vector<std::string> errors;
  const AppSources s = find_app_sources(dir.string(), AppConfig{}, &errors);
  ASSERT_EQ(s.files.size(), 1u);
  EXPECT_EQ(s.files[0], (dir / "src" / "main.c").string());
  ASSERT_EQ(errors.size(), 4u);
  const std::string at = (dir / "src" / "Kbuild").string();
  EXPECT_EQ(errors[0], at + ":1: a NUL byte in a name");
  EXPECT_EQ(errors[1], at + ":2: `./` is a folder already read");
  EXPECT_EQ(errors[2], at + ":2: `./` is a folder already read");
  EXPECT_EQ(errors[3], at + ":2: `../` is a folder already read");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crazysim::rt::apps
