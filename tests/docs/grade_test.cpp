// tutorials/grade.sh, the grader of the teaching labs: a grader must reject a wrong answer.
// - GradeScript.GradesEachWayOfBeingWrong: each way a submission can be wrong without a failing
// expectation (a
//   changed or missing graded block, no expectations, runs that are not the solution's, a
//   folder of unrelated files) is graded `fail`, with its reason; the solution passes (also
//   saved with CRLF line endings: no change of its graded block), and an exploration file
//   edited in place is not graded;
// - GradeScript.GradesAtOnceAsOneAtATime: GRADE_JOBS=4 writes the grades of GRADE_JOBS=1;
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

// The ways a submission of lab 1 can be wrong without a failing expectation, graded in one
// class by one run of grade.sh (one test: ctest runs each test in a process of its own).
TEST(GradeScript, GradesEachWayOfBeingWrong) {
  const std::string dir = scratch_dir("grade_script");
  const std::string lab = kLab1, s = lab + "/solution/my_flight.scn", h = lab + "/my_flight.scn";
  std::string setup = "set -e; mkdir -p class/{ada,bob,cy,dee,eve,fay,gus,hal,ivy,jo,kit}\n";
  setup += "cp " + s + " class/ada/\n";                                      // the solution
  setup += "cp " + h + " class/bob/\n";                                      // the handout
  setup += "sed 's/<= 1.2 m/<= 2 m/' " + s + " > class/cy/my_flight.scn\n";  // block changed
  setup += "cp " + lab + "/first_flight.scn class/dee/\n";                   // an unrelated file
  setup += "sed '/^expect/d' " + s + " > class/eve/my_flight.scn\n";         // no expectations
  // one more expectation above the graded line: not the solution's runs
  setup += "sed 's/^# Step 5/expect extra: altitude(cf1) <= 5 m\\n&/' " + s +
           " > class/fay/my_flight.scn\n";
  setup += "sed 's/^duration 12 s/duration 11.5 s/' " + s + " > class/gus/my_flight.scn\n";
  // the solution, and an exploration file edited in place (step 3 of the README)
  setup += "cp " + s + " class/hal/ && sed 's/duration: 2 s/duration: 1 s/' " + lab +
           "/first_flight.scn > class/hal/first_flight.scn\n";
  setup += "sed 's/^seed 1/seed 2/' " + s + " > class/ivy/my_flight.scn\n";  // another seed
  // the solution saved with CRLF line endings (an editor on Windows), and then with its block
  // changed too: the line endings alone are no change
  setup += "sed 's/$/\\r/' " + s + " > class/jo/my_flight.scn\n";
  setup += "sed -e 's/<= 1.2 m/<= 2 m/' -e 's/$/\\r/' " + s + " > class/kit/my_flight.scn\n";
  setup += "bash tutorials/grade.sh " + lab + " class out\n";
  CommandResult r = run_in(dir, setup);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, Grade> g = read_grades(dir + "/out/grades.csv");
  const std::string& out = r.output;
  const std::string differ = "runs differ from the solution's";

  EXPECT_EQ(g["ada"].verdict, "pass") << "the solution\n" << out;
  EXPECT_EQ(g["ada"].graded_block, "intact") << out;
  EXPECT_EQ(g["bob"].verdict, "fail") << "the handout\n" << out;
  EXPECT_EQ(g["cy"].verdict, "fail") << "a changed graded block\n" << out;
  EXPECT_EQ(g["cy"].graded_block, "changed my_flight.scn") << out;
  EXPECT_EQ(g["dee"].verdict, "fail") << "a folder of unrelated files\n" << out;
  EXPECT_EQ(g["dee"].graded_block, "missing my_flight.scn") << out;
  EXPECT_NE(g["dee"].why.find("no expectations"), std::string::npos) << out;
  EXPECT_EQ(g["eve"].verdict, "fail") << "no expectations\n" << out;
  EXPECT_NE(g["eve"].why.find("no expectations"), std::string::npos) << out;
  EXPECT_EQ(g["fay"].verdict, "fail") << "an expectation more than the solution's\n" << out;
  EXPECT_EQ(g["fay"].graded_block, "intact") << out;
  EXPECT_NE(g["fay"].why.find(differ), std::string::npos) << out;
  EXPECT_NE(read_file(dir + "/out/fay.log").find("my_flight.scn||1|12|extra"), std::string::npos);
  EXPECT_NE(g["gus"].verdict, "pass") << "a shortened run\n" << out;
  EXPECT_NE(g["gus"].why.find(differ), std::string::npos) << out;
  EXPECT_EQ(g["hal"].verdict, "pass") << "an exploration file edited in place\n" << out;
  EXPECT_EQ(g["jo"].verdict, "pass") << "the solution with CRLF line endings\n" << out;
  EXPECT_EQ(g["jo"].graded_block, "intact") << out;
  EXPECT_EQ(g["kit"].verdict, "fail") << "CRLF line endings and a changed block\n" << out;
  EXPECT_EQ(g["kit"].graded_block, "changed my_flight.scn") << out;
  EXPECT_EQ(g["ivy"].verdict, "fail") << "another seed\n" << out;
  EXPECT_NE(g["ivy"].why.find(differ), std::string::npos) << out;
}

// GRADE_JOBS grades several submissions at once (lab 10's flights wait on the wall clock):
// the same grades.csv, byte for byte and in the same order, as one at a time.
TEST(GradeScript, GradesAtOnceAsOneAtATime) {
  const std::string dir = scratch_dir("grade_script_jobs");
  const std::string lab = kLab1, s = lab + "/solution/my_flight.scn", h = lab + "/my_flight.scn";
  std::string setup = "set -e; mkdir -p class/{ada,bob,cy,dee,gus}\n";
  setup += "cp " + s + " class/ada/ && cp " + h + " class/bob/\n";
  setup += "sed 's/<= 1.2 m/<= 2 m/' " + s + " > class/cy/my_flight.scn\n";
  setup += "cp " + lab + "/first_flight.scn class/dee/\n";
  setup += "sed 's/^duration 12 s/duration 11.5 s/' " + s + " > class/gus/my_flight.scn\n";
  setup += "GRADE_JOBS=1 bash tutorials/grade.sh " + lab + " class one > one.txt\n";
  setup += "GRADE_JOBS=4 bash tutorials/grade.sh " + lab + " class four > four.txt\n";
  CommandResult r = run_in(dir, setup);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string one = read_file(dir + "/one/grades.csv");
  EXPECT_EQ(read_file(dir + "/four/grades.csv"), one);
  EXPECT_EQ(read_file(dir + "/four.txt"), read_file(dir + "/one.txt"));
  std::map<std::string, Grade> g = read_grades(dir + "/four/grades.csv");
  EXPECT_EQ(g.size(), 5u) << one;
  EXPECT_EQ(g["ada"].verdict, "pass") << one;
  for (const char* n : {"bob", "cy", "dee", "gus"})
    EXPECT_NE(g[n].verdict, "pass") << n << "\n" << one;
  EXPECT_LT(one.find("\nada,"), one.find("\nbob,")) << one;
  EXPECT_LT(one.find("\ncy,"), one.find("\ngus,")) << one;
  for (const char* n : {"ada", "bob", "cy", "dee", "gus"})
    EXPECT_TRUE(fs::exists(dir + "/four/" + std::string(n) + ".log")) << n;

  CommandResult bad = run_in(dir, "GRADE_JOBS=0 bash tutorials/grade.sh " + lab + " class zero");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("GRADE_JOBS=0"), std::string::npos) << bad.output;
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
  if (!cflib_flights(lab).empty() && !cflib_missing().empty())
    GTEST_SKIP() << lab << " needs the stock cflib: " << cflib_missing();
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
