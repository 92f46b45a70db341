#include "runtime/sim/source_quotes.h"

#include <fstream>

namespace crazysim::rt {

void quote_source_lines(const std::string& file, std::vector<dsl::Diagnostic>& diagnostics) {
  bool needed = false;
  for (const auto& d : diagnostics) needed |= d.where.line > 0 && d.source_line.empty();
  if (!needed) return;
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (auto& d : diagnostics)
    if (d.where.line > 0 && d.source_line.empty() && d.where.line <= static_cast<int>(lines.size()))
      d.source_line = lines[d.where.line - 1];
}

}  // namespace crazysim::rt
