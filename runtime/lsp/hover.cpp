#include <string>

#include "runtime/lsp/features.h"
#include "runtime/lsp/vocabulary.h"

namespace crazysim::rt::lsp {

namespace {

using dsl::Tok;

// The source line of the statement that declares `name` (`let`, `for`, `sweep`, `drone`,
// `fleet`), or "".
std::string declaration(const Document& doc, const std::string& name, std::string& keyword) {
  for (const dsl::ast::Stmt* s : all_statements(doc.tree)) {
    if (s->kind != dsl::ast::Stmt::Kind::Setting || !s->main) continue;
    if (s->keyword != "let" && s->keyword != "for" && s->keyword != "sweep" &&
        s->keyword != "drone" && s->keyword != "fleet")
      continue;
    if (s->main->kind != dsl::ast::Expr::Kind::Name || s->main->text != name) continue;
    keyword = s->keyword;
    std::string line(doc.file->line(s->where.line));
    std::size_t b = line.find_first_not_of(" \t");
    return b == std::string::npos ? line : line.substr(b);
  }
  return "";
}

std::string fleet_of(const Document& doc, const std::string& name) {
  for (const dsl::ast::Stmt* s : all_statements(doc.tree)) {
    if (s->keyword != "fleet" || !s->main) continue;
    const std::string& f = s->main->text;
    if (name.size() > f.size() && name.compare(0, f.size(), f) == 0 &&
        name.find_first_not_of("0123456789", f.size()) == std::string::npos)
      return f;
  }
  return "";
}

std::string describe(const Document& doc, const dsl::Token& t) {
  std::size_t i = doc.index_of(&t);
  const dsl::Token* prev = i > 0 ? &doc.tokens[i - 1] : nullptr;
  const dsl::Token* next = i + 1 < doc.tokens.size() ? &doc.tokens[i + 1] : nullptr;
  if (t.kind == Tok::String) {
    if (const TocEntry* e = find_toc(t.text)) return toc_doc(*e);
    if (prev && prev->kind == Tok::Ident && prev->text == "import")
      return "imports `" + import_path(doc.path, t.text) + "`";
    return "";
  }
  if (t.kind == Tok::Percent) return unit_doc("%");
  if (t.kind != Tok::Ident) return "";
  const std::string& w = t.text;
  if (prev && prev->kind == Tok::Dot) {
    for (const auto& c : command_names())
      if (c == w)
        return "`" + w + "(...)`: a command of the timeline, `at T: drones." + w + "(...)`";
    return "";
  }
  std::string keyword;
  std::string decl = declaration(doc, w, keyword);
  if (!decl.empty()) return "(" + keyword + ") `" + decl + "`";
  std::string fleet = fleet_of(doc, w);
  if (!fleet.empty()) return "a drone of the fleet `" + fleet + "`";
  if (next && next->kind == Tok::LParen)
    if (const Word* s = find_signal(w)) return "signal " + s->doc;
  if (const Word* k = find_keyword(w)) return "keyword " + k->doc;
  // A unit: after a number or a `)`, or a `/` within a unit.
  if (prev && (prev->kind == Tok::Number || prev->kind == Tok::RParen || prev->kind == Tok::Slash))
    if (std::string u = unit_doc(w); !u.empty()) return u;
  if (const Word* s = find_signal(w)) return "signal " + s->doc;
  if (std::string u = unit_doc(w); !u.empty()) return u;
  return "";
}

}  // namespace

nlohmann::json hover(const Document& doc, Position at) {
  const dsl::Token* t = doc.token_at(offset_of(doc.text, at));
  if (!t) return nullptr;
  std::string text = describe(doc, *t);
  if (text.empty()) return nullptr;
  return {{"contents", {{"kind", "markdown"}, {"value", text}}},
          {"range", range_json(position_of(doc.text, t->offset),
                               position_of(doc.text, t->offset + t->length))}};
}

}  // namespace crazysim::rt::lsp
