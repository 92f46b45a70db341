#include "dsl/diagnostic.h"

#include <algorithm>
#include <cstddef>

#include "dsl/utf8.h"

namespace crazysim::dsl {

namespace {

const char* severity_name(Diagnostic::Severity s) {
  switch (s) {
    case Diagnostic::Severity::Error:
      return "error";
    case Diagnostic::Severity::Warning:
      return "warning";
    case Diagnostic::Severity::Note:
      return "note";
  }
  return "error";
}

// One displayed character of the source line: its text and the byte it starts at.
struct Cell {
  std::string text;
  std::size_t byte;
};

// The line as a terminal shows it: invalid bytes and control characters become '?'.
std::vector<Cell> display_cells(const std::string& line) {
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < line.size();) {
    unsigned char c = static_cast<unsigned char>(line[i]);
    std::size_t n = utf8_length(line, i);
    if (c == '\t') {
      cells.push_back({"\t", i});
      i += 1;
    } else if (n == 0 || c < 0x20 || c == 0x7F) {
      cells.push_back({"?", i});
      i += 1;
    } else {
      cells.push_back({line.substr(i, n), i});
      i += n;
    }
  }
  return cells;
}

}  // namespace

std::string format_diagnostic(const Diagnostic& d) {
  std::string out = d.file;
  if (d.where.line > 0)
    out += ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.col);
  out += std::string(": ") + severity_name(d.severity) + ": " + d.message + "\n";
  if (d.where.line > 0 && d.where.col > 0) {
    std::vector<Cell> cells = display_cells(d.source_line);
    // Display index of the first and one-past-last highlighted cells.
    std::size_t begin_byte = static_cast<std::size_t>(d.where.col - 1);
    std::size_t end_byte = static_cast<std::size_t>(std::max(d.where.end_col, d.where.col + 1) - 1);
    std::size_t first = cells.size(), last = cells.size();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (first == cells.size() && cells[k].byte >= begin_byte) first = k;
      if (last == cells.size() && cells[k].byte >= end_byte) last = k;
    }
    std::size_t caret_len = std::max<std::size_t>(1, last > first ? last - first : 1);
    // Very long lines show a window around the caret.
    constexpr std::size_t kWindow = 120;
    std::size_t from = 0, to = cells.size();
    if (cells.size() > kWindow) {
      from = first > kWindow / 2 ? first - kWindow / 2 : 0;
      to = std::min(cells.size(), from + kWindow);
      caret_len = std::min(caret_len, kWindow);
    }
    std::string shown, pad;
    if (from > 0) {
      shown += "...";
      pad += "   ";
    }
    for (std::size_t k = from; k < to; ++k) {
      shown += cells[k].text;
      if (k < first) pad += cells[k].text == "\t" ? "\t" : " ";
    }
    if (to < cells.size()) shown += "...";
    if (first > to) pad.clear();  // cannot happen with the window; keeps the caret visible
    out += shown + "\n" + pad + "^" + std::string(caret_len - 1, '~') + "\n";
  }
  if (!d.help.empty()) out += "help: " + d.help + "\n";
  return out;
}

}  // namespace crazysim::dsl
