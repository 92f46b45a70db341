// Golden diagnostics: every tests/dsl/golden/NAME.scn must print exactly NAME.txt.
// CRAZYSIM_UPDATE_GOLDEN=1 rewrites the .txt files (review the diff before committing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/frontend.h"

namespace crazysim::dsl {
namespace {

namespace fs = std::filesystem;

fs::path golden_dir() { return fs::path(CRAZYSIM_SOURCE_DIR) / "tests" / "dsl" / "golden"; }

std::vector<std::string> golden_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(golden_dir()))
    if (entry.path().extension() == ".scn") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, PrintsExactly) {
  const std::string name = GetParam();
  // Loaded from the golden folder so that diagnostics name "golden/NAME.scn".
  fs::path saved = fs::current_path();
  fs::current_path(golden_dir().parent_path());
  LoadResult r = load_scenario_file("golden/" + name + ".scn");
  fs::current_path(saved);
  std::string out;
  for (const auto& d : r.diagnostics) out += format_diagnostic(d);
  EXPECT_FALSE(r.ok()) << "a golden file must have errors";
  fs::path expected = golden_dir() / (name + ".txt");
  const char* update = std::getenv("CRAZYSIM_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::ofstream(expected, std::ios::binary) << out;
    return;
  }
  ASSERT_TRUE(fs::exists(expected)) << expected << " is missing; the output is:\n" << out;
  EXPECT_EQ(out, read(expected));
}

INSTANTIATE_TEST_SUITE_P(Dsl, Golden, ::testing::ValuesIn(golden_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(GoldenSet, PinsAtLeastFortyDiagnostics) {
  int count = 0;
  for (const auto& name : golden_names()) {
    std::string text = read(golden_dir() / (name + ".txt"));
    for (std::size_t pos = 0; (pos = text.find(": error: ", pos)) != std::string::npos; ++pos)
      ++count;
  }
  EXPECT_GE(count, 40);
}

// Every error a golden file pins says how to fix it: a `help:` line before the next one.
TEST(GoldenSet, EveryErrorHasAHelpLine) {
  for (const auto& name : golden_names()) {
    std::istringstream text(read(golden_dir() / (name + ".txt")));
    std::string line, open_error;
    auto close = [&] {
      EXPECT_TRUE(open_error.empty()) << name << ": no help for " << open_error;
      open_error.clear();
    };
    while (std::getline(text, line)) {
      if (line.rfind("golden/", 0) == 0 && (line.find(": error: ") != std::string::npos ||
                                            line.find(": warning: ") != std::string::npos ||
                                            line.find(": note: ") != std::string::npos)) {
        close();
        if (line.find(": error: ") != std::string::npos) open_error = line;
      } else if (line.rfind("help: ", 0) == 0) {
        open_error.clear();
      }
    }
    close();
  }
}

}  // namespace
}  // namespace crazysim::dsl
