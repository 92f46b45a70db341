#include "dsl/diagnostic.h"

#include <gtest/gtest.h>

namespace crazysim::dsl {
namespace {

Diagnostic make(int line, int col, int end, std::string src, std::string msg,
                std::string help = "") {
  Diagnostic d;
  d.file = "show.scn";
  d.where = {line, col, end};
  d.source_line = std::move(src);
  d.message = std::move(msg);
  d.help = std::move(help);
  return d;
}

TEST(Diagnostic, CaretRangeAndHelp) {
  EXPECT_EQ(format_diagnostic(make(2, 10, 14, "duration 12 m", "bad", "fix it")),
            "show.scn:2:10: error: bad\n"
            "duration 12 m\n"
            "         ^~~~\n"
            "help: fix it\n");
}

TEST(Diagnostic, SingleCaretWithoutHelp) {
  EXPECT_EQ(format_diagnostic(make(1, 3, 4, "ab$", "x")), "show.scn:1:3: error: x\nab$\n  ^\n");
}

TEST(Diagnostic, NoLocation) {
  Diagnostic d;
  d.file = "f.scn";
  d.message = "the file is empty";
  EXPECT_EQ(format_diagnostic(d), "f.scn: error: the file is empty\n");
}

TEST(Diagnostic, TabsKeepTheCaretAligned) {
  EXPECT_EQ(format_diagnostic(make(1, 3, 4, "\t\tx", "x")),
            "show.scn:1:3: error: x\n\t\tx\n\t\t^\n");
}

TEST(Diagnostic, MultibyteCharactersCountOnce) {
  // "é" is two bytes; the caret under `x` (byte column 4) sits at display column 3.
  EXPECT_EQ(format_diagnostic(make(1, 4, 5, "\xc3\xa9 x", "x")),
            "show.scn:1:4: error: x\n\xc3\xa9 x\n  ^\n");
}

TEST(Diagnostic, BadBytesAreShownAsQuestionMarks) {
  std::string line = std::string("a\0b\xff", 4);
  EXPECT_EQ(format_diagnostic(make(1, 2, 3, line, "nul")), "show.scn:1:2: error: nul\na?b?\n ^\n");
}

TEST(Diagnostic, LongLinesShowAWindow) {
  std::string line(100000, 'a');
  line[50000] = 'X';
  std::string out = format_diagnostic(make(1, 50001, 50002, line, "here"));
  EXPECT_LT(out.size(), 400u);
  auto nl1 = out.find('\n');
  auto nl2 = out.find('\n', nl1 + 1);
  std::string shown = out.substr(nl1 + 1, nl2 - nl1 - 1);
  std::string caret = out.substr(nl2 + 1, out.find('\n', nl2 + 1) - nl2 - 1);
  EXPECT_EQ(shown.substr(0, 3), "...");
  EXPECT_EQ(shown[caret.size() - 1], 'X');
  EXPECT_EQ(caret.back(), '^');
}

TEST(Diagnostic, CaretAtEndOfLine) {
  EXPECT_EQ(format_diagnostic(make(1, 4, 5, "abc", "expected `)`")),
            "show.scn:1:4: error: expected `)`\nabc\n   ^\n");
}

}  // namespace
}  // namespace crazysim::dsl
