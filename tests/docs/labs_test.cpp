// The teaching labs (tutorials/lab*/) as a course and as a regression test of crazysim:
// - every lab has README.md, INSTRUCTOR.md and solution/, and `crazysim check LAB/solution`
//   passes;
// - every command a lab quotes runs as quoted: in ```console blocks a line `$ COMMAND` is
//   run with bash from the repository's root (in a scratch copy: tutorials/, scenarios/ and
//   docs/ linked, `crazysim` on PATH), and the lines under it are its output, each found in
//   order (numbers within 10 % + 0.01, wall-clock figures free, "..." skips). A command must
//   exit 0 unless the next one is `echo $?`, which then shows its exit code;
// - every starting file of a lab (a .scn, .c or .py beside its README) is checked in the
//   README with its output shown, so that a starting file fails the way the README says;
// - a lab flown by a cflib script (lab 10) is skipped, saying why, where the stock cflib is
//   not there (a clone without ../shared): its commands need it;
// - no command hides outside a console block.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "tests/docs/markdown.h"

namespace crazysim::docs {
namespace {
namespace fs = std::filesystem;

struct Command {
  std::string text;
  std::string expected_output;
  int line = 0;
};

std::vector<Command> console_commands(const std::string& md) {
  std::vector<Command> cmds;
  for (const Block& b : fenced_blocks(md)) {
    if (b.tag != "console") continue;
    std::istringstream in(b.text);
    int n = b.line;
    for (std::string l; std::getline(in, l); ++n) {
      if (l.rfind("$ ", 0) == 0) {
        cmds.push_back({l.substr(2), "", n});
      } else if (!cmds.empty() && cmds.back().line >= b.line) {
        cmds.back().expected_output += l + "\n";
      } else {
        ADD_FAILURE() << "line " << n << ": a console block starts with `$ COMMAND`";
      }
    }
  }
  return cmds;
}

// Runs every quoted command of one markdown file, in order, in one scratch directory.
void run_quoted_commands(const std::string& md_path, const std::string& scratch) {
  const std::string md = read_file(source_dir() + "/" + md_path);
  std::vector<Command> cmds = console_commands(md);
  const std::string dir = scratch_dir(scratch);
  int previous = 0;
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const Command& c = cmds[i];
    const std::string where = md_path + ":" + std::to_string(c.line) + ": $ " + c.text;
    CommandResult r = run_in(dir, c.text, previous);
    bool shows_exit = i + 1 < cmds.size() && cmds[i + 1].text == "echo $?";
    if (!shows_exit) {
      EXPECT_EQ(r.exit_code, 0) << where << "\n" << r.output;
    }
    std::string missing;
    EXPECT_TRUE(transcript_matches(c.expected_output, r.output, &missing))
        << where << "\nthe page shows the line\n  " << missing << "\nthe command printed\n"
        << r.output;
    previous = r.exit_code;
  }
}

// A lab whose README says "Status: outline" is a plan, not a lab: it has no files to check
// yet, and says so; its tests are skipped, loudly.
bool is_outline(const std::string& lab) {
  return read_file(source_dir() + "/" + lab + "/README.md").find("\nStatus: outline") !=
         std::string::npos;
}

class Lab : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (is_outline(GetParam())) GTEST_SKIP() << GetParam() << " is an outline (see its README)";
  }
};

// A lab flown by a cflib script needs the stock cflib, which the project does not hold, to
// run its commands: without it they are skipped, saying why (its files are still checked).
#define SKIP_WITHOUT_CFLIB()                                          \
  if (!cflib_flights(GetParam()).empty() && !cflib_missing().empty()) \
  GTEST_SKIP() << GetParam() << " needs the stock cflib: " << cflib_missing()

TEST_P(Lab, HasReadmeInstructorNotesAndSolution) {
  const std::string lab = source_dir() + "/" + GetParam();
  EXPECT_TRUE(fs::exists(lab + "/README.md")) << GetParam();
  EXPECT_TRUE(fs::exists(lab + "/INSTRUCTOR.md")) << GetParam();
  EXPECT_TRUE(fs::is_directory(lab + "/solution")) << GetParam();
  const std::string readme = read_file(lab + "/README.md");
  for (const char* part :
       {"## Goal", "Time:", "## Background", "## Steps", "## Questions", "## What you learned"})
    EXPECT_NE(readme.find(part), std::string::npos) << GetParam() << "/README.md has no " << part;
}

TEST_P(Lab, SolutionPasses) {
  SKIP_WITHOUT_CFLIB();
  const std::string dir = scratch_dir("solution_" + GetParam().substr(10));
  const auto flights = cflib_flights(GetParam());
  if (!flights.empty()) {
    // The lab's scenario, flown through serve by the solution's script.
    for (const auto& [scenario, script] : flights) {
      CommandResult r = run_in(dir, "bash tutorials/fly_cflib.sh " + GetParam() + "/" + scenario +
                                        " " + GetParam() + "/solution/" + script);
      EXPECT_EQ(r.exit_code, 0) << r.output;
      EXPECT_NE(r.output.find(scenario + ": PASS ("), std::string::npos) << r.output;
    }
    return;
  }
  CommandResult r = run_in(dir, "crazysim check -j 2 " + GetParam() + "/solution");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find(" 0 pass,"), std::string::npos) << r.output;
}

TEST_P(Lab, EveryStartingFileIsCheckedInTheReadme) {
  const std::string lab = GetParam();
  std::vector<Command> cmds = console_commands(read_file(source_dir() + "/" + lab + "/README.md"));
  for (const auto& e : fs::directory_iterator(source_dir() + "/" + lab)) {
    std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".scn" && ext != ".c" && ext != ".py")) continue;
    const std::string file = lab + "/" + e.path().filename().string();
    bool shown = false;
    for (const Command& c : cmds)
      shown |= c.text.find(file) != std::string::npos &&
               c.expected_output.find_first_not_of(" \n") != std::string::npos;
    EXPECT_TRUE(shown) << lab << "/README.md never runs " << file << " with its output shown";
  }
}

TEST_P(Lab, ReadmeCommandsRunAsQuoted) {
  SKIP_WITHOUT_CFLIB();
  run_quoted_commands(GetParam() + "/README.md", "readme_" + GetParam().substr(10));
}

TEST_P(Lab, InstructorCommandsRunAsQuoted) {
  SKIP_WITHOUT_CFLIB();
  run_quoted_commands(GetParam() + "/INSTRUCTOR.md", "instructor_" + GetParam().substr(10));
}

// A command in a code span (`crazysim check tutorials/...`) is one a reader copies: it must
// be one of the quoted (and so tested) commands, and no other block may hold `$ ` lines.
TEST_P(Lab, NoUntestedCommands) {
  for (const char* f : {"/README.md", "/INSTRUCTOR.md"}) {
    const std::string md = read_file(source_dir() + "/" + GetParam() + f);
    std::vector<Command> cmds = console_commands(md);
    static const std::regex span("`(crazysim [^`]*tutorials/[^`]*)`");
    for (auto it = std::sregex_iterator(md.begin(), md.end(), span); it != std::sregex_iterator();
         ++it) {
      std::string quoted = (*it)[1];
      bool tested = false;
      for (const Command& c : cmds) tested |= c.text == quoted;
      EXPECT_TRUE(tested) << GetParam() << f << ": `" << quoted
                          << "` is not in a console block, so it is not tested";
    }
    for (const Block& b : fenced_blocks(md)) {
      if (b.tag != "console") {
        EXPECT_EQ(b.text.rfind("$ ", 0), std::string::npos)
            << GetParam() << f << ":" << b.line << ": commands go in ```console blocks";
      }
    }
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param.substr(10);  // after "tutorials/"
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Tutorials, Lab, ::testing::ValuesIn(lab_dirs()), test_name);

TEST(Course, OverviewCommandsRunAsQuoted) {
  run_quoted_commands("tutorials/README.md", "course_overview");
}

TEST(Course, AtLeastEightLabs) {
  std::size_t complete = 0;
  for (const std::string& lab : lab_dirs()) complete += !is_outline(lab);
  EXPECT_GE(lab_dirs().size(), 8u);
  EXPECT_GE(complete, 8u) << "eight labs, not counting an outline";
}

}  // namespace
}  // namespace crazysim::docs
