// The syntax tree of a scenario file, as written (no units applied, no names resolved).
// The evaluator (dsl/evaluator.h) gives it meaning.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "dsl/token.h"
#include "dsl/units.h"

namespace crazysim::dsl::ast {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// A unit written after a number or a parenthesis: `m/s`, `%`, `/s`.
struct Unit {
  std::string text;  // as written, without spaces: "m/s"
  Dim dim;
  double to_si = 1;
  SourceRange where;
  std::size_t begin = 0;  // byte offsets of its tokens in the file: [begin, end)
  std::size_t end = 0;
};

// `name: value` or a positional `value` in a call.
struct Arg {
  std::string name;  // "" = positional
  SourceRange name_where;
  ExprPtr value;
};

// The time window written after a formula (Group): `during A .. B`, `from A`, `by T`, `at T`,
// `within D`, `within D after E`, `after E`; and a dwell, `for at least D`.
struct WindowSyntax {
  std::string word;  // "" (none), "during", "from", "by", "at", "within", "after"
  SourceRange where;
  ExprPtr value;            // during: a range; from, by, at: a time; within: a duration
  ExprPtr event;            // after E
  SourceRange event_where;  // the word `after`
  ExprPtr dwell;            // for at least D
  SourceRange dwell_where;
};

struct Expr {
  enum class Kind {
    Number,     // number [unit]
    String,     // "text"
    Name,       // cf1, pid, x
    Paren,      // ( expr ) [unit]
    Tuple,      // ( a, b, c ) [unit]
    List,       // [ a, b ]
    Unary,      // -x, not x
    Binary,     // a + b, a and b, a <= b
    Range,      // a .. b [step c]: items a, b [, c]
    Call,       // f(args), cf.takeoff(args)
    Index,      // cf[3], cf[1..8]
    Member,     // cf1.position, cf.takeoff
    Aggregate,  // rms tracking_error(cf)
    From,       // circle(..) from cf1.position: a trajectory moved to start at a position
    // Expectations only:
    Group,       // [always|eventually] formula [for at least D] [window]: text = the keyword
    Quantifier,  // all|some|at least|at most: text; items: count (or null), set, body
  };
  Kind kind = Kind::Number;
  SourceRange where;      // the whole expression (first line only when it spans lines)
  std::size_t begin = 0;  // byte offsets in the file: [begin, end)
  std::size_t end = 0;
  double number = 0;       // Number: the value as written
  std::string text;        // Name, String, Member (the member name), Aggregate (rms/max/mean)
  SourceRange text_where;  // Member: the member name; Aggregate: the keyword
  Tok op = Tok::End;       // Unary, Binary (Ident for and/or/implies/not: see `text`)
  std::optional<Unit> unit;
  std::vector<ExprPtr> items;            // operands, elements, callee (Call: items[0]), base, index
  std::vector<Arg> args;                 // Call
  std::unique_ptr<WindowSyntax> window;  // Group
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;
using Block = std::vector<StmtPtr>;

// A keyword clause of a setting: `at (0, 0, 0) m`, `from 1 s`, `in 1..4`.
struct Clause {
  std::string keyword;
  SourceRange where;
  ExprPtr value;
};

struct Stmt {
  enum class Kind {
    Setting,  // keyword [main] {clause} ['=' value] [block]: duration, drone, let, radio, ...
    Command,  // ['broadcast'] target.name(args) | target.set "param" = value
    At,       // at T: command | at T { commands }
    If,       // if cond { } [else { }]
    Expect,   // expect [name:] formula [fails] [in P of seeds]
  };
  Kind kind = Kind::Setting;
  SourceRange where;  // the keyword (Command: the whole call)
  std::string keyword;

  ExprPtr main;                 // Setting: first operand; At: time; If: condition
  std::vector<Clause> clauses;  // Setting
  ExprPtr assign;               // Setting and Command (set): after `=`
  SourceRange assign_where;     // the `=`
  bool has_block = false;
  Block block;       // Setting, At, If (then)
  Block else_block;  // If
  bool has_else = false;

  // Command
  bool broadcast = false;
  ExprPtr call;   // a Call expression (or, for set, the `target.set` Member)
  ExprPtr param;  // set: the parameter name (a String expression)

  // Expect
  std::string name;  // "" = derived from the line
  SourceRange name_where;
  ExprPtr predicate;           // a Group: the formula with its temporal keyword and window
  std::string predicate_text;  // as written, keyword and window included
  bool fails = false;
  SourceRange fails_where;
  ExprPtr seed_share;  // in P of seeds
  SourceRange seed_share_where;
};

// A parsed file.
struct File {
  Block statements;
};

}  // namespace crazysim::dsl::ast
