#include <string>

#include "dsl/diagnostic.h"
#include "dsl/formatter.h"
#include "dsl/reporter.h"
#include "runtime/lsp/features.h"

namespace crazysim::rt::lsp {

nlohmann::json formatting(const Document& doc, std::string& error) {
  dsl::Reporter reporter;
  std::optional<std::string> out = dsl::format_scenario(*doc.file, reporter);
  nlohmann::json edits = nlohmann::json::array();
  if (!out) {
    error = "crazysim fmt: the file does not parse";
    for (const auto& d : reporter.diagnostics()) {
      error += "; " + std::to_string(d.where.line) + ":" + std::to_string(d.where.col) + ": " +
               d.message;
      break;
    }
    return edits;
  }
  if (*out == doc.text) return edits;
  edits.push_back(
      {{"range", range_json({0, 0}, position_of(doc.text, doc.text.size()))}, {"newText", *out}});
  return edits;
}

}  // namespace crazysim::rt::lsp
