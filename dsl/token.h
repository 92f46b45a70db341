// The tokens of the scenario language. Keywords are identifiers; the parser knows them.
#pragma once

#include <cstddef>
#include <string>

#include "dsl/scenario.h"

namespace crazysim::dsl {

enum class Tok {
  Ident,
  Number,
  String,
  LParen,
  RParen,
  LBracket,
  RBracket,
  LBrace,
  RBrace,
  Comma,
  Colon,
  Semicolon,
  Dot,
  DotDot,
  Plus,
  Minus,
  Star,
  Slash,
  Caret,
  Percent,
  Assign,    // =
  Equal,     // ==
  NotEqual,  // !=
  Less,
  LessEqual,
  Greater,
  GreaterEqual,
  Newline,  // ends a statement; only outside ( ) and [ ]
  Bad,      // bytes the lexer rejected (already reported)
  End,
};

// How a token kind reads in a message: "`(`", "a number", "the end of the line".
std::string tok_name(Tok t);

struct Token {
  Tok kind = Tok::End;
  std::string text;        // identifier, number spelling, or the decoded string value
  double number = 0;       // Tok::Number
  std::size_t offset = 0;  // byte offset of the first character in the file
  std::size_t length = 0;  // bytes
  SourceRange where;
  bool space_before = false;  // whitespace (or a comment) precedes the token
};

// A `# ...` comment: not a token (the parser never sees it); kept for the formatter.
struct Comment {
  std::string text;        // from `#` to the end of the line, without the line end
  std::size_t offset = 0;  // byte offset of the `#`
  SourceRange where;
};

}  // namespace crazysim::dsl
