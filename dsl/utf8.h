// UTF-8 validation, shared by the lexer and the diagnostic printer.
#pragma once

#include <cstddef>
#include <string>

namespace crazysim::dsl {

// Length of the valid UTF-8 sequence starting at s[i] (1..4), 0 when the bytes there
// are not valid UTF-8 (bad lead byte, truncated, overlong, surrogate, > U+10FFFF).
std::size_t utf8_length(const std::string& s, std::size_t i);

}  // namespace crazysim::dsl
