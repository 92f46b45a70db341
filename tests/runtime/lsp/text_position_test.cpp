// runtime/lsp/text_position.cpp: LSP positions count UTF-16 code units; the front end
// counts bytes. A 4-byte character is 2 units, a 2- or 3-byte one is 1.
#include "runtime/lsp/text_position.h"

#include <gtest/gtest.h>

namespace crazysim::rt::lsp {
namespace {

TEST(TextPosition, Utf16Units) {
  const std::string line = "a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80z";  // a é € 😀 z
  EXPECT_EQ(utf16_length(line, 1), 1);
  EXPECT_EQ(utf16_length(line, 3), 2);   // é
  EXPECT_EQ(utf16_length(line, 6), 3);   // €
  EXPECT_EQ(utf16_length(line, 10), 5);  // 😀: a surrogate pair
  EXPECT_EQ(utf16_length(line, 11), 6);
  EXPECT_EQ(utf16_length("\xFF\xFFx", 3), 3);  // invalid bytes count one each
}

TEST(TextPosition, RoundTrips) {
  const std::string text = "x\n\xF0\x9F\x98\x80 = 1\nlast";
  for (std::size_t off = 0; off <= text.size(); ++off) {
    // Every offset at a character boundary maps to a position and back.
    if (off < text.size() && (static_cast<unsigned char>(text[off]) & 0xC0) == 0x80) continue;
    EXPECT_EQ(offset_of(text, position_of(text, off)), off) << off;
  }
  EXPECT_EQ(position_of(text, 7).line, 1);
  EXPECT_EQ(position_of(text, 7).character, 3);  // after "😀 "
  // Out of range: clamped to the line and to the text.
  EXPECT_EQ(offset_of(text, {0, 99}), 1u);
  EXPECT_EQ(offset_of(text, {9, 0}), text.size());
  // The front end's 1-based byte columns.
  EXPECT_EQ(position_of_column(text, 2, 6).character, 3);
  EXPECT_EQ(position_of_column("\xEF\xBB\xBFx y", 1, 3).character, 3);  // after the BOM
}

}  // namespace
}  // namespace crazysim::rt::lsp
