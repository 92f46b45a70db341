// Every example of docs/scenario-language.md loads, and every diagnostic it shows is
// exactly what the front end prints.
//   ```scn-prelude   loaded before each example that is not a whole scenario
//   ```scn           an example (whole when it has a `scenario` line); when its first line
//                    is `# file: NAME` it is written to NAME for the others to import
//   ```csv           with `# file: NAME`: a data file the examples use
//   ```scn-error     an example with errors, followed by a ```text block of the output
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/frontend.h"

namespace crazysim::dsl {
namespace {

struct Block {
  std::string tag;
  std::string text;
  int line = 0;  // in the markdown file
};

std::vector<Block> fenced_blocks(const std::string& md) {
  std::vector<Block> blocks;
  std::istringstream in(md);
  std::string line;
  int n = 0;
  Block* open = nullptr;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("```", 0) == 0) {
      if (open) {
        open = nullptr;
      } else {
        blocks.push_back({line.substr(3), "", n + 1});
        open = &blocks.back();
      }
      continue;
    }
    if (open) open->text += line + "\n";
  }
  return blocks;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string all_diagnostics(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format_diagnostic(d);
  return s;
}

TEST(ReferenceExamples, EveryExampleLoads) {
  std::string md = read(std::string(CRAZYSIM_SOURCE_DIR) + "/docs/scenario-language.md");
  ASSERT_FALSE(md.empty());
  std::vector<Block> blocks = fenced_blocks(md);
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "reference_examples";
  std::filesystem::create_directories(dir);
  std::string prelude;
  int loaded = 0, errors_checked = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = blocks[i];
    const std::string where = "docs/scenario-language.md:" + std::to_string(b.line);
    const std::string file_mark = "# file: ";
    if ((b.tag == "scn" || b.tag == "csv") && b.text.rfind(file_mark, 0) == 0) {
      std::size_t eol = b.text.find('\n');
      std::string name = b.text.substr(file_mark.size(), eol - file_mark.size());
      std::ofstream(dir / name, std::ios::binary) << b.text.substr(eol + 1);
      continue;
    }
    if (b.tag == "scn-prelude") {
      prelude = b.text;
      continue;
    }
    bool whole =
        b.text.rfind("scenario ", 0) == 0 || b.text.find("\nscenario ") != std::string::npos;
    std::string text = whole ? b.text : prelude + b.text;
    if (b.tag == "scn") {
      LoadResult r = load_scenario_text(text, (dir / "example.scn").string());
      EXPECT_TRUE(r.ok()) << where << "\n" << all_diagnostics(r);
      EXPECT_FALSE(r.variants.empty()) << where;
      ++loaded;
    } else if (b.tag == "scn-error") {
      ASSERT_LT(i + 1, blocks.size()) << where << ": a scn-error block needs a text block after it";
      ASSERT_EQ(blocks[i + 1].tag, "text") << where;
      LoadResult r = load_scenario_text(text, "example.scn");
      EXPECT_FALSE(r.ok()) << where;
      EXPECT_EQ(all_diagnostics(r), blocks[i + 1].text) << where;
      ++errors_checked;
      ++i;
    }
  }
  EXPECT_GE(loaded, 25);
  EXPECT_GE(errors_checked, 5);
}

}  // namespace
}  // namespace crazysim::dsl
