// Building apps with the system's C compiler: cached by content, compile errors quoted.
#include "runtime/apps/app_build.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace crazysim::rt::apps {
namespace {

namespace fs = std::filesystem;

std::string data(const std::string& app) {
  return std::string(CRAZYSIM_SOURCE_DIR) + "/tests/runtime/apps/data/" + app;
}

fs::path fresh_cache(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("crazysim_cache_" + name);
  fs::remove_all(p);
  return p;
}

TEST(AppBuild, BuildsOnceThenFromTheCache) {
  BuildOptions o;
  o.cache_dir = fresh_cache("once").string();
  const BuildResult a = build_app(data("counter"), o);
  ASSERT_TRUE(a.ok) << (a.errors.empty() ? a.log : a.errors[0]);
  EXPECT_FALSE(a.cached);
  EXPECT_TRUE(fs::exists(a.shared_object));
  EXPECT_TRUE(a.config.enabled("CONFIG_APP_ENABLE"));
  const BuildResult b = build_app(data("counter"), o);
  ASSERT_TRUE(b.ok);
  EXPECT_TRUE(b.cached);
  EXPECT_EQ(a.shared_object, b.shared_object);
  fs::remove_all(o.cache_dir);
}

TEST(AppBuild, AChangedSourceIsANewBuild) {
  const fs::path dir = fs::temp_directory_path() / "crazysim_changed_app";
  fs::remove_all(dir);
  fs::create_directories(dir / "src");
  std::ofstream(dir / "src" / "a.c") << "int value(void) { return 1; }\n";
  BuildOptions o;
  o.cache_dir = fresh_cache("changed").string();
  const BuildResult a = build_app(dir.string(), o);
  ASSERT_TRUE(a.ok);
  std::ofstream(dir / "src" / "a.c") << "int value(void) { return 2; }\n";
  const BuildResult b = build_app(dir.string(), o);
  ASSERT_TRUE(b.ok);
  EXPECT_FALSE(b.cached);
  EXPECT_NE(a.hash, b.hash);
  fs::remove_all(dir);
  fs::remove_all(o.cache_dir);
}

TEST(AppBuild, ACompileErrorQuotesTheCompilersFileAndLine) {
  BuildOptions o;
  o.cache_dir = fresh_cache("error").string();
  const BuildResult r = build_app(data("bad_syntax"), o);
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].rfind("src/bad.c:5:", 0), 0u) << r.errors[0];
  EXPECT_NE(r.errors[0].find("error:"), std::string::npos);
  EXPECT_NE(r.errors[0].find("undeclared_name"), std::string::npos);
  fs::remove_all(o.cache_dir);
}

TEST(AppBuild, AMissingFolderSaysSo) {
  const BuildResult r = build_app("/nonexistent/app");
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.errors.empty());
  EXPECT_NE(r.errors[0].find("no such app folder"), std::string::npos);
}

TEST(AppBuild, TheSdkIsFound) {
  const std::string sdk = find_sdk_dir();
  ASSERT_FALSE(sdk.empty());
  EXPECT_TRUE(fs::exists(fs::path(sdk) / "include" / "controller.h"));
}

}  // namespace
}  // namespace crazysim::rt::apps
