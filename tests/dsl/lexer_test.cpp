#include "dsl/lexer.h"

#include <gtest/gtest.h>

namespace crazysim::dsl {
namespace {

std::vector<Token> lex_text(const std::string& text, Reporter& reporter) {
  static std::vector<std::unique_ptr<SourceFile>> keep;
  keep.push_back(std::make_unique<SourceFile>("t.scn", text));
  return lex(*keep.back(), reporter);
}

std::vector<Tok> kinds(const std::vector<Token>& toks) {
  std::vector<Tok> k;
  for (const auto& t : toks) k.push_back(t.kind);
  return k;
}

TEST(Lexer, CommandLine) {
  Reporter r;
  auto toks = lex_text("at 1 s: cf1.takeoff(height: 1.5 m)", r);
  EXPECT_FALSE(r.has_errors());
  EXPECT_EQ(kinds(toks),
            (std::vector<Tok>{Tok::Ident, Tok::Number, Tok::Ident, Tok::Colon, Tok::Ident, Tok::Dot,
                              Tok::Ident, Tok::LParen, Tok::Ident, Tok::Colon, Tok::Number,
                              Tok::Ident, Tok::RParen, Tok::End}));
  EXPECT_EQ(toks[4].text, "cf1");
  EXPECT_DOUBLE_EQ(toks[10].number, 1.5);
  EXPECT_EQ(toks[10].where.line, 1);
  EXPECT_EQ(toks[10].where.col, 29);
  EXPECT_EQ(toks[10].where.end_col, 32);
}

TEST(Lexer, AByteOrderMarkIsSkipped) {
  Reporter r;
  auto toks = lex_text("\xEF\xBB\xBFscenario \"x\"", r);
  EXPECT_FALSE(r.has_errors());
  ASSERT_EQ(toks.size(), 3u);
  EXPECT_EQ(toks[0].text, "scenario");
  EXPECT_EQ(toks[0].where.col, 1);
}

TEST(Lexer, RangeIsNotADecimalPoint) {
  Reporter r;
  auto toks = lex_text("1..16 2.5 1e3 3.", r);
  ASSERT_FALSE(r.has_errors());
  EXPECT_EQ(kinds(toks), (std::vector<Tok>{Tok::Number, Tok::DotDot, Tok::Number, Tok::Number,
                                           Tok::Number, Tok::Number, Tok::Dot, Tok::End}));
  EXPECT_DOUBLE_EQ(toks[0].number, 1);
  EXPECT_DOUBLE_EQ(toks[2].number, 16);
  EXPECT_DOUBLE_EQ(toks[4].number, 1000);
}

TEST(Lexer, OperatorsAndComments) {
  Reporter r;
  auto toks = lex_text("<= >= < > == != = + - * / ^ % ; , [ ] { } # a comment", r);
  ASSERT_FALSE(r.has_errors());
  EXPECT_EQ(kinds(toks),
            (std::vector<Tok>{Tok::LessEqual, Tok::GreaterEqual, Tok::Less,   Tok::Greater,
                              Tok::Equal,     Tok::NotEqual,     Tok::Assign, Tok::Plus,
                              Tok::Minus,     Tok::Star,         Tok::Slash,  Tok::Caret,
                              Tok::Percent,   Tok::Semicolon,    Tok::Comma,  Tok::LBracket,
                              Tok::RBracket,  Tok::LBrace,       Tok::RBrace, Tok::End}));
}

TEST(Lexer, NewlinesCollapseAndCountLines) {
  Reporter r;
  auto toks = lex_text("a\n\n\n  b\r\nc", r);
  EXPECT_EQ(kinds(toks), (std::vector<Tok>{Tok::Ident, Tok::Newline, Tok::Ident, Tok::Newline,
                                           Tok::Ident, Tok::End}));
  EXPECT_EQ(toks[2].where.line, 4);
  EXPECT_EQ(toks[2].where.col, 3);
  EXPECT_EQ(toks[4].where.line, 5);
}

TEST(Lexer, StringsAndEscapes) {
  Reporter r;
  auto toks = lex_text(R"("posCtlPid.xKp" "a \"q\" b" "été")", r);
  ASSERT_FALSE(r.has_errors());
  EXPECT_EQ(toks[0].text, "posCtlPid.xKp");
  EXPECT_EQ(toks[1].text, "a \"q\" b");
  EXPECT_EQ(toks[2].text, "été");
}

TEST(Lexer, UnterminatedString) {
  Reporter r;
  auto toks = lex_text("scenario \"abc\nduration 1 s", r);
  ASSERT_EQ(r.error_count(), 1);
  EXPECT_EQ(r.diagnostics()[0].message, "unterminated string");
  EXPECT_EQ(r.diagnostics()[0].where.col, 10);
  EXPECT_EQ(toks[1].kind, Tok::Bad);
  EXPECT_EQ(toks[3].text, "duration");  // lexing goes on after the line
}

TEST(Lexer, BadBytesGiveOneDiagnosticPerRun) {
  Reporter r;
  std::string text = "a ";
  text += std::string("\0\0\0", 3);
  text += " b \xff\xfe c $ d";
  auto toks = lex_text(text, r);
  ASSERT_EQ(r.error_count(), 3);
  EXPECT_EQ(r.diagnostics()[0].message, "NUL byte in the file");
  EXPECT_EQ(r.diagnostics()[1].message, "invalid UTF-8 in the file");
  EXPECT_EQ(r.diagnostics()[2].message, "unexpected character `$`");
  EXPECT_EQ(toks[1].kind, Tok::Bad);
  EXPECT_EQ(toks[1].length, 3u);
}

TEST(Lexer, HugeNumberIsAnError) {
  Reporter r;
  lex_text("duration 1e999 s", r);
  ASSERT_EQ(r.error_count(), 1);
  EXPECT_EQ(r.diagnostics()[0].message, "number out of range");
}

TEST(Lexer, LongLineIsFine) {
  Reporter r;
  std::string text(200000, 'x');
  auto toks = lex_text(text, r);
  EXPECT_FALSE(r.has_errors());
  ASSERT_EQ(toks.size(), 2u);
  EXPECT_EQ(toks[0].text.size(), 200000u);
}

}  // namespace
}  // namespace crazysim::dsl
