#include "runtime/cli/run_filter.h"

#include <gtest/gtest.h>

namespace crazysim::cli {
namespace {

RunNames run(const std::string& file, const std::string& variant, const std::string& title) {
  return {{file, file, variant, title}};
}

bool keeps(const std::string& expression, const RunNames& r) {
  std::string error;
  auto f = RunFilter::parse(expression, &error);
  EXPECT_TRUE(f) << error;
  return f && f->matches(r);
}

TEST(RunFilter, AWordIsACaseInsensitiveSubstringOfFileVariantOrTitle) {
  const RunNames r = run("scenarios/paper/latency_sweep.scn", "latency=20ms", "Paper: lemniscate");
  EXPECT_TRUE(keeps("sweep", r));
  EXPECT_TRUE(keeps("LATENCY=20", r));
  EXPECT_TRUE(keeps("lemniscate", r));
  EXPECT_TRUE(keeps("paper/latency", r));
  EXPECT_FALSE(keeps("circle", r));
}

TEST(RunFilter, NotAndOrWithPytestsPrecedence) {
  const RunNames a = run("s/a.scn", "latency=100ms", "");
  const RunNames b = run("s/b.scn", "latency=20ms", "");
  EXPECT_TRUE(keeps("latency and not 100ms", b));
  EXPECT_FALSE(keeps("latency and not 100ms", a));
  // and binds tighter than or: "a.scn or (b.scn and 100ms)".
  EXPECT_TRUE(keeps("a.scn or b.scn and 100ms", a));
  EXPECT_FALSE(keeps("a.scn or b.scn and 100ms", b));
  EXPECT_TRUE(keeps("(a.scn or b.scn) and 20ms", b));
  EXPECT_TRUE(keeps("not not b.scn", b));
  EXPECT_FALSE(keeps("NOT b.scn", b));
}

TEST(RunFilter, MalformedExpressionsSayWhy) {
  std::string error;
  EXPECT_FALSE(RunFilter::parse("", &error));
  EXPECT_EQ(error, "-k '': the expression is empty");
  EXPECT_FALSE(RunFilter::parse("a and", &error));
  EXPECT_EQ(error, "-k 'a and': it ends after 'and'");
  EXPECT_FALSE(RunFilter::parse("(a or b", &error));
  EXPECT_EQ(error, "-k '(a or b': ')' expected");
  EXPECT_FALSE(RunFilter::parse("a b", &error));
  EXPECT_EQ(error, "-k 'a b': unexpected 'b'");
  EXPECT_FALSE(RunFilter::parse("or a", &error));
  EXPECT_EQ(error, "-k 'or a': a word expected where 'or' is");
}

}  // namespace
}  // namespace crazysim::cli
