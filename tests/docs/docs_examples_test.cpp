// Every `scn` block of the documentation runs as printed (docs/*.md, tutorials/README.md and
// each lab's README.md and INSTRUCTOR.md):
//   ```scn          with a `scenario` line: a whole scenario, flown by `crazysim check`; it
//                   must pass (an expectation the text says fails carries `fails`);
//                   without one: a fragment, checked by `crazysim check --syntax` after the
//                   file's prelude; when its first line is `# file: NAME` it is written to NAME
//                   for the others to import
//   ```scn-prelude  the prelude of the fragments after it (default: a title and a duration)
//   ```scn-error    a fragment with errors: `--syntax` exits 2 and prints the ```text block
//                   that follows it
//   ```csv          with `# file: NAME`: a data file the examples use
// tests/dsl/reference_examples_test.cpp also compares docs/scenario-language.md's diagnostics
// with the front end's in-process; this test goes through the program, as a reader does.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/docs/markdown.h"

namespace crazysim::docs {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> documentation_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(source_dir() + "/docs"))
    if (e.path().extension() == ".md") files.push_back("docs/" + e.path().filename().string());
  if (fs::exists(source_dir() + "/tutorials/README.md")) files.push_back("tutorials/README.md");
  for (const std::string& lab : lab_dirs())
    for (const char* f : {"/README.md", "/INSTRUCTOR.md"})
      if (fs::exists(source_dir() + "/" + lab + f)) files.push_back(lab + f);
  std::sort(files.begin(), files.end());
  return files;
}

bool is_whole(const std::string& text) {
  return text.rfind("scenario ", 0) == 0 || text.find("\nscenario ") != std::string::npos;
}

class DocsExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(DocsExamples, EveryScnBlockRunsAsPrinted) {
  const std::string md_path = GetParam();
  const std::string md = read_file(source_dir() + "/" + md_path);
  ASSERT_FALSE(md.empty()) << md_path;
  std::string name = md_path;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  const std::string dir = scratch_dir("examples_" + name);
  const std::vector<Block> blocks = fenced_blocks(md);
  std::string prelude = "scenario \"fragment\"\nduration 30 s\n";
  const std::string file_mark = "# file: ";
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = blocks[i];
    const std::string where = md_path + ":" + std::to_string(b.line);
    if ((b.tag == "scn" || b.tag == "csv") && b.text.rfind(file_mark, 0) == 0) {
      std::size_t eol = b.text.find('\n');
      write_file(dir + "/" + b.text.substr(file_mark.size(), eol - file_mark.size()),
                 b.text.substr(eol + 1));
      continue;
    }
    if (b.tag == "scn-prelude") {
      prelude = b.text;
      continue;
    }
    if (b.tag == "scn") {
      const std::string file = "L" + std::to_string(b.line) + ".scn";
      if (is_whole(b.text)) {
        write_file(dir + "/" + file, b.text);
        // A language example need not judge anything; what it expects must hold.
        CommandResult r = run_in(dir, "crazysim check -j 2 --allow-empty " + file);
        EXPECT_EQ(r.exit_code, 0) << where << ": this whole scenario must pass as printed\n"
                                  << r.output;
      } else {
        write_file(dir + "/" + file, prelude + b.text);
        CommandResult r = run_in(dir, "crazysim check --syntax " + file);
        EXPECT_EQ(r.exit_code, 0) << where << ": this fragment must load after the prelude\n"
                                  << r.output;
      }
    } else if (b.tag == "scn-error") {
      ASSERT_LT(i + 1, blocks.size()) << where << ": a scn-error block needs a text block after it";
      ASSERT_EQ(blocks[i + 1].tag, "text") << where;
      write_file(dir + "/example.scn", (is_whole(b.text) ? "" : prelude) + b.text);
      CommandResult r = run_in(dir, "crazysim check --syntax example.scn");
      EXPECT_EQ(r.exit_code, 2) << where << "\n" << r.output;
      EXPECT_NE(r.output.find(blocks[i + 1].text), std::string::npos)
          << where << ": printed\n"
          << r.output << "\nthe page shows\n"
          << blocks[i + 1].text;
      ++i;
    }
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Markdown, DocsExamples, ::testing::ValuesIn(documentation_files()),
                         test_name);

}  // namespace
}  // namespace crazysim::docs
