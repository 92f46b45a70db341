#include "dsl/formatter.h"

#include <map>
#include <set>
#include <vector>

#include "dsl/ast.h"
#include "dsl/lexer.h"
#include "dsl/parser.h"

namespace crazysim::dsl {

namespace {

// What the syntax tree tells about tokens that the token kinds alone do not: which `-` is a
// sign, which `(` opens a call, which tokens spell a unit, which `..` joins two plain values.
struct Roles {
  std::set<std::size_t> sign;        // offsets of unary `-` / `+`
  std::set<std::size_t> callee_end;  // end offsets of callees and indexed values
  std::set<std::size_t> unit_first;  // offset of a unit's first token
  std::vector<std::pair<std::size_t, std::size_t>> units;  // [begin, end) of each unit
  std::set<std::size_t> tight_range;  // end offsets of the left side of a tight `..`
};

bool plain(const ast::Expr* e) {
  return e && !e->unit && (e->kind == ast::Expr::Kind::Number || e->kind == ast::Expr::Kind::Name);
}

void walk(const ast::Expr* e, Roles& r);
void walk(const ast::Block& b, Roles& r);

void walk(const ast::Expr* e, Roles& r) {
  if (!e) return;
  using K = ast::Expr::Kind;
  if (e->kind == K::Unary && (e->op == Tok::Minus || e->op == Tok::Plus)) r.sign.insert(e->begin);
  if ((e->kind == K::Call || e->kind == K::Index) && !e->items.empty() && e->items[0])
    r.callee_end.insert(e->items[0]->end);
  if (e->kind == K::Range && e->items.size() >= 2 && plain(e->items[0].get()) &&
      plain(e->items[1].get()))
    r.tight_range.insert(e->items[0]->end);
  if (e->unit) {
    r.unit_first.insert(e->unit->begin);
    r.units.emplace_back(e->unit->begin, e->unit->end);
  }
  for (const auto& i : e->items) walk(i.get(), r);
  for (const auto& a : e->args) walk(a.value.get(), r);
  if (e->window) {
    walk(e->window->value.get(), r);
    walk(e->window->event.get(), r);
    walk(e->window->dwell.get(), r);
  }
}

void walk(const ast::Block& b, Roles& r) {
  for (const auto& s : b) {
    if (!s) continue;
    walk(s->main.get(), r);
    for (const auto& c : s->clauses) walk(c.value.get(), r);
    walk(s->assign.get(), r);
    walk(s->block, r);
    walk(s->else_block, r);
    walk(s->call.get(), r);
    walk(s->param.get(), r);
    walk(s->predicate.get(), r);
    walk(s->seed_share.get(), r);
  }
}

bool is_open(Tok t) { return t == Tok::LParen || t == Tok::LBracket || t == Tok::LBrace; }
bool is_close(Tok t) { return t == Tok::RParen || t == Tok::RBracket || t == Tok::RBrace; }

class Layout {
 public:
  Layout(const SourceFile& file, const std::vector<Token>& tokens,
         const std::vector<Comment>& comments, const Roles& roles)
      : file_(file), roles_(roles), comments_(comments) {
    for (const Token& t : tokens)
      if (t.kind != Tok::Newline && t.kind != Tok::End) toks_.push_back(&t);
    for (std::size_t i = 1; i < toks_.size(); ++i)
      if (toks_[i]->kind == Tok::DotDot &&
          roles_.tight_range.count(toks_[i - 1]->offset + toks_[i - 1]->length))
        tight_dotdot_.insert(toks_[i]->offset);
  }

  std::string run() {
    // The tokens and the comment of each line.
    std::map<int, std::vector<const Token*>> line_tokens;
    std::map<int, const Comment*> line_comment;
    int last_line = 0;
    for (const Token* t : toks_) {
      line_tokens[t->where.line].push_back(t);
      last_line = std::max(last_line, t->where.line);
    }
    for (const Comment& c : comments_) {
      line_comment[c.where.line] = &c;
      last_line = std::max(last_line, c.where.line);
    }
    std::vector<std::string> lines;
    // The brackets open before the current line: kind and the line that opened it.
    std::vector<std::pair<Tok, int>> open;
    const Token* prev = nullptr;
    for (int line = 1; line <= last_line; ++line) {
      auto lt = line_tokens.find(line);
      auto lc = line_comment.find(line);
      const std::vector<const Token*> none;
      const std::vector<const Token*>& ts = lt == line_tokens.end() ? none : lt->second;
      if (ts.empty() && lc == line_comment.end()) {
        lines.emplace_back();
        continue;
      }
      // Closing brackets that start the line belong to the indentation of what they close.
      std::size_t leading_close = 0;
      while (leading_close < ts.size() && is_close(ts[leading_close]->kind)) ++leading_close;
      std::size_t keep = open.size() - std::min(open.size(), leading_close);
      std::string out = indentation(open, keep);
      bool first = true;
      for (const Token* t : ts) {
        if (!first && space_between(*prev, *t)) out += ' ';
        out += spelling(*t);
        first = false;
        prev = t;
        if (is_open(t->kind)) open.emplace_back(t->kind, line);
        if (is_close(t->kind) && !open.empty()) open.pop_back();
      }
      if (lc != line_comment.end()) {
        if (!ts.empty()) out += "  ";
        std::string text = lc->second->text;
        while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r' ||
                                 text.back() == '\f' || text.back() == '\v'))
          text.pop_back();
        out += text;
      }
      lines.push_back(std::move(out));
    }
    while (!lines.empty() && lines.back().empty()) lines.pop_back();
    std::string result;
    for (const auto& l : lines) result += l + "\n";
    return result;
  }

 private:
  std::string spelling(const Token& t) const { return file_.text().substr(t.offset, t.length); }

  // Two spaces per line that opened brackets still open (a block or a continuation):
  // brackets opened on one line count once.
  static std::string indentation(const std::vector<std::pair<Tok, int>>& open, std::size_t keep) {
    std::string s;
    for (std::size_t i = 0; i < keep; ++i)
      if (i + 1 == keep || open[i + 1].second != open[i].second) s += "  ";
    return s;
  }

  bool in_unit(std::size_t offset) const {
    for (const auto& [b, e] : roles_.units)
      if (offset >= b && offset < e) return true;
    return false;
  }

  bool space_between(const Token& a, const Token& b) const {
    const std::size_t a_end = a.offset + a.length;
    switch (b.kind) {
      case Tok::Comma:
      case Tok::Semicolon:
      case Tok::Colon:
      case Tok::RParen:
      case Tok::RBracket:
        return false;
      default:
        break;
    }
    if (a.kind == Tok::LParen || a.kind == Tok::LBracket) return false;
    if (a.kind == Tok::Dot || b.kind == Tok::Dot) return false;
    if ((a.kind == Tok::Minus || a.kind == Tok::Plus) && roles_.sign.count(a.offset)) return false;
    if (roles_.unit_first.count(b.offset)) return true;
    if (in_unit(b.offset)) return false;
    if ((b.kind == Tok::LParen || b.kind == Tok::LBracket) && roles_.callee_end.count(a_end))
      return false;
    if (b.kind == Tok::DotDot) return !roles_.tight_range.count(a_end);
    if (a.kind == Tok::DotDot) return !tight_dotdot_.count(a.offset);
    return true;
  }

  const SourceFile& file_;
  const Roles& roles_;
  const std::vector<Comment>& comments_;
  std::vector<const Token*> toks_;
  std::set<std::size_t> tight_dotdot_;  // offsets of the `..` written without spaces
};

// The tokens (kind, spelling, line) and comments (text, line) of a text, to compare two.
struct Shape {
  std::vector<std::tuple<Tok, std::string, int>> tokens;
  std::vector<std::pair<std::string, int>> comments;
  bool operator==(const Shape& o) const { return tokens == o.tokens && comments == o.comments; }
};

Shape shape_of(const SourceFile& file, const std::vector<Token>& tokens,
               const std::vector<Comment>& comments) {
  Shape s;
  for (const Token& t : tokens)
    if (t.kind != Tok::End)
      s.tokens.emplace_back(t.kind,
                            t.kind == Tok::Newline ? "" : file.text().substr(t.offset, t.length),
                            t.where.line);
  for (const Comment& c : comments) {
    std::string text = c.text;
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r' ||
                             text.back() == '\f' || text.back() == '\v'))
      text.pop_back();
    s.comments.emplace_back(text, c.where.line);
  }
  return s;
}

}  // namespace

std::optional<std::string> format_scenario(const SourceFile& file, Reporter& reporter) {
  std::vector<Comment> comments;
  std::vector<Token> tokens = lex(file, reporter, &comments);
  if (reporter.has_errors()) return std::nullopt;
  ast::File tree = parse(file, tokens, reporter);
  if (reporter.has_errors()) return std::nullopt;
  Roles roles;
  walk(tree.statements, roles);
  std::string text = Layout(file, tokens, comments, roles).run();

  // The promise, checked: the same tokens on the same lines, the same comments.
  SourceFile out(file.name(), text);
  Reporter again;
  std::vector<Comment> out_comments;
  std::vector<Token> out_tokens = lex(out, again, &out_comments);
  Shape before = shape_of(file, tokens, comments);
  Shape after = shape_of(out, out_tokens, out_comments);
  // The lexer's one Newline per run of line ends: trailing blank lines dropped at the end of
  // the file can drop a final Newline token, which ends no statement.
  while (!before.tokens.empty() && std::get<0>(before.tokens.back()) == Tok::Newline)
    before.tokens.pop_back();
  while (!after.tokens.empty() && std::get<0>(after.tokens.back()) == Tok::Newline)
    after.tokens.pop_back();
  if (again.has_errors() || !(before == after)) {
    reporter.file_error(file.name(),
                        "internal error: the layout would change the file's tokens; left as it is",
                        "please report this file");
    return std::nullopt;
  }
  return text;
}

}  // namespace crazysim::dsl
