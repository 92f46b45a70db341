// tutorials/grade.sh, the grader of the teaching labs: a grader must reject a wrong answer.
// - GradeScript.*: each way a submission can be wrong without a failing expectation (a
//   changed or missing graded block, no expectations, runs that are not the solution's, a
//   folder of unrelated files) is graded `fail`, with its reason; the solution passes, and
//   an exploration file edited in place is not graded;
// - Cheats.*: every lab's cheats/ (wrong and gutted answers, one folder each, written as a
//   student trying to get away with less) holds at least three, and grade.sh rejects every
//   one of them while passing the solution and failing the untouched handout.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "tests/docs/markdown.h"

namespace crazysim::docs {
namespace {
namespace fs = std::filesystem;

struct Grade {
  std::string verdict, graded_block, why;
};

// grades.csv: student -> its row.
std::map<std::string, Grade> read_grades(const std::string& csv) {
  std::map<std::string, Grade> grades;
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    if (f.size() >= 6) grades[f[0]] = {f[1], f[4], f[5]};
  }
  return grades;
}

const char* kLab1 = "tutorials/lab1-first-flight";

class GradeScript : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch_dir("grade_script");
    const std::string s = std::string(kLab1) + "/solution/my_flight.scn";
    const std::string h = std::string(kLab1) + "/my_flight.scn";
    const std::string setup =
        "set -e; mkdir -p class/{ada,bob,cy,dee,eve,fay,gus,hal,ivy}\n"
        "cp " +
        s +
        " class/ada/\n"  // the solution
        "cp " +
        h +
        " class/bob/\n"  // the untouched handout
        "sed 's/<= 1.2 m/<= 2 m/' " +
        s +
        " > class/cy/my_flight.scn\n"  // a changed block
        "cp " +
        std::string(kLab1) +
        "/first_flight.scn class/dee/\n"  // an unrelated file
        // the graded block gutted: no expectations left
        "sed '/^expect/d' " +
        s +
        " > class/eve/my_flight.scn\n"
        // one more expectation above the graded line: not the solution's runs
        "sed 's/^# Step 5/expect extra: altitude(cf1) <= 5 m\\n&/' " +
        s +
        " > class/fay/my_flight.scn\n"
        // a shortened run
        "sed 's/^duration 12 s/duration 11.5 s/' " +
        s +
        " > class/gus/my_flight.scn\n"
        // the solution, with an exploration file edited in place (step 3 of the README)
        "cp " +
        s + " class/hal/ && sed 's/duration: 2 s/duration: 1 s/' " + std::string(kLab1) +
        "/first_flight.scn > class/hal/first_flight.scn\n"
        // another seed, the graded block intact
        "sed 's/^seed 1/seed 2/' " +
        s +
        " > class/ivy/my_flight.scn\n"
        "bash tutorials/grade.sh " +
        std::string(kLab1) + " class out\n";
    CommandResult r = run_in(dir_, setup);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    grades_ = read_grades(dir_ + "/out/grades.csv");
    output_ = r.output;
  }
  static std::string dir_, output_;
  static std::map<std::string, Grade> grades_;
};
std::string GradeScript::dir_, GradeScript::output_;
std::map<std::string, Grade> GradeScript::grades_;

TEST_F(GradeScript, TheSolutionPasses) {
  EXPECT_EQ(grades_["ada"].verdict, "pass") << output_;
  EXPECT_EQ(grades_["ada"].graded_block, "intact") << output_;
}

TEST_F(GradeScript, TheHandoutFails) { EXPECT_EQ(grades_["bob"].verdict, "fail") << output_; }

TEST_F(GradeScript, AChangedGradedBlockFails) {
  EXPECT_EQ(grades_["cy"].verdict, "fail") << output_;
  EXPECT_EQ(grades_["cy"].graded_block, "changed my_flight.scn") << output_;
}

TEST_F(GradeScript, AFolderOfUnrelatedFilesFails) {
  EXPECT_EQ(grades_["dee"].verdict, "fail") << output_;
  EXPECT_EQ(grades_["dee"].graded_block, "missing my_flight.scn") << output_;
  EXPECT_NE(grades_["dee"].why.find("no expectations"), std::string::npos) << output_;
}

TEST_F(GradeScript, NoExpectationsFails) {
  EXPECT_EQ(grades_["eve"].verdict, "fail") << output_;
  EXPECT_NE(grades_["eve"].why.find("no expectations"), std::string::npos) << output_;
}

TEST_F(GradeScript, AnExpectationCountOtherThanTheSolutionsFails) {
  EXPECT_EQ(grades_["fay"].verdict, "fail") << output_;
  EXPECT_EQ(grades_["fay"].graded_block, "intact") << output_;
  EXPECT_NE(grades_["fay"].why.find("runs differ from the solution's"), std::string::npos)
      << output_;
  EXPECT_NE(read_file(dir_ + "/out/fay.log").find("my_flight.scn||1|12|extra"), std::string::npos);
}

TEST_F(GradeScript, AShortenedRunFails) {
  EXPECT_NE(grades_["gus"].verdict, "pass") << output_;
  EXPECT_NE(grades_["gus"].why.find("runs differ from the solution's"), std::string::npos)
      << output_;
}

TEST_F(GradeScript, AnExplorationFileEditedInPlaceIsNotGraded) {
  EXPECT_EQ(grades_["hal"].verdict, "pass") << output_;
}

TEST_F(GradeScript, AnotherSeedFails) {
  EXPECT_EQ(grades_["ivy"].verdict, "fail") << output_;
  EXPECT_NE(grades_["ivy"].why.find("runs differ from the solution's"), std::string::npos)
      << output_;
}

TEST(GradeScriptUsage, ALabWithoutItsSolutionIsAnError) {
  const std::string dir = scratch_dir("grade_script_usage");
  CommandResult r = run_in(dir,
                           "mkdir -p lab class/ada && cp tutorials/lab1-first-flight/*.scn lab/ && "
                           "bash tutorials/grade.sh lab class out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("solution is missing"), std::string::npos) << r.output;
}

// Every lab's cheats/: each a student's folder that grade.sh must reject.
class Cheats : public ::testing::TestWithParam<std::string> {};

TEST_P(Cheats, AreRejectedAndTheSolutionPasses) {
  const std::string lab = GetParam();
  const std::string cheats = source_dir() + "/" + lab + "/cheats";
  ASSERT_TRUE(fs::is_directory(cheats)) << lab << " has no cheats/";
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(cheats))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  EXPECT_GE(names.size(), 3u) << lab << "/cheats: at least three wrong answers";
  const std::string dir = scratch_dir("cheats_" + lab.substr(10));
  std::string setup =
      "set -e; mkdir -p class/handout && ln -s ../" + lab + "/solution class/solution";
  setup += " && for f in $(ls " + lab +
           " | grep -v -x -e solution -e cheats -e INSTRUCTOR.md); do cp -r " + lab +
           "/$f class/handout/; done";
  for (const std::string& n : names)
    setup += " && ln -s ../" + lab + "/cheats/" + n + " class/" + n;
  setup += " && bash tutorials/grade.sh " + lab + " class out";
  CommandResult r = run_in(dir, setup);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, Grade> grades = read_grades(dir + "/out/grades.csv");
  EXPECT_EQ(grades["solution"].verdict, "pass") << r.output;
  EXPECT_EQ(grades["handout"].verdict, "fail") << r.output;
  for (const std::string& n : names) {
    ASSERT_TRUE(grades.count(n)) << r.output;
    EXPECT_NE(grades[n].verdict, "pass") << lab << "/cheats/" << n << " is accepted by grade.sh\n"
                                         << read_file(dir + "/out/" + n + ".log");
  }
}

std::string lab_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param.substr(10);  // after "tutorials/"
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Tutorials, Cheats, ::testing::ValuesIn(lab_dirs()), lab_name);

}  // namespace
}  // namespace crazysim::docs
