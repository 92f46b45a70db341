#include "dsl/parser.h"

#include <gtest/gtest.h>

#include "dsl/lexer.h"

namespace crazysim::dsl {
namespace {

struct Parsed {
  std::unique_ptr<SourceFile> file;
  std::vector<Token> tokens;
  ast::File syntax;
  Reporter reporter;
};

std::unique_ptr<Parsed> parse_text(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  p->file = std::make_unique<SourceFile>("t.scn", text);
  p->tokens = lex(*p->file, p->reporter);
  p->syntax = parse(*p->file, p->tokens, p->reporter);
  return p;
}

std::string messages(Parsed& p) {
  std::string s;
  for (const auto& d : p.reporter.diagnostics())
    s += std::to_string(d.where.line) + ":" + std::to_string(d.where.col) + " " + d.message + "\n";
  return s;
}

using K = ast::Expr::Kind;

TEST(Parser, SettingWithClauseAndUnitOnTuple) {
  auto p = parse_text("drone cf1 at (0, 0.5, 0) m");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  ASSERT_EQ(p->syntax.statements.size(), 1u);
  const ast::Stmt& s = *p->syntax.statements[0];
  EXPECT_EQ(s.kind, ast::Stmt::Kind::Setting);
  EXPECT_EQ(s.keyword, "drone");
  EXPECT_EQ(s.main->kind, K::Name);
  EXPECT_EQ(s.main->text, "cf1");
  ASSERT_EQ(s.clauses.size(), 1u);
  EXPECT_EQ(s.clauses[0].keyword, "at");
  const ast::Expr& pos = *s.clauses[0].value;
  EXPECT_EQ(pos.kind, K::Tuple);
  EXPECT_EQ(pos.items.size(), 3u);
  ASSERT_TRUE(pos.unit);
  EXPECT_EQ(pos.unit->text, "m");
}

TEST(Parser, AtWithCommandAndNamedArguments) {
  auto p = parse_text("at 5 s: cf1.go_to(position: (0.5, 0, 1) m, duration: 2 s)");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  const ast::Stmt& s = *p->syntax.statements[0];
  EXPECT_EQ(s.kind, ast::Stmt::Kind::At);
  EXPECT_EQ(s.main->kind, K::Number);
  EXPECT_EQ(s.main->unit->text, "s");
  ASSERT_EQ(s.block.size(), 1u);
  const ast::Stmt& c = *s.block[0];
  EXPECT_EQ(c.kind, ast::Stmt::Kind::Command);
  ASSERT_EQ(c.call->kind, K::Call);
  EXPECT_EQ(c.call->items[0]->kind, K::Member);
  EXPECT_EQ(c.call->items[0]->text, "go_to");
  ASSERT_EQ(c.call->args.size(), 2u);
  EXPECT_EQ(c.call->args[0].name, "position");
  EXPECT_EQ(c.call->args[1].name, "duration");
}

TEST(Parser, ExpectationParts) {
  auto p = parse_text("expect hold: eventually altitude(cf1) >= 0.97 m during 5 s .. 9 s fails");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  const ast::Stmt& s = *p->syntax.statements[0];
  EXPECT_EQ(s.kind, ast::Stmt::Kind::Expect);
  EXPECT_EQ(s.name, "hold");
  EXPECT_EQ(s.predicate->kind, K::Group);
  EXPECT_EQ(s.predicate->text, "eventually");
  EXPECT_EQ(s.predicate_text, "eventually altitude(cf1) >= 0.97 m during 5 s .. 9 s");
  ASSERT_TRUE(s.predicate->window);
  EXPECT_EQ(s.predicate->window->word, "during");
  EXPECT_EQ(s.predicate->window->value->kind, K::Range);
  EXPECT_TRUE(s.fails);
}

TEST(Parser, Precedence) {
  auto p = parse_text("let x = 1 + 2 * 3 .. 4\nexpect not a and b or c implies d");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  const ast::Expr& r = *p->syntax.statements[0]->assign;
  EXPECT_EQ(r.kind, K::Range);
  EXPECT_EQ(r.items[0]->op, Tok::Plus);
  EXPECT_EQ(r.items[0]->items[1]->op, Tok::Star);
  const ast::Expr& b = *p->syntax.statements[1]->predicate->items[0];
  EXPECT_EQ(b.text, "implies");
  EXPECT_EQ(b.items[0]->text, "or");
  EXPECT_EQ(b.items[0]->items[0]->text, "and");
  EXPECT_EQ(b.items[0]->items[0]->items[0]->text, "not");
}

TEST(Parser, CompoundUnits) {
  auto p = parse_text("let a = 0.75 rad/s\nlet b = 9.81 m/s^2\nlet c = 0.1 /s\nlet d = 2 %");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  EXPECT_EQ(p->syntax.statements[0]->assign->unit->dim, Dim::angular_rate());
  EXPECT_EQ(p->syntax.statements[1]->assign->unit->dim, Dim::acceleration());
  EXPECT_EQ(p->syntax.statements[1]->assign->unit->text, "m/s^2");
  EXPECT_EQ(p->syntax.statements[2]->assign->unit->dim, Dim::rate());
  EXPECT_DOUBLE_EQ(p->syntax.statements[3]->assign->unit->to_si, 0.01);
}

TEST(Parser, BlocksIfElseAndSemicolons) {
  auto p = parse_text(
      "mocap { rate 100 Hz; noise 1 mm }\nif x > 1 { let a = 1 } else if y { let b = 2 } else "
      "{\n}\n");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  EXPECT_EQ(p->syntax.statements[0]->block.size(), 2u);
  const ast::Stmt& i = *p->syntax.statements[1];
  EXPECT_EQ(i.kind, ast::Stmt::Kind::If);
  ASSERT_EQ(i.else_block.size(), 1u);
  EXPECT_EQ(i.else_block[0]->kind, ast::Stmt::Kind::If);
  EXPECT_TRUE(i.else_block[0]->has_else);
}

TEST(Parser, ArgumentsMaySpanLines) {
  auto p = parse_text("at 1 s: cf1.takeoff(\n  height: 1 m,\n  duration: 2 s\n)\nduration 3 s");
  ASSERT_FALSE(p->reporter.has_errors()) << messages(*p);
  EXPECT_EQ(p->syntax.statements.size(), 2u);
}

TEST(Parser, ErrorsResumeAtTheNextStatement) {
  auto p = parse_text(
      "duration 12 s s\nat 1 s cf1.land()\nseed 3\ndrone cf1 at (0, 0 m {\n  model x\n}\nexpect\n");
  EXPECT_EQ(messages(*p),
            "1:15 unexpected `s` after the end of the statement\n"
            "2:8 expected `:` or `{` after the time, found `cf1`\n"
            "4:22 expected `)` to close the `(` at column 14, found `{`\n"
            "7:7 expected a condition after `expect`, found the end of the line\n");
  // seed 3 still parsed
  bool seed = false;
  for (const auto& s : p->syntax.statements) seed = seed || s->keyword == "seed";
  EXPECT_TRUE(seed);
}

TEST(Parser, UnclosedParenAtEndOfLine) {
  auto p = parse_text("at 1 s: cf1.takeoff(height: 1 m\nseed 3\n");
  EXPECT_EQ(messages(*p), "2:1 expected `)` to close the `(` on line 1, found `seed`\n");
}

TEST(Parser, UnknownUnit) {
  auto p = parse_text("duration 12 sec");
  ASSERT_EQ(p->reporter.error_count(), 1);
  EXPECT_EQ(p->reporter.diagnostics()[0].message, "unknown unit `sec`");
  EXPECT_EQ(p->reporter.diagnostics()[0].help, "the closest known unit is `s`");
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
  std::string text =
      "let x = " + std::string(20000, '(') + "1" + std::string(20000, ')') + "\nseed 1\n";
  auto p = parse_text(text);
  ASSERT_EQ(p->reporter.error_count(), 1);
  EXPECT_EQ(p->reporter.diagnostics()[0].message, "nesting too deep (more than 100 levels)");
  EXPECT_EQ(p->syntax.statements.size(), 1u);  // seed 1
}

TEST(Parser, DeepBlocksAndUnariesAreBounded) {
  std::string blocks;
  for (int i = 0; i < 5000; ++i) blocks += "if x {";
  auto p = parse_text(blocks + "\n");
  EXPECT_GE(p->reporter.error_count(), 1);
  auto q = parse_text("let x = " + std::string(50000, '-') + "1\n");
  EXPECT_EQ(q->reporter.error_count(), 1);
  auto r = parse_text("expect " + [] {
    std::string s;
    for (int i = 0; i < 5000; ++i) s += "not ";
    return s;
  }() + "x\n");
  EXPECT_EQ(r->reporter.error_count(), 1);
}

TEST(Parser, StrayClosingBrace) {
  auto p = parse_text("}\nseed 1");
  EXPECT_EQ(messages(*p), "1:1 unexpected `}` with no `{` to close\n");
}

}  // namespace
}  // namespace crazysim::dsl
