#include <string>

#include "dsl/diagnostic.h"
#include "dsl/frontend.h"
#include "runtime/lsp/features.h"

namespace crazysim::rt::lsp {

nlohmann::json range_json(Position a, Position b) {
  return {{"start", {{"line", a.line}, {"character", a.character}}},
          {"end", {{"line", b.line}, {"character", b.character}}}};
}

namespace {

// The statement `import "..."` of `doc` that reads `file`, for a diagnostic of an
// imported file: shown there, the imported file's location in the message.
const dsl::ast::Stmt* import_of(const Document& doc, const std::string& file) {
  for (const dsl::ast::Stmt* s : all_statements(doc.tree))
    if (s->keyword == "import" && s->main && s->main->kind == dsl::ast::Expr::Kind::String &&
        import_path(doc.path, s->main->text) == file)
      return s;
  for (const dsl::ast::Stmt* s : all_statements(doc.tree))
    if (s->keyword == "import") return s;
  return nullptr;
}

}  // namespace

nlohmann::json diagnostics(Document& doc) {
  dsl::LoadResult r = dsl::load_scenario_text(doc.text, doc.path);
  if (!r.variants.empty()) {
    doc.drones.clear();
    for (const auto& d : r.variants[0].drones) doc.drones.push_back(d.name);
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : r.diagnostics) {
    std::string message = d.message;
    if (!d.help.empty()) message += "\nhelp: " + d.help;
    Position a, b;
    if (d.file != doc.path) {
      // From an imported file: at the import, located in the message.
      message = d.file + ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.col) +
                ": " + message;
      if (const dsl::ast::Stmt* s = import_of(doc, d.file)) {
        a = position_of_column(doc.text, s->where.line, s->where.col);
        b = position_of_column(doc.text, s->where.line, s->where.end_col);
      }
    } else if (d.where.line > 0) {
      a = position_of_column(doc.text, d.where.line, d.where.col);
      b = position_of_column(doc.text, d.where.line, std::max(d.where.end_col, d.where.col + 1));
    }
    int severity = d.severity == dsl::Diagnostic::Severity::Error     ? 1
                   : d.severity == dsl::Diagnostic::Severity::Warning ? 2
                                                                      : 3;
    out.push_back({{"range", range_json(a, b)},
                   {"severity", severity},
                   {"source", "crazysim"},
                   {"message", message}});
  }
  return out;
}

}  // namespace crazysim::rt::lsp
