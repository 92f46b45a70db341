// dsl/formatter.cpp: the layout rules one by one, and every .scn file of the repository:
// formatted, it parses to the same tree (positions but lines left out), evaluates to the
// same scenarios, and formatting it again changes nothing.
#include "dsl/formatter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/frontend.h"
#include "dsl/lexer.h"
#include "dsl/parser.h"

namespace crazysim::dsl {
namespace {

std::optional<std::string> fmt(const std::string& text, std::string* errors = nullptr) {
  SourceFile f("t.scn", text);
  Reporter r;
  auto out = format_scenario(f, r);
  if (errors)
    for (const auto& d : r.diagnostics()) *errors += format_diagnostic(d);
  return out;
}

std::string fmt_ok(const std::string& text) {
  std::string errors;
  auto out = fmt(text, &errors);
  EXPECT_TRUE(out.has_value()) << errors;
  return out.value_or("<did not format>");
}

TEST(Formatter, SpacesBetweenTokens) {
  EXPECT_EQ(fmt_ok("drone   cf1 at(0,0,0)m\n"), "drone cf1 at (0, 0, 0) m\n");
  EXPECT_EQ(fmt_ok("at 1s:cf1.takeoff( height:1 m,duration :2 s )\n"),
            "at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)\n");
  EXPECT_EQ(fmt_ok("expect altitude (cf1)<=1.2m during 5 s..9 s\n"),
            "expect altitude(cf1) <= 1.2 m during 5 s .. 9 s\n");
  EXPECT_EQ(fmt_ok("let v = 2 m / s\nlet a = 9.81 m/s ^2\nlet r = 0.2/s\n"),
            "let v = 2 m/s\nlet a = 9.81 m/s^2\nlet r = 0.2 /s\n");
  EXPECT_EQ(fmt_ok("let x = - 1 - -2\nlet p = (- 1, 0,+1) m\n"),
            "let x = -1 - -2\nlet p = (-1, 0, +1) m\n");
  EXPECT_EQ(fmt_ok("sweep seed in 1 .. 10\nlet t = 1 s..2 s\n"),
            "sweep seed in 1..10\nlet t = 1 s .. 2 s\n");
  EXPECT_EQ(fmt_ok("fleet cf = line(count: 4)\nat 1 s: cf [ 1 .. 2 ] .land()\n"),
            "fleet cf = line(count: 4)\nat 1 s: cf[1..2].land()\n");
  EXPECT_EQ(fmt_ok("expect s: separation(cf1,cf2)>=0.3 m in 90% of seeds\n"),
            "expect s: separation(cf1, cf2) >= 0.3 m in 90 % of seeds\n");
  EXPECT_EQ(fmt_ok("at 2 s:[cf1,cf2].land()\n"), "at 2 s: [cf1, cf2].land()\n");
  EXPECT_EQ(fmt_ok("world{gusts 0.8 m/s}\n"), "world { gusts 0.8 m/s }\n");
  EXPECT_EQ(fmt_ok("duration 5 s;seed 3\n"), "duration 5 s; seed 3\n");
}

TEST(Formatter, IndentsBlocksAndContinuations) {
  EXPECT_EQ(fmt_ok("drone cf1 at (0, 0, 0) m {\ncontroller mellinger\n      mass 30 g\n}\n"),
            "drone cf1 at (0, 0, 0) m {\n  controller mellinger\n  mass 30 g\n}\n");
  EXPECT_EQ(fmt_ok("if true {\nat 1 s {\ncf1.land()\n}\n} else {\nlet x = 1\n}\n"),
            "if true {\n  at 1 s {\n    cf1.land()\n  }\n} else {\n  let x = 1\n}\n");
  // A call broken over lines: its continuation lines two spaces deeper, as a block's; the
  // closing bracket that starts a line goes back to the line that opened it; brackets
  // opened on one line indent once.
  EXPECT_EQ(fmt_ok("at 1 s {\n cf1.go_to(position: (0, 0, 1) m,\n     duration: 2 s\n )\n}\n"),
            "at 1 s {\n  cf1.go_to(position: (0, 0, 1) m,\n    duration: 2 s\n  )\n}\n");
  EXPECT_EQ(fmt_ok("let l = [(\n1, 2),\n(3, 4)]\nlet m = [\n  [1,\n    2]\n]\n"),
            "let l = [(\n  1, 2),\n  (3, 4)]\nlet m = [\n  [1,\n    2]\n]\n");
}

TEST(Formatter, KeepsCommentsAndLines) {
  // Comments stay on their lines: a whole-line one at the indentation of its block, a
  // trailing one two spaces after the code; trailing spaces go, blank lines stay (an
  // unnamed expectation is named after its line) but those at the end of the file.
  EXPECT_EQ(fmt_ok("# head   \n\n\ndrone cf1 at (0,0,0) m {   # the one\n      # inside\n"
                   "}\n\n\nexpect altitude(cf1) <= 1 m      #  ceiling\n\n\n"),
            "# head\n\n\ndrone cf1 at (0, 0, 0) m {  # the one\n  # inside\n}\n\n\n"
            "expect altitude(cf1) <= 1 m  #  ceiling\n");
  EXPECT_EQ(fmt_ok("#no space after the hash\n"), "#no space after the hash\n");
  EXPECT_EQ(fmt_ok(""), "");
  EXPECT_EQ(fmt_ok("\n\n# only a comment"), "\n\n# only a comment\n");
}

TEST(Formatter, SpellingsAsWritten) {
  // Numbers and strings keep their spelling: `1.0` is not `1`, an escape stays an escape.
  EXPECT_EQ(fmt_ok("scenario \"a \\\"b\\\"\"\nduration 5.0 s\nlet k = 1e-3\n"),
            "scenario \"a \\\"b\\\"\"\nduration 5.0 s\nlet k = 1e-3\n");
}

TEST(Formatter, CrLfTabsAndByteOrderMark) {
  EXPECT_EQ(fmt_ok("\xEF\xBB\xBF"
                   "duration\t5 s\r\nseed 2\r\n"),
            "duration 5 s\nseed 2\n");
}

TEST(Formatter, RefusesWhatDoesNotParse) {
  std::string errors;
  EXPECT_FALSE(fmt("drone cf1 at (0, 0, 0 m\n", &errors).has_value());
  EXPECT_NE(errors.find("t.scn:2:1: error: expected `)` to close the `(` on line 1"),
            std::string::npos)
      << errors;
  errors.clear();
  EXPECT_FALSE(fmt("duration 5 s $\n", &errors).has_value());
  EXPECT_NE(errors.find("t.scn:1:14: error: unexpected character `$`"), std::string::npos)
      << errors;
  errors.clear();
  EXPECT_FALSE(fmt("scenario \"open\n", &errors).has_value());
  EXPECT_NE(errors.find("unterminated string"), std::string::npos) << errors;
}

// ---- every .scn of the repository ---------------------------------------------------

// The tree as the evaluator reads it, one line per node: kinds, names, numbers, units,
// operators and statement lines; not columns or byte offsets. An expectation's text as
// written is compared without its spaces (the one thing of the tree that spaces change).
void dump(const ast::Expr* e, std::ostream& o, int depth);

void dump_block(const ast::Block& b, std::ostream& o, int depth) {
  for (const auto& s : b) {
    std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
    o << pad << "stmt " << static_cast<int>(s->kind) << " " << s->keyword << " line "
      << s->where.line << " b" << s->broadcast << " f" << s->fails << " name=" << s->name << " blk"
      << s->has_block << " else" << s->has_else << "\n";
    std::string text = s->predicate_text;
    text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
    if (!text.empty()) o << pad << " text " << text << "\n";
    dump(s->main.get(), o, depth + 1);
    for (const auto& c : s->clauses) {
      o << pad << " clause " << c.keyword << " line " << c.where.line << "\n";
      dump(c.value.get(), o, depth + 1);
    }
    dump(s->assign.get(), o, depth + 1);
    dump(s->call.get(), o, depth + 1);
    dump(s->param.get(), o, depth + 1);
    dump(s->predicate.get(), o, depth + 1);
    dump(s->seed_share.get(), o, depth + 1);
    dump_block(s->block, o, depth + 1);
    o << pad << " else:\n";
    dump_block(s->else_block, o, depth + 1);
  }
}

void dump(const ast::Expr* e, std::ostream& o, int depth) {
  std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
  if (!e) {
    o << pad << "null\n";
    return;
  }
  o << pad << "expr " << static_cast<int>(e->kind) << " line " << e->where.line << " n" << e->number
    << " t=" << e->text << " op" << static_cast<int>(e->op);
  if (e->unit) o << " unit " << e->unit->text << " " << e->unit->to_si;
  o << "\n";
  for (const auto& i : e->items) dump(i.get(), o, depth + 1);
  for (const auto& a : e->args) {
    o << pad << " arg " << a.name << "\n";
    dump(a.value.get(), o, depth + 1);
  }
  if (e->window) {
    o << pad << " window " << e->window->word << "\n";
    dump(e->window->value.get(), o, depth + 1);
    dump(e->window->event.get(), o, depth + 1);
    dump(e->window->dwell.get(), o, depth + 1);
  }
}

std::string tree_of(const std::string& text) {
  SourceFile f("t.scn", text);
  Reporter r;
  auto tokens = lex(f, r);
  ast::File tree = parse(f, tokens, r);
  std::ostringstream o;
  dump_block(tree.statements, o, 0);
  return o.str();
}

// What the front end makes of a file: its diagnostics (message, line, help) and, for each
// variant, its expectations, drones and commands.
std::string evaluated(const std::string& text, const std::string& path) {
  LoadResult r = load_scenario_text(text, path);
  std::ostringstream o;
  for (const auto& d : r.diagnostics)
    o << "diag " << static_cast<int>(d.severity) << " " << d.file << ":" << d.where.line << " "
      << d.message << " | " << d.help << "\n";
  for (const auto& v : r.variants) {
    o << "variant " << v.variant << " seed " << v.seed << " duration " << v.duration << " title "
      << v.title << " radios " << v.radios.size() << " trajectories " << v.trajectories.size()
      << "\n";
    for (const auto& d : v.drones)
      o << " drone " << d.name << " " << d.position_m.x << " " << d.position_m.y << " "
        << d.position_m.z << " params " << d.params.size() << " line " << d.where.line << "\n";
    for (const auto& c : v.timeline)
      o << " command at " << c.time << " index " << c.body.index() << " drones " << c.targets.size()
        << " line " << c.where.line << "\n";
    for (const auto& x : v.expectations) {
      std::string t = x.text;
      t.erase(std::remove(t.begin(), t.end(), ' '), t.end());
      o << " expect " << x.name << " " << t << " fail" << x.must_fail << " share "
        << x.seed_share.value_or(-1) << " line " << x.where.line << "\n";
    }
  }
  return o.str();
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Formatter, EveryScenarioOfTheRepository) {
  namespace fs = std::filesystem;
  const fs::path root = CRAZYSIM_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const char* dir : {"scenarios", "examples", "tutorials", "tests"})
    for (const auto& e : fs::recursive_directory_iterator(root / dir))
      if (e.is_regular_file() && e.path().extension() == ".scn") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 250u);
  int formatted = 0, refused = 0, changed = 0;
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = read(path);
    SourceFile f(path.string(), text);
    Reporter r;
    auto out = format_scenario(f, r);
    if (!out) {
      // Only a file the lexer or the parser rejects is refused, never for the layout's sake.
      ++refused;
      ASSERT_TRUE(r.has_errors());
      for (const auto& d : r.diagnostics())
        EXPECT_EQ(d.message.find("internal error"), std::string::npos) << d.message;
      EXPECT_FALSE(load_scenario_text(text, path.string()).ok());
      continue;
    }
    ++formatted;
    if (*out != text) ++changed;
    EXPECT_EQ(fmt_ok(*out), *out) << "not idempotent";
    EXPECT_EQ(tree_of(*out), tree_of(text));
    EXPECT_EQ(evaluated(*out, path.string()), evaluated(text, path.string()));
  }
  // The hostile files (binary garbage, NUL bytes, invalid UTF-8) do not lex.
  EXPECT_GE(refused, 3);
  EXPECT_GT(formatted, 240);
  std::printf("formatted %d files (%d changed by the layout), refused %d\n", formatted, changed,
              refused);
}

}  // namespace
}  // namespace crazysim::dsl
