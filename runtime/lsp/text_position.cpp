#include "runtime/lsp/text_position.h"

#include <algorithm>

namespace crazysim::rt::lsp {

namespace {

// The byte length of the UTF-8 sequence starting with `c` (1 for an invalid lead byte).
std::size_t sequence_length(unsigned char c) {
  if (c < 0x80) return 1;
  if ((c >> 5) == 0x6) return 2;
  if ((c >> 4) == 0xE) return 3;
  if ((c >> 3) == 0x1E) return 4;
  return 1;
}

std::size_t line_start(const std::string& text, int line) {
  std::size_t pos = 0;
  for (int l = 0; l < line; ++l) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) return text.size();
    pos = nl + 1;
  }
  return pos;
}

std::string_view line_at(const std::string& text, std::size_t start) {
  std::size_t end = text.find('\n', start);
  if (end == std::string::npos) end = text.size();
  return std::string_view(text).substr(start, end - start);
}

}  // namespace

int utf16_length(std::string_view line, std::size_t bytes) {
  int units = 0;
  std::size_t i = 0;
  bytes = std::min(bytes, line.size());
  while (i < bytes) {
    std::size_t n = sequence_length(static_cast<unsigned char>(line[i]));
    if (i + n > line.size()) n = 1;
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return units;
}

std::size_t offset_of(const std::string& text, Position p) {
  if (p.line < 0) return 0;
  std::size_t start = line_start(text, p.line);
  std::string_view line = line_at(text, start);
  std::size_t i = 0;
  int units = 0;
  while (i < line.size() && units < p.character) {
    std::size_t n = sequence_length(static_cast<unsigned char>(line[i]));
    if (i + n > line.size()) n = 1;
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return start + i;
}

Position position_of(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  Position p;
  std::size_t start = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++p.line;
      start = i + 1;
    }
  p.character = utf16_length(std::string_view(text).substr(start), offset - start);
  return p;
}

Position position_of_column(const std::string& text, int line, int col) {
  Position p;
  p.line = std::max(0, line - 1);
  std::size_t start = line_start(text, p.line);
  std::string_view l = line_at(text, start);
  // The front end counts columns in bytes from after a byte-order mark on the first line.
  std::size_t skip = (p.line == 0 && l.substr(0, 3) == "\xEF\xBB\xBF") ? 3 : 0;
  std::size_t bytes = skip + static_cast<std::size_t>(std::max(0, col - 1));
  p.character = utf16_length(l, bytes);
  return p;
}

}  // namespace crazysim::rt::lsp
