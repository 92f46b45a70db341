#include "dsl/parser.h"

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

using ast::Arg;
using ast::Block;
using ast::Clause;
using ast::Expr;
using ast::ExprPtr;
using ast::Stmt;
using ast::StmtPtr;

// Thrown after a syntax error has been reported; caught at the statement level.
struct SyntaxError {};

// Words that end an expression: they may follow a value but never start one.
const std::set<std::string>& stop_words() {
  static const std::set<std::string> words = {"and",   "or",   "implies", "during", "from",
                                              "to",    "by",   "at",      "in",     "of",
                                              "fails", "else", "seeds"};
  return words;
}

// Keywords that introduce a clause of a setting: `drone cf1 at (..)`, `outage from A to B`.
bool is_clause_keyword(const std::string& s) {
  return s == "at" || s == "from" || s == "to" || s == "in";
}

// Words that may follow an expectation's predicate.
bool is_window_word(const std::string& s) {
  return s == "during" || s == "from" || s == "by" || s == "at" || s == "fails" || s == "in" ||
         s == "for" || s == "until" || s == "after" || s == "before" || s == "within" ||
         s == "between";
}

bool is_terminator(Tok t) {
  return t == Tok::Newline || t == Tok::Semicolon || t == Tok::RBrace || t == Tok::End;
}

std::string location(const Token& open, const Token& here) {
  if (open.where.line == here.where.line) return "at column " + std::to_string(open.where.col);
  return "on line " + std::to_string(open.where.line);
}

class Parser {
 public:
  Parser(const SourceFile& file, const std::vector<Token>& tokens, Reporter& reporter)
      : file_(file), toks_(tokens), reporter_(reporter) {}

  // file -> { statement terminator }
  ast::File parse_file() {
    ast::File f;
    while (true) {
      skip_terminators();
      if (at(Tok::End)) break;
      if (at(Tok::RBrace)) {
        report(peek(), "unexpected `}` with no `{` to close", "remove it");
        ++pos_;
        continue;
      }
      parse_statement_into(f.statements);
    }
    return f;
  }

 private:
  // ---- tokens ---------------------------------------------------------------
  const Token& peek(std::size_t ahead = 0) const {
    std::size_t i = pos_ + ahead;
    return i < toks_.size() ? toks_[i] : toks_.back();
  }
  bool at(Tok t) const { return peek().kind == t; }
  bool at_word(const char* w) const { return peek().kind == Tok::Ident && peek().text == w; }
  const Token& take() {
    const Token& t = peek();
    if (pos_ < toks_.size() - 1) ++pos_;
    last_end_ = t.offset + t.length;
    last_ = &t;
    return t;
  }
  void skip_terminators() {
    while (at(Tok::Newline) || at(Tok::Semicolon)) take();
  }
  void skip_newlines() {
    while (at(Tok::Newline)) take();
  }

  // The source text of the tokens from peek(i) on, up to the end of the statement, an
  // expectation's `fails` or `in`, or the word `stop`; leaves i at the token that ended it.
  std::string text_ahead(std::size_t& i, const char* stop) const {
    std::size_t begin = peek(i).offset, end = begin;
    while (!is_terminator(peek(i).kind)) {
      const Token& t = peek(i);
      if (t.kind == Tok::Ident && (t.text == "fails" || t.text == "in" || (stop && t.text == stop)))
        break;
      end = t.offset + t.length;
      ++i;
      if (pos_ + i >= toks_.size()) break;
    }
    return end > begin ? file_.text().substr(begin, end - begin) : "";
  }

  // ---- errors: every syntax error goes through here --------------------------
  void report(const Token& t, const std::string& message, const std::string& help) {
    if (t.kind == Tok::Bad) return;  // the lexer has already reported it
    reporter_.error(file_, t.where, message, help);
  }
  [[noreturn]] void fail(const Token& t, const std::string& message, const std::string& help = "") {
    report(t, message, help);
    throw SyntaxError{};
  }
  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Tok::Ident:
        return "`" + t.text + "`";
      case Tok::Number:
      case Tok::String:
        return tok_name(t.kind) + " `" +
               (t.text.size() > 40 ? t.text.substr(0, 40) + "..." : t.text) + "`";
      default:
        return tok_name(t.kind);
    }
  }
  const Token& expect(Tok kind, const std::string& what) {
    if (!at(kind)) fail(peek(), "expected " + what + ", found " + describe(peek()));
    return take();
  }
  // Closes a bracket opened at `open`.
  void expect_close(Tok kind, const Token& open) {
    if (at(kind)) {
      take();
      return;
    }
    const Token& here = peek();
    std::string help;
    if (here.where.line != open.where.line)
      help = "add " + tok_name(kind) + " at the end of line " + std::to_string(open.where.line);
    fail(here,
         "expected " + tok_name(kind) + " to close the " + tok_name(open.kind) + " " +
             location(open, here) + ", found " + describe(here),
         help);
  }

  // Skips the rest of a broken statement: to its end, over whole `{ }` groups.
  void sync() {
    int braces = 0;
    while (!at(Tok::End)) {
      Tok k = peek().kind;
      if (braces == 0 && (k == Tok::Newline || k == Tok::Semicolon || k == Tok::RBrace)) return;
      if (k == Tok::LBrace) ++braces;
      if (k == Tok::RBrace) --braces;
      take();
    }
  }

  // Counts the links of a left-leaning chain (`a + b + c`, `f(x).y[1]`) while it is parsed;
  // more than kMaxChain in all is an error, not a tree too deep to evaluate.
  struct Chain {
    explicit Chain(Parser& p) : p_(p) {}
    void link() {
      ++links_;
      if (++p_.chain_ > kMaxChain) {
        const Token& t = p_.peek();
        p_.fail(t,
                "the expression is too long (more than " + std::to_string(kMaxChain) +
                    " operators in a row)",
                "split it with `let`");
      }
    }
    ~Chain() { p_.chain_ -= links_; }
    Parser& p_;
    int links_ = 0;
  };

  struct Nest {
    explicit Nest(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxNesting) {
        const Token& t = p_.peek();
        --p_.depth_;
        p_.fail(t, "nesting too deep (more than " + std::to_string(kMaxNesting) + " levels)",
                "split the expression or the blocks with `let`");
      }
    }
    ~Nest() { --p_.depth_; }
    Parser& p_;
  };

  SourceRange span(const Token& first) const {
    SourceRange r = first.where;
    if (last_ && last_->where.line == first.where.line && last_->where.end_col > r.end_col)
      r.end_col = last_->where.end_col;
    if (last_ && last_->where.line != first.where.line)
      r.end_col = static_cast<int>(file_.line(first.where.line).size()) + 1;
    return r;
  }
  ExprPtr make(Expr::Kind kind, const Token& first) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->where = first.where;
    e->begin = first.offset;
    e->end = first.offset + first.length;
    return e;
  }
  void finish(Expr& e, const Token& first) {
    e.where = span(first);
    e.end = last_end_;
  }

  // ---- statements -----------------------------------------------------------
  // Parses one statement and its terminator; on error reports, skips it and goes on.
  void parse_statement_into(Block& block) {
    std::size_t start = pos_;
    try {
      StmtPtr s = parse_statement();
      if (!is_terminator(peek().kind))
        fail(peek(), "unexpected " + describe(peek()) + " after the end of the statement",
             "put one statement on each line, or separate them with `;`");
      block.push_back(std::move(s));
    } catch (const SyntaxError&) {
      // A stray `{` is not consumed: sync() then skips its whole block.
      if (pos_ == start && !at(Tok::LBrace)) take();
      sync();
    }
    // Statements that an unclosed block gave back (see parse_block) follow this one.
    for (auto& spilled : spill_) block.push_back(std::move(spilled));
    spill_.clear();
  }

  // statement -> expect | at | if | command | setting
  StmtPtr parse_statement() {
    const Token& t = peek();
    if (t.kind == Tok::LBrace)
      fail(t, "a block cannot stand alone",
           "put its `{` at the end of the line that opens it: `drone cf1 at (0, 0, 0) m {`");
    if (t.kind == Tok::Ident && t.text == "else")
      fail(t, "`else` without an `if`", "write `} else {` on the line that closes the `if` block");
    if (t.kind == Tok::LBracket) return parse_command();  // [cf1, cf3].land()
    if (t.kind != Tok::Ident) {
      std::string help = "a statement starts with a keyword such as `drone`, `at` or `expect`";
      fail(t, "expected a statement, found " + describe(t), help);
    }
    if (t.text == "expect") return parse_expect();
    if (t.text == "at") return parse_at();
    if (t.text == "if") return parse_if();
    if (t.text == "broadcast") return parse_command();
    Tok next = peek(1).kind;
    if (next == Tok::Dot || next == Tok::LBracket) return parse_command();
    return parse_setting();
  }

  // block -> '{' { statement terminator } '}'
  void parse_block(Block& block) {
    Nest nest(*this);
    const Token& open = expect(Tok::LBrace, "`{`");
    while (true) {
      skip_terminators();
      if (at(Tok::RBrace)) {
        take();
        return;
      }
      if (at(Tok::End)) {
        // A forgotten `}`: it most likely belongs before the first statement indented no
        // deeper than the line that opened the block, when the statements before it are
        // indented deeper (a file that indents its blocks). The block ends there; the statements
        // from it on go back to the enclosing block (no errors for `at` in a `drone` block).
        std::string_view opening = file_.line(open.where.line);
        int indent =
            1 + static_cast<int>(std::min(opening.find_first_not_of(" \t"), opening.size()));
        std::size_t cut = block.size();
        for (std::size_t i = 0; i < block.size(); ++i)
          if (block[i]->where.line > open.where.line && block[i]->where.col <= indent) {
            cut = i;
            break;
          }
        if (cut == 0 || cut == block.size()) {  // cut 0: the file is not indented
          report(open, "this `{` is never closed", "add `}` after the last statement of the block");
          return;
        }
        report(open, "this `{` is never closed",
               "add `}` before line " + std::to_string(block[cut]->where.line) +
                   ", which is indented as the line of the `{`");
        for (std::size_t i = cut; i < block.size(); ++i) spill_.push_back(std::move(block[i]));
        block.resize(cut);
        return;
      }
      parse_statement_into(block);
    }
  }

  // setting -> NAME [expr] { ('at'|'from'|'to'|'in') expr } ['=' expr] [block]
  StmtPtr parse_setting() {
    auto s = std::make_unique<Stmt>();
    s->kind = Stmt::Kind::Setting;
    const Token& kw = take();
    s->keyword = kw.text;
    s->where = kw.where;
    auto starts_value = [&] {
      const Token& t = peek();
      if (is_terminator(t.kind) || t.kind == Tok::Assign || t.kind == Tok::LBrace) return false;
      return !(t.kind == Tok::Ident && is_clause_keyword(t.text));
    };
    // A name being declared is taken as written: `let s = ..` is then the evaluator's
    // "reserved" error, not a unit without a number.
    static const std::set<std::string> declares = {"let", "for", "sweep", "drone", "fleet"};
    if (declares.count(s->keyword) && at(Tok::Ident)) {
      const Token& name = take();
      s->main = make(Expr::Kind::Name, name);
      s->main->text = name.text;
    } else if (starts_value()) {
      s->main = parse_expr();
    }
    while (peek().kind == Tok::Ident && is_clause_keyword(peek().text)) {
      Clause c;
      const Token& ck = take();
      c.keyword = ck.text;
      c.where = ck.where;
      c.value = parse_expr();
      s->clauses.push_back(std::move(c));
    }
    if (at(Tok::Assign)) {
      s->assign_where = take().where;
      FromOk from_ok(*this);
      s->assign = parse_expr();
    }
    if (at(Tok::LBrace)) {
      s->has_block = true;
      parse_block(s->block);
    }
    if (s->keyword == "drone" && at(Tok::LParen) && s->clauses.empty())
      fail(peek(), "expected `at` before the position",
           "write `drone " + (s->main ? s->main->text : std::string("cf1")) + " at (0, 0, 0) m`");
    return s;
  }

  // at -> 'at' expr ( ':' command | block )
  StmtPtr parse_at() {
    auto s = std::make_unique<Stmt>();
    s->kind = Stmt::Kind::At;
    const Token& kw = take();
    s->keyword = kw.text;
    s->where = kw.where;
    s->main = parse_expr();
    if (at(Tok::Colon)) {
      take();
      s->block.push_back(parse_command());
    } else if (at(Tok::LBrace)) {
      s->has_block = true;
      parse_block(s->block);
    } else {
      fail(peek(), "expected `:` or `{` after the time, found " + describe(peek()),
           "write `at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)`");
    }
    return s;
  }

  // if -> 'if' expr block [ 'else' ( if | block ) ]
  StmtPtr parse_if() {
    Nest nest(*this);
    auto s = std::make_unique<Stmt>();
    s->kind = Stmt::Kind::If;
    const Token& kw = take();
    s->keyword = kw.text;
    s->where = kw.where;
    s->main = parse_expr();
    if (!at(Tok::LBrace))
      fail(peek(), "expected `{` after the condition, found " + describe(peek()));
    s->has_block = true;
    parse_block(s->block);
    if (at_word("else")) {
      take();
      s->has_else = true;
      if (at_word("if")) {
        s->else_block.push_back(parse_if());
      } else {
        parse_block(s->else_block);
      }
    }
    return s;
  }

  // command -> ['broadcast'] postfix [ STRING '=' expr ]
  StmtPtr parse_command() {
    auto s = std::make_unique<Stmt>();
    s->kind = Stmt::Kind::Command;
    const Token& first = peek();
    if (at_word("broadcast")) {
      take();
      s->broadcast = true;
    }
    if (!at(Tok::Ident) && !at(Tok::LBracket))
      fail(peek(),
           "expected a command such as `cf1.land(duration: 2 s)`, found " + describe(peek()));
    const Token& target_tok = peek();
    s->call = parse_postfix();
    s->keyword = "command";
    if (at(Tok::String)) {
      if (s->call->kind != Expr::Kind::Member || s->call->text != "set")
        fail(peek(), "unexpected " + describe(peek()),
             "a parameter is set with `cf1.set \"group.name\" = value`");
      const Token& str = peek();
      s->param = make(Expr::Kind::String, str);
      s->param->text = str.text;
      take();
      if (!at(Tok::Assign))
        fail(peek(), "expected `=` after the parameter name, found " + describe(peek()),
             "write `cf1.set \"" + str.text + "\" = 2`");
      s->assign_where = take().where;
      s->assign = parse_expr();
    } else if (s->call->kind != Expr::Kind::Call) {
      std::string help = "write a command as a call on drones, e.g. `cf1.land(duration: 2 s)`";
      if (s->call->kind == Expr::Kind::Member)
        help = s->call->text == "set" ? "a parameter is set with `cf1.set \"group.name\" = value`"
                                      : "add `()` to call it: `" + s->call->text + "()`";
      reporter_.error(file_, s->call->where, "expected a command, found a value", help);
      throw SyntaxError{};
    }
    s->where = span(first);
    (void)target_tok;
    return s;
  }

  // expect -> 'expect' [NAME ':'] group { 'fails' | 'in' expr 'of' 'seeds' }
  StmtPtr parse_expect() {
    auto s = std::make_unique<Stmt>();
    s->kind = Stmt::Kind::Expect;
    const Token& kw = take();
    s->keyword = kw.text;
    s->where = kw.where;
    if (at(Tok::Ident) && peek(1).kind == Tok::Colon) {
      s->name = peek().text;
      s->name_where = take().where;
      take();
    }
    if (is_terminator(peek().kind))
      fail(peek(), "expected a condition after `expect`, found " + describe(peek()),
           "write e.g. `expect altitude(cf1) <= 2 m`");
    {
      Formula formula(*this, true);
      s->predicate = parse_group(true);
    }
    s->predicate_text =
        file_.text().substr(s->predicate->begin, s->predicate->end - s->predicate->begin);
    const Expr& body = *s->predicate->items[0];
    if (body.kind == Expr::Kind::Name && at(Tok::Ident) && !is_window_word(peek().text))
      // `expect altitude cf1 >= 1 m`: the drone belongs in parentheses.
      fail(peek(), "unexpected " + describe(peek()) + " after `" + body.text + "`",
           "a signal takes its drones in parentheses: `" + body.text + "(" + peek().text + ")`");
    if (at(Tok::Assign)) {
      // `=`, `=<`, `=>`: a student's comparison, not the end of the statement.
      const Token& eq = peek();
      const Token& next = peek(1);
      bool adjacent = !next.space_before && next.offset == eq.offset + eq.length;
      if (adjacent && next.kind == Tok::Less) fail(eq, "`=<` is not a comparison", "write `<=`");
      if (adjacent && next.kind == Tok::Greater) fail(eq, "`=>` is not a comparison", "write `>=`");
      fail(eq, "`=` is not a comparison",
           "compare with `<`, `<=`, `>` or `>=` (a measured signal is never exactly equal)");
    }
    while (at(Tok::Ident)) {
      const Token& w = peek();
      if (is_window_start()) {
        const std::string had = s->predicate->window ? s->predicate->window->word : "";
        fail(w, "an expectation has one time window; this is a second one",
             had.empty() ? "put the clause in parentheses with its own window"
                         : "keep one of `" + had + "` and `" + w.text +
                               "`, or put a clause in parentheses with its own window");
      } else if (w.text == "fails") {
        s->fails = true;
        s->fails_where = take().where;
      } else if (w.text == "in") {
        s->seed_share_where = take().where;
        s->seed_share = parse_expr();
        if (!at_word("of"))
          fail(peek(), "expected `of seeds` after the share, found " + describe(peek()),
               "write `in 95 % of seeds`");
        take();
        if (!at_word("seeds"))
          fail(peek(), "expected `seeds` after `of`, found " + describe(peek()),
               "write `in 95 % of seeds`");
        take();
      } else if (w.text == "before" || w.text == "between" || w.text == "for") {
        if (w.text == "between" && body.kind == Expr::Kind::Binary && is_compare(body.op)) {
          // `altitude(cf1) >= 0.9 m between 4 s and 8 s`: meant as a time window.
          std::size_t i = 1;
          std::string a = text_ahead(i, "and");
          std::string b =
              peek(i).kind == Tok::Ident && peek(i).text == "and" ? text_ahead(++i, nullptr) : "";
          fail(w, "`between` does not start a window of an expectation",
               "write `during " + (a.empty() ? "A" : a) + " .. " + (b.empty() ? "B" : b) + "`");
        }
        if (w.text == "between")
          fail(w, "`between` is not a comparison",
               "bound it from both sides: `" + s->predicate_text + " >= LOW and " +
                   s->predicate_text + " <= HIGH`");
        if (w.text == "for") {
          std::size_t i = 1;
          std::string d = text_ahead(i, nullptr);
          if (d.empty()) d = "2 s";
          fail(w, "a dwell is written `for at least D`",
               "write `for at least " + d + "` (some stretch of " + d +
                   " where it holds throughout), or `during A .. B` for a window");
        }
        fail(w, "`" + w.text + "` does not start a window of an expectation",
             "windows are `during A .. B`, `from A`, `by T`, `at T`, `within D` and `after E`");
      } else {
        break;
      }
    }
    return s;
  }

  // Inside an expectation's formula (not inside a signal's arguments or a list): the
  // temporal keywords, windows, quantifiers and `until` are words of the formula.
  struct Formula {
    Formula(Parser& p, bool on) : p_(p), was_(p.formula_) { p_.formula_ = on; }
    ~Formula() { p_.formula_ = was_; }
    Parser& p_;
    bool was_;
  };

  bool at_quantity_word(std::size_t ahead) const {
    const Token& t = peek(ahead);
    return t.kind == Tok::Ident && (t.text == "least" || t.text == "most");
  }

  // A window word here (not `at least` / `at most`, a quantifier).
  bool is_window_start() const {
    if (!at(Tok::Ident)) return false;
    const std::string& w = peek().text;
    if (w == "at") return !at_quantity_word(1);
    return w == "during" || w == "from" || w == "by" || w == "within" || w == "after";
  }

  // group -> ['always' | 'eventually'] expr ['for' 'at' 'least' D] [window]
  // window -> 'during' A '..' B | 'from' A | 'by' T | 'at' T | 'within' D ['after' E]
  //         | 'after' E
  // A group without a keyword, dwell or window is its formula (`(P or Q)`), unless `top`.
  ExprPtr parse_group(bool top) {
    Nest nest(*this);
    const Token& first = peek();
    auto g = make(Expr::Kind::Group, first);
    if (at_word("always") || at_word("eventually")) {
      g->text = peek().text;
      g->text_where = take().where;
      if (is_terminator(peek().kind) || at(Tok::RParen))
        fail(peek(), "expected a formula after `" + g->text + "`, found " + describe(peek()),
             "write e.g. `" + g->text + " altitude(cf1) >= 1 m`");
    }
    g->items.push_back(parse_expr());
    auto w = std::make_unique<ast::WindowSyntax>();
    if (at_word("for") && peek(1).kind == Tok::Ident && peek(1).text == "at" &&
        at_quantity_word(2)) {
      w->dwell_where = take().where;
      take();
      const Token& least = take();
      if (least.text != "least")
        fail(least, "a dwell is `for at least D`", "write `for at least 2 s`");
      w->dwell = parse_additive();
    }
    if (is_window_start()) {
      const Token& word = take();
      w->word = word.text;
      w->where = word.where;
      if (word.text == "after") {
        w->event_where = word.where;
        w->event = parse_comparison();
      } else if (word.text == "within") {
        w->value = parse_additive();
        if (at_word("after")) {
          w->event_where = take().where;
          w->event = parse_comparison();
        }
      } else {
        w->value = parse_range();
        if (at_word("to")) {
          // Quote the user's own times: `from 4 s to 8 s` -> `during 4 s .. 8 s`.
          const Token& to = peek();
          std::string a = file_.text().substr(w->value->begin, w->value->end - w->value->begin);
          std::size_t i = 1;
          std::string b = text_ahead(i, nullptr);
          fail(to, "a time window is written `A .. B`",
               "write `during " + a + " .. " + (b.empty() ? "B" : b) + "`");
        }
      }
    }
    if (!top && g->text.empty() && !w->dwell && w->word.empty()) return std::move(g->items[0]);
    g->window = std::move(w);
    finish(*g, first);
    return g;
  }

  // quantifier -> ('all' | 'some') SET [':'] expr | 'at' ('least'|'most') K 'of' SET [':'] expr
  bool at_quantifier() const {
    if (!formula_ || !at(Tok::Ident)) return false;
    const std::string& w = peek().text;
    const Tok next = peek(1).kind;
    if (w == "all") return next == Tok::Ident || next == Tok::LBracket;
    if (w == "some") return next == Tok::Ident || next == Tok::LBracket;
    return w == "at" && at_quantity_word(1);
  }

  ExprPtr parse_quantifier() {
    Nest nest(*this);
    const Token& first = take();
    auto q = make(Expr::Kind::Quantifier, first);
    q->text = first.text;
    q->text_where = first.where;
    if (first.text == "at") {
      const Token& word = take();
      q->text = "at " + word.text;
      // `at least 2 cf: ...`: the count's `of` is missing (not a unit after the number).
      if (at(Tok::Number) && peek(1).kind == Tok::Ident && peek(1).text != "of" &&
          !is_unit_name(peek(1).text))
        fail(peek(1), "expected `of` after the count, found " + describe(peek(1)),
             "write `" + q->text + " " + peek().text + " of " + peek(1).text + ": ...`");
      Formula off(*this, false);
      q->items.push_back(parse_additive());
      if (!at_word("of"))
        fail(peek(), "expected `of` after the count, found " + describe(peek()),
             "write `" + q->text + " 2 of cf: ...`");
      take();
    } else {
      q->items.push_back(nullptr);
    }
    {
      Formula off(*this, false);
      q->items.push_back(parse_additive());
    }
    if (at(Tok::Colon)) take();
    if (is_terminator(peek().kind) || at(Tok::RParen))
      fail(peek(), "expected what the drones satisfy after the set, found " + describe(peek()),
           "write e.g. `" + q->text + (q->items[0] ? " 1 of" : "") + " cf: crashed(cf)`");
    q->items.push_back(parse_implies());
    finish(*q, first);
    return q;
  }

  // ---- expressions ----------------------------------------------------------
  // expr -> implies
  ExprPtr parse_expr() {
    Nest nest(*this);
    return parse_implies();
  }

  ExprPtr binary(ExprPtr lhs, const Token& op, ExprPtr rhs, const Token& first) {
    auto e = std::make_unique<Expr>();
    e->kind = Expr::Kind::Binary;
    e->op = op.kind;
    e->text = op.kind == Tok::Ident ? op.text : "";
    e->text_where = op.where;
    e->begin = lhs->begin;
    e->items.push_back(std::move(lhs));
    e->items.push_back(std::move(rhs));
    finish(*e, first);
    return e;
  }

  // implies -> or_expr [ 'implies' implies ]
  ExprPtr parse_implies() {
    const Token& first = peek();
    ExprPtr lhs = parse_or();
    if (at_word("implies")) {
      const Token& op = take();
      Nest nest(*this);
      ExprPtr rhs = parse_implies();
      return binary(std::move(lhs), op, std::move(rhs), first);
    }
    return lhs;
  }

  // or_expr -> and_expr { 'or' and_expr }
  ExprPtr parse_or() {
    const Token& first = peek();
    ExprPtr lhs = parse_and();
    Chain chain(*this);
    while (at_word("or")) {
      chain.link();
      const Token& op = take();
      lhs = binary(std::move(lhs), op, parse_and(), first);
    }
    return lhs;
  }

  // and_expr -> until_expr { 'and' until_expr }
  ExprPtr parse_and() {
    const Token& first = peek();
    ExprPtr lhs = parse_until();
    Chain chain(*this);
    while (at_word("and")) {
      chain.link();
      const Token& op = take();
      lhs = binary(std::move(lhs), op, parse_until(), first);
    }
    return lhs;
  }

  // until_expr -> not_expr [ 'until' not_expr ]   (in a formula)
  ExprPtr parse_until() {
    const Token& first = peek();
    ExprPtr lhs = parse_not();
    if (formula_ && at_word("until")) {
      const Token& op = take();
      Nest nest(*this);
      ExprPtr rhs = parse_not();
      if (at_word("until"))
        fail(peek(), "`until` does not chain", "put one of them in parentheses");
      return binary(std::move(lhs), op, std::move(rhs), first);
    }
    return lhs;
  }

  // not_expr -> 'not' not_expr | quantifier | comparison
  ExprPtr parse_not() {
    if (at_quantifier()) return parse_quantifier();
    // `P implies eventually Q within 2 s`: a clause with its keyword, to its window.
    if (formula_ && (at_word("always") || at_word("eventually"))) return parse_group(false);
    if (at_word("not")) {
      Nest nest(*this);
      const Token& op = take();
      ExprPtr e = make(Expr::Kind::Unary, op);
      e->op = Tok::Ident;
      e->text = "not";
      e->text_where = op.where;
      e->items.push_back(parse_not());
      finish(*e, op);
      return e;
    }
    return parse_comparison();
  }

  static bool is_compare(Tok t) {
    return t == Tok::Less || t == Tok::LessEqual || t == Tok::Greater || t == Tok::GreaterEqual ||
           t == Tok::Equal || t == Tok::NotEqual;
  }

  // comparison -> range [ ('<'|'<='|'>'|'>='|'=='|'!=') range ]
  ExprPtr parse_comparison() {
    const Token& first = peek();
    ExprPtr lhs = parse_range();
    if (is_compare(peek().kind)) {
      const Token& op = take();
      ExprPtr e = binary(std::move(lhs), op, parse_range(), first);
      if (is_compare(peek().kind))
        fail(peek(), "comparisons do not chain", "combine two comparisons with `and`");
      return e;
    }
    return lhs;
  }

  // range -> additive [ '..' additive [ 'step' additive ] | 'from' additive ]
  // `from` (a trajectory's start) only inside brackets and after `=`: elsewhere it is a
  // clause (`wind 2 m/s from 90 deg`, `outage from A to B`) or a window (`expect .. from T`).
  ExprPtr parse_range() {
    const Token& first = peek();
    ExprPtr lhs = parse_additive();
    if (at(Tok::DotDot)) {
      const Token& op = take();
      ExprPtr e = binary(std::move(lhs), op, parse_additive(), first);
      e->kind = Expr::Kind::Range;
      if (at_word("step")) {
        take();
        e->items.push_back(parse_additive());
        finish(*e, first);
      }
      return e;
    }
    if (from_ok_ && at_word("from")) {
      const Token& op = take();
      ExprPtr e = binary(std::move(lhs), op, parse_additive(), first);
      e->kind = Expr::Kind::From;
      return e;
    }
    return lhs;
  }

  // Inside brackets and after `=`, `from` is the trajectory operator (parse_range).
  struct FromOk {
    explicit FromOk(Parser& p) : p_(p), was_(p.from_ok_) { p_.from_ok_ = true; }
    ~FromOk() { p_.from_ok_ = was_; }
    Parser& p_;
    bool was_;
  };

  // additive -> term { ('+'|'-') term }
  ExprPtr parse_additive() {
    const Token& first = peek();
    ExprPtr lhs = parse_term();
    Chain chain(*this);
    while (at(Tok::Plus) || at(Tok::Minus)) {
      chain.link();
      const Token& op = take();
      lhs = binary(std::move(lhs), op, parse_term(), first);
    }
    return lhs;
  }

  // term -> unary { ('*'|'/') unary }
  ExprPtr parse_term() {
    const Token& first = peek();
    ExprPtr lhs = parse_unary();
    Chain chain(*this);
    while (at(Tok::Star) || at(Tok::Slash)) {
      chain.link();
      const Token& op = take();
      lhs = binary(std::move(lhs), op, parse_unary(), first);
    }
    return lhs;
  }

  // unary -> ('-'|'+') unary | postfix
  ExprPtr parse_unary() {
    if (at(Tok::Minus) || at(Tok::Plus)) {
      Nest nest(*this);
      const Token& op = take();
      ExprPtr e = make(Expr::Kind::Unary, op);
      e->op = op.kind;
      e->items.push_back(parse_unary());
      finish(*e, op);
      return e;
    }
    return parse_postfix();
  }

  // postfix -> primary { '(' args ')' | '[' expr ']' | '.' NAME }
  ExprPtr parse_postfix() {
    const Token& first = peek();
    ExprPtr e = parse_primary();
    Chain chain(*this);
    while (true) {
      if (at(Tok::LParen) || at(Tok::LBracket) || at(Tok::Dot)) chain.link();
      if (at(Tok::LParen)) {
        const Token& open = take();
        auto call = std::make_unique<Expr>();
        call->kind = Expr::Kind::Call;
        call->begin = e->begin;
        call->items.push_back(std::move(e));
        parse_args(call->args, open);
        finish(*call, first);
        e = std::move(call);
      } else if (at(Tok::LBracket)) {
        const Token& open = take();
        auto index = std::make_unique<Expr>();
        index->kind = Expr::Kind::Index;
        index->begin = e->begin;
        index->items.push_back(std::move(e));
        skip_newlines();
        FromOk from_ok(*this);
        index->items.push_back(parse_expr());
        skip_newlines();
        expect_close(Tok::RBracket, open);
        finish(*index, first);
        e = std::move(index);
      } else if (at(Tok::Dot)) {
        take();
        if (!at(Tok::Ident)) fail(peek(), "expected a name after `.`, found " + describe(peek()));
        const Token& name = take();
        auto member = std::make_unique<Expr>();
        member->kind = Expr::Kind::Member;
        member->begin = e->begin;
        member->text = name.text;
        member->text_where = name.where;
        member->items.push_back(std::move(e));
        finish(*member, first);
        e = std::move(member);
      } else {
        return e;
      }
    }
  }

  // args -> [ arg { ',' arg } [','] ]      arg -> [NAME ':'] expr
  void parse_args(std::vector<Arg>& args, const Token& open) {
    FromOk from_ok(*this);
    Formula off(*this, false);
    skip_newlines();
    while (!at(Tok::RParen)) {
      Arg a;
      if (at(Tok::Ident) && peek(1).kind == Tok::Colon) {
        const Token& name = take();
        a.name = name.text;
        a.name_where = name.where;
        take();
        for (const auto& other : args)
          if (other.name == a.name)
            fail(name, "argument `" + a.name + "` is given twice", "remove one of them");
      } else if (at(Tok::Ident) && peek(1).kind == Tok::Assign) {
        fail(peek(1), "an argument is named with `:`, not `=`",
             "write `" + peek().text + ":` instead of `" + peek().text + " =`");
      } else if (!args.empty() && !args.back().name.empty()) {
        fail(peek(), "a positional argument cannot follow named ones", "name it, or move it first");
      }
      a.value = parse_expr();
      args.push_back(std::move(a));
      skip_newlines();
      if (at(Tok::Comma)) {
        take();
        skip_newlines();
        continue;
      }
      break;
    }
    expect_close(Tok::RParen, open);
  }

  // primary -> NUMBER [unit] | STRING | NAME | aggregate | '(' expr ')' [unit]
  //          | '(' expr ',' expr {',' expr} ')' [unit] | '[' [expr {',' expr}] ']'
  // aggregate -> ('rms'|'max'|'mean') postfix
  ExprPtr parse_primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::Number: {
        take();
        ExprPtr e = make(Expr::Kind::Number, t);
        e->number = t.number;
        e->text = t.text;
        parse_unit_suffix(*e);
        finish(*e, t);
        return e;
      }
      case Tok::String: {
        take();
        ExprPtr e = make(Expr::Kind::String, t);
        e->text = t.text;
        return e;
      }
      case Tok::Ident: {
        if ((t.text == "rms" || t.text == "max" || t.text == "mean" || t.text == "min") &&
            peek(1).kind == Tok::Ident && peek(1).text != "of") {
          Nest nest(*this);
          take();
          ExprPtr e = make(Expr::Kind::Aggregate, t);
          e->text = t.text;
          e->text_where = t.where;
          e->items.push_back(parse_postfix());
          finish(*e, t);
          return e;
        }
        if (stop_words().count(t.text) || t.text == "not")
          fail(t, "expected a value, found `" + t.text + "`");
        // `min(a, b)` is the function, `5 min` the unit.
        if (is_unit_name(t.text) && peek(1).kind != Tok::LParen)
          fail(t, "`" + t.text + "` is a unit and needs a number before it",
               "write e.g. `1 " + t.text + "`");
        take();
        ExprPtr e = make(Expr::Kind::Name, t);
        e->text = t.text;
        return e;
      }
      case Tok::LParen: {
        const Token& open = take();
        FromOk from_ok(*this);
        skip_newlines();
        if (at(Tok::RParen)) fail(peek(), "expected a value inside `( )`, found `)`");
        ExprPtr first = formula_ ? parse_group(false) : parse_expr();
        skip_newlines();
        ExprPtr e;
        if (at(Tok::Comma)) {
          e = make(Expr::Kind::Tuple, open);
          e->items.push_back(std::move(first));
          while (at(Tok::Comma)) {
            take();
            skip_newlines();
            if (at(Tok::RParen)) break;
            e->items.push_back(parse_expr());
            skip_newlines();
          }
        } else {
          e = make(Expr::Kind::Paren, open);
          e->items.push_back(std::move(first));
        }
        expect_close(Tok::RParen, open);
        parse_unit_suffix(*e);
        finish(*e, open);
        return e;
      }
      case Tok::LBracket: {
        const Token& open = take();
        FromOk from_ok(*this);
        Formula off(*this, false);
        ExprPtr e = make(Expr::Kind::List, open);
        skip_newlines();
        while (!at(Tok::RBracket)) {
          e->items.push_back(parse_expr());
          skip_newlines();
          if (!at(Tok::Comma)) break;
          take();
          skip_newlines();
        }
        expect_close(Tok::RBracket, open);
        finish(*e, open);
        return e;
      }
      default:
        fail(t, "expected a value, found " + describe(t));
    }
  }

  bool unit_atom_ahead(std::size_t ahead = 0) const {
    const Token& t = peek(ahead);
    return (t.kind == Tok::Ident && is_unit_name(t.text)) || t.kind == Tok::Percent;
  }

  // unit -> ['/'] unit_atom { '/' unit_atom }     unit_atom -> UNIT ['^' ['-'] NUMBER] | '%'
  void parse_unit_suffix(Expr& e) {
    bool leading_slash = at(Tok::Slash) && unit_atom_ahead(1) && peek(1).kind != Tok::Percent;
    if (!leading_slash && !unit_atom_ahead()) {
      const Token& t = peek();
      // `step` after a range's end (`0.5 .. 1.5 step 0.25`) is not a unit.
      if (e.kind == Expr::Kind::Number && t.kind == Tok::Ident && !stop_words().count(t.text) &&
          t.text != "step") {
        std::string near = closest_name(t.text, unit_names());
        fail(t, "unknown unit `" + t.text + "`",
             near.empty() ? "units are " + list_names(unit_names(), 20)
                          : "the closest known unit is `" + near + "`");
      }
      return;
    }
    ast::Unit u;
    const Token& first = peek();
    u.where = first.where;
    bool divide = false;
    if (leading_slash) {
      take();
      u.text = "/";
      divide = true;
    }
    while (true) {
      const Token& atom = take();
      std::string name = atom.kind == Tok::Percent ? "%" : atom.text;
      UnitInfo info = *find_unit(name);
      int power = 1;
      u.text += name;
      if (at(Tok::Caret)) {
        take();
        bool negative = false;
        if (at(Tok::Minus)) {
          take();
          negative = true;
        }
        const Token& p = peek();
        if (p.kind != Tok::Number || p.number != std::floor(p.number) || p.number > 4)
          fail(p, "expected a small whole power after `^`, found " + describe(p), "write `m/s^2`");
        take();
        power = static_cast<int>(p.number) * (negative ? -1 : 1);
        u.text += "^" + std::string(negative ? "-" : "") + p.text;
      }
      Dim d = info.dim.pow(power);
      double factor = std::pow(info.to_si, power);
      if (divide) {
        u.dim = u.dim / d;
        u.to_si /= factor;
      } else {
        u.dim = u.dim * d;
        u.to_si *= factor;
      }
      if (at(Tok::Slash) && unit_atom_ahead(1) && peek(1).kind != Tok::Percent) {
        take();
        u.text += "/";
        divide = true;
        continue;
      }
      break;
    }
    u.begin = first.offset;
    u.end = last_end_;
    u.where.end_col = last_ ? last_->where.end_col : u.where.end_col;
    if (last_ && last_->where.line != first.where.line) u.where.end_col = first.where.end_col;
    e.unit = std::move(u);
  }

  const SourceFile& file_;
  const std::vector<Token>& toks_;
  Reporter& reporter_;
  std::size_t pos_ = 0;
  std::size_t last_end_ = 0;
  const Token* last_ = nullptr;
  int depth_ = 0;
  Block spill_;           // statements after a forgotten `}`, for the enclosing block
  int chain_ = 0;         // links of the chains being parsed (see Chain)
  bool from_ok_ = false;  // see parse_range
  bool formula_ = false;  // see Formula
};

}  // namespace

ast::File parse(const SourceFile& file, const std::vector<Token>& tokens, Reporter& reporter) {
  return Parser(file, tokens, reporter).parse_file();
}

}  // namespace crazysim::dsl
