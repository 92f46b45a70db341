#include <cctype>
#include <set>
#include <string>

#include "runtime/lsp/features.h"
#include "runtime/lsp/vocabulary.h"

namespace crazysim::rt::lsp {

namespace {

using dsl::Tok;

// LSP CompletionItemKind values.
constexpr int kFunction = 3, kVariable = 6, kUnit = 11, kValue = 12, kKeyword = 14, kConstant = 21;

nlohmann::json item(const std::string& label, int kind, const std::string& detail,
                    const std::string& doc = "") {
  nlohmann::json j = {{"label", label}, {"kind", kind}, {"detail", detail}};
  if (!doc.empty()) j["documentation"] = {{"kind", "markdown"}, {"value", doc}};
  return j;
}

// The drones the file declares: `drone NAME`, a fleet's name and every drone of every fleet
// as the front end last evaluated the file (Document::drones).
std::vector<std::string> drone_names(const Document& doc) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  auto add = [&](const std::string& n) {
    if (seen.insert(n).second) names.push_back(n);
  };
  for (const dsl::ast::Stmt* s : all_statements(doc.tree))
    if ((s->keyword == "drone" || s->keyword == "fleet") && s->main &&
        s->main->kind == dsl::ast::Expr::Kind::Name)
      add(s->main->text);
  for (const auto& d : doc.drones) add(d);
  return names;
}

// Inside a string on this line before `offset`: the offset of the string's first byte.
bool in_string(const std::string& text, std::size_t offset, std::size_t& start) {
  std::size_t line = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  line = (line == std::string::npos || offset == 0) ? 0 : line + 1;
  bool inside = false;
  for (std::size_t i = line; i < offset && i < text.size(); ++i) {
    char c = text[i];
    if (!inside && c == '#') return false;  // a comment
    if (c == '"') {
      inside = !inside;
      start = i + 1;
    } else if (inside && c == '\\') {
      ++i;
    }
  }
  return inside;
}

}  // namespace

nlohmann::json completion(const Document& doc, Position at) {
  const std::size_t offset = offset_of(doc.text, at);
  nlohmann::json items = nlohmann::json::array();
  std::size_t start = 0;
  if (in_string(doc.text, offset, start)) {
    // A param or log name: the edit replaces what is typed of it (names hold dots).
    nlohmann::json range = range_json(position_of(doc.text, start), at);
    for (const auto& e : toc()) {
      nlohmann::json j = item(e.name, e.param ? kConstant : kValue,
                              std::string(e.param ? "param " : "log ") + e.type, toc_doc(e));
      j["textEdit"] = {{"range", range}, {"newText", e.name}};
      j["filterText"] = e.name;
      items.push_back(std::move(j));
    }
    return items;
  }
  // The token before the word being typed.
  std::size_t word = offset;
  while (word > 0 && (std::isalnum(static_cast<unsigned char>(doc.text[word - 1])) ||
                      doc.text[word - 1] == '_'))
    --word;
  std::size_t before = word;
  while (before > 0 && (doc.text[before - 1] == ' ' || doc.text[before - 1] == '\t')) --before;
  const char prev = before > 0 ? doc.text[before - 1] : '\n';
  if (prev == '.' && before == word) {
    for (const auto& c : command_names()) items.push_back(item(c, kFunction, "command"));
    items.push_back(item("position", kVariable, "the drone's position (a value)"));
    return items;
  }
  const bool after_value =
      before > 0 && (std::isdigit(static_cast<unsigned char>(prev)) || prev == ')');
  if (after_value) {
    for (const auto& u : unit_names()) {
      nlohmann::json j = item(u, kUnit, "unit", unit_doc(u));
      j["sortText"] = "0" + u;  // units first after a number
      items.push_back(std::move(j));
    }
  }
  for (const auto& k : keywords()) items.push_back(item(k.name, kKeyword, "keyword", k.doc));
  for (const auto& s : signals()) items.push_back(item(s.name, kFunction, "signal", s.doc));
  for (const auto& d : drone_names(doc)) items.push_back(item(d, kVariable, "drone"));
  for (const dsl::ast::Stmt* s : all_statements(doc.tree))
    if ((s->keyword == "let" || s->keyword == "for" || s->keyword == "sweep") && s->main &&
        s->main->kind == dsl::ast::Expr::Kind::Name)
      items.push_back(item(s->main->text, kVariable, s->keyword));
  return items;
}

}  // namespace crazysim::rt::lsp
