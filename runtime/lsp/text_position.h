// LSP positions (0-based line, UTF-16 code units) and byte offsets into UTF-8 text.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace crazysim::rt::lsp {

struct Position {
  int line = 0;       // 0-based
  int character = 0;  // UTF-16 code units from the line's start
};

// UTF-16 code units in the first `bytes` bytes of `line` (an invalid UTF-8 byte counts 1).
int utf16_length(std::string_view line, std::size_t bytes);
// The byte offset in `text` of an LSP position, clamped to its line and to the text.
std::size_t offset_of(const std::string& text, Position p);
// The LSP position of byte `offset` of `text`.
Position position_of(const std::string& text, std::size_t offset);
// The position of the front end's 1-based line and 1-based byte column.
Position position_of_column(const std::string& text, int line, int col);

}  // namespace crazysim::rt::lsp
