// The Kconfig evaluator on small snippets, each resolved as the Linux kconfig tool does.
#include "runtime/fwbuild/kconfig.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace crazysim::rt::fwbuild {
namespace {

Kconfig parsed(const std::string& text, const std::string& config = "") {
  Kconfig k;
  k.parse_text(text);
  k.read_config_text(config);
  EXPECT_TRUE(k.errors().empty()) << k.errors().front();
  return k;
}

TEST(Kconfig, DefaultsDependsAndUserValues) {
  auto k = parsed(R"(
config A
    bool "a"
    default y
    help
      Some help text
      spanning lines.
config B
    bool "b"
    depends on !A
    default y
config C
    int "c"
    depends on A
    range 1 10
    default 20
config D
    string "d"
    default "x\"y"
config E
    int "e"
    depends on B
    default 5
)");
  EXPECT_EQ(k.value("A"), "y");
  EXPECT_EQ(k.value("B"), "n");
  EXPECT_EQ(k.value("C"), "10");  // clamped by the range
  EXPECT_EQ(k.value("D"), "x\"y");
  EXPECT_EQ(k.autoconf_header().find("CONFIG_E"), std::string::npos);  // invisible, no default
  EXPECT_NE(k.autoconf_header().find("#define CONFIG_D \"x\\\"y\"\n"), std::string::npos);

  auto u = parsed("config A\n  bool \"a\"\n  default y\nconfig B\n  bool\n  default A\n",
                  "# CONFIG_A is not set\nCONFIG_B=y\n");
  EXPECT_EQ(u.value("A"), "n");
  EXPECT_EQ(u.value("B"), "n");  // no prompt: the user's value does not count
}

TEST(Kconfig, SelectForcesABoolOnEvenAgainstItsDependencies) {
  auto k = parsed(R"(
config X
    bool "x"
    default y
    select Y
    select Z if W
config Y
    bool "y"
    depends on W
config W
    bool "w"
config Z
    bool
)");
  EXPECT_EQ(k.value("Y"), "y");
  EXPECT_EQ(k.value("Z"), "n");
}

TEST(Kconfig, ChoiceTakesUserDefaultOrFirstVisible) {
  const std::string text = R"(
config OOT
    bool "oot"
choice
    prompt "pick"
    default CONFIG_NOT_A_MEMBER
    depends on !OOT
config P1
    bool "one"
config P1_SUB
    bool "a sub-entry of P1, not a member"
    depends on P1
config P2
    bool "two"
endchoice
choice
    prompt "other"
    default Q2
config Q1
    bool "q1"
config Q2
    bool "q2"
    depends on P2
endchoice
)";
  auto k = parsed(text);
  EXPECT_EQ(k.value("P1"), "y");  // the named default is no member: the first visible
  EXPECT_EQ(k.value("P1_SUB"), "n");
  EXPECT_EQ(k.value("Q1"), "y");  // Q2 is the default but invisible
  auto u = parsed(text, "CONFIG_P2=y\n");
  EXPECT_EQ(u.value("P1"), "n");
  EXPECT_EQ(u.value("P2"), "y");
  EXPECT_EQ(u.value("Q2"), "y");
  auto off = parsed(text, "CONFIG_OOT=y\nCONFIG_P2=y\n");
  EXPECT_EQ(off.value("P1"), "n");
  EXPECT_EQ(off.value("P2"), "n");
}

TEST(Kconfig, IfBlocksMenusAndComparisons) {
  auto k = parsed(R"(
config S
    string "s"
    default "none"
if S != "none"
config F
    bool "f"
    default y
endif
menu "m"
    depends on S = "none"
config G
    bool "g"
    default y
endmenu
config H
    hex "h"
    default 1f
)");
  EXPECT_EQ(k.value("F"), "n");
  EXPECT_EQ(k.value("G"), "y");
  EXPECT_NE(k.autoconf_header().find("#define CONFIG_H 0x1f\n"), std::string::npos);
  EXPECT_EQ(k.config_map().at("CONFIG_S"), "\"none\"");
}

TEST(Kconfig, UnknownKeywordsAreLocatedErrors) {
  Kconfig k;
  k.parse_text("config A\n    bool \"a\"\n    frobnicate\n", "Kconfig.test");
  ASSERT_EQ(k.errors().size(), 1u);
  EXPECT_EQ(k.errors()[0], "Kconfig.test:3: unknown Kconfig keyword `frobnicate`");
}

// A file that sources itself, directly or through another, is a located error, not an
// endless recursion (the stack overflowed before).
TEST(Kconfig, ASourceCycleIsALocatedError) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("kconfig_cycle_" + std::to_string(getpid()));
  fs::create_directories(dir / "src");
  std::ofstream(dir / "Kconfig")
      << "config X\n    bool \"x\"\n    default y\nsource \"src/Kconfig\"\n";
  std::ofstream(dir / "src" / "Kconfig") << "config Y\n    bool \"y\"\nsource \"Kconfig\"\n";
  Kconfig k;
  k.parse_file(dir.string(), "Kconfig");
  ASSERT_EQ(k.errors().size(), 1u);
  EXPECT_EQ(k.errors()[0],
            "src/Kconfig:3: `source Kconfig` would read a file already being read (a cycle)");
  EXPECT_EQ(k.value("X"), "y");
  fs::remove_all(dir);
}

// Found by fuzz_kconfig: a lone `&` or `|` in a condition looped forever (an empty token,
// again and again, until memory ran out); it is a bad condition.
TEST(Kconfig, ALoneAmpersandIsABadCondition) {
  Kconfig k;
  k.parse_text("config A\n    bool \"a\" if B & C\nconfig B\n    bool\n    depends on | B\n",
               "Kconfig.test");
  ASSERT_EQ(k.errors().size(), 2u);
  EXPECT_EQ(k.errors()[0].rfind("Kconfig.test:2: ", 0), 0u) << k.errors()[0];
  EXPECT_EQ(k.errors()[1], "Kconfig.test:5: bad condition");
}

}  // namespace
}  // namespace crazysim::rt::fwbuild
