#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "runtime/lsp/features.h"

namespace crazysim::rt::lsp {

namespace {

using dsl::Tok;

bool declares(const dsl::ast::Stmt& s, const std::string& name) {
  return s.kind == dsl::ast::Stmt::Kind::Setting && s.main &&
         s.main->kind == dsl::ast::Expr::Kind::Name && s.main->text == name &&
         (s.keyword == "let" || s.keyword == "for" || s.keyword == "sweep" ||
          s.keyword == "drone" || s.keyword == "fleet");
}

// A fleet's name for one of its drones: `cf` for `cf3`.
bool member_of(const dsl::ast::Stmt& s, const std::string& name) {
  if (s.keyword != "fleet" || !s.main || s.main->kind != dsl::ast::Expr::Kind::Name) return false;
  const std::string& f = s.main->text;
  return name.size() > f.size() && name.compare(0, f.size(), f) == 0 &&
         name.find_first_not_of("0123456789", f.size()) == std::string::npos;
}

nlohmann::json location(const Document& doc, const dsl::ast::Expr& name) {
  return {
      {"uri", doc.uri},
      {"range", range_json(position_of(doc.text, name.begin), position_of(doc.text, name.end))}};
}

// The declaration of `name` in `doc`: the last one before `before`, else the first after
// it; then in the files `doc` imports (depth-first, each file once).
nlohmann::json find(const Document& doc, const std::string& name, std::size_t before,
                    std::set<std::string>& visited, int depth) {
  const dsl::ast::Stmt* best = nullptr;
  const dsl::ast::Stmt* later = nullptr;
  const dsl::ast::Stmt* fleet = nullptr;
  for (const dsl::ast::Stmt* s : all_statements(doc.tree)) {
    if (declares(*s, name)) {
      if (s->main->begin < before)
        best = s;
      else if (!later)
        later = s;
    }
    if (!fleet && member_of(*s, name)) fleet = s;
  }
  if (!best) best = later;
  if (!best) best = fleet;
  if (best) return location(doc, *best->main);
  if (depth > 16) return nullptr;
  for (const dsl::ast::Stmt* s : all_statements(doc.tree)) {
    if (s->keyword != "import" || !s->main || s->main->kind != dsl::ast::Expr::Kind::String)
      continue;
    const std::string path = import_path(doc.path, s->main->text);
    if (!visited.insert(path).second) continue;
    std::ifstream in(path, std::ios::binary);
    if (!in) continue;
    std::ostringstream text;
    text << in.rdbuf();
    Document imported(uri_of_path(path), text.str(), 0);
    nlohmann::json found = find(imported, name, std::string::npos, visited, depth + 1);
    if (!found.is_null()) return found;
  }
  return nullptr;
}

}  // namespace

nlohmann::json definition(const Document& doc, Position at) {
  const dsl::Token* t = doc.token_at(offset_of(doc.text, at));
  if (!t) return nullptr;
  std::size_t i = doc.index_of(t);
  if (t->kind == Tok::String && i > 0 && doc.tokens[i - 1].kind == Tok::Ident &&
      doc.tokens[i - 1].text == "import") {
    const std::string path = import_path(doc.path, t->text);
    return {{"uri", uri_of_path(path)}, {"range", range_json({0, 0}, {0, 0})}};
  }
  if (t->kind != Tok::Ident) return nullptr;
  if (i > 0 && doc.tokens[i - 1].kind == Tok::Dot) return nullptr;  // a command or member
  std::set<std::string> visited{doc.path};
  return find(doc, t->text, t->offset, visited, 0);
}

}  // namespace crazysim::rt::lsp
