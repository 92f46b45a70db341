#include "dsl/lexer.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "dsl/utf8.h"

namespace crazysim::dsl {

std::string tok_name(Tok t) {
  switch (t) {
    case Tok::Ident:
      return "a name";
    case Tok::Number:
      return "a number";
    case Tok::String:
      return "a string";
    case Tok::LParen:
      return "`(`";
    case Tok::RParen:
      return "`)`";
    case Tok::LBracket:
      return "`[`";
    case Tok::RBracket:
      return "`]`";
    case Tok::LBrace:
      return "`{`";
    case Tok::RBrace:
      return "`}`";
    case Tok::Comma:
      return "`,`";
    case Tok::Colon:
      return "`:`";
    case Tok::Semicolon:
      return "`;`";
    case Tok::Dot:
      return "`.`";
    case Tok::DotDot:
      return "`..`";
    case Tok::Plus:
      return "`+`";
    case Tok::Minus:
      return "`-`";
    case Tok::Star:
      return "`*`";
    case Tok::Slash:
      return "`/`";
    case Tok::Caret:
      return "`^`";
    case Tok::Percent:
      return "`%`";
    case Tok::Assign:
      return "`=`";
    case Tok::Equal:
      return "`==`";
    case Tok::NotEqual:
      return "`!=`";
    case Tok::Less:
      return "`<`";
    case Tok::LessEqual:
      return "`<=`";
    case Tok::Greater:
      return "`>`";
    case Tok::GreaterEqual:
      return "`>=`";
    case Tok::Newline:
      return "the end of the line";
    case Tok::Bad:
      return "a bad character";
    case Tok::End:
      return "the end of the file";
  }
  return "a token";
}

namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

class Lexer {
 public:
  Lexer(const SourceFile& file, Reporter& reporter, std::vector<Comment>* comments)
      : file_(file), text_(file.text()), reporter_(reporter), comments_(comments) {}

  std::vector<Token> run() {
    bool space = true;
    // A UTF-8 byte-order mark (some editors write one) is not part of the text; columns
    // count from after it, as the editor shows them.
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        advance(1);
        space = true;
        continue;
      }
      if (c == '#') {
        std::size_t start = pos_;
        int col = col_;
        while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
        if (comments_) {
          Comment k;
          k.offset = start;
          k.text = text_.substr(start, pos_ - start);
          if (!k.text.empty() && k.text.back() == '\r') k.text.pop_back();
          k.where = {line_, col, col_};
          comments_->push_back(std::move(k));
        }
        space = true;
        continue;
      }
      if (c == '\n') {
        // One Newline token per run of line ends keeps the parser simple.
        if (tokens_.empty() || tokens_.back().kind != Tok::Newline) {
          emit(Tok::Newline, 1);
          --pos_;  // newline() below consumes the '\n'
        }
        newline();
        space = true;
        continue;
      }
      std::size_t before = tokens_.size();
      lex_token(c);
      if (tokens_.size() > before) tokens_.back().space_before = space;
      space = false;
    }
    Token end;
    end.kind = Tok::End;
    end.offset = text_.size();
    end.where = {line_, col_, col_ + 1};
    tokens_.push_back(end);
    return std::move(tokens_);
  }

 private:
  void advance(std::size_t n) {
    pos_ += n;
    col_ += static_cast<int>(n);
  }
  void newline() {
    ++pos_;
    ++line_;
    col_ = 1;
  }
  char peek(std::size_t ahead = 1) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }

  Token& emit(Tok kind, std::size_t length) {
    Token t;
    t.kind = kind;
    t.offset = pos_;
    t.length = length;
    t.where = {line_, col_, col_ + static_cast<int>(length)};
    if (kind != Tok::Newline) t.text = text_.substr(pos_, length);
    tokens_.push_back(std::move(t));
    advance(length);
    return tokens_.back();
  }

  void lex_token(char c) {
    if (is_ident_start(c)) {
      std::size_t n = 1;
      while (pos_ + n < text_.size() && is_ident_char(text_[pos_ + n])) ++n;
      emit(Tok::Ident, n);
      return;
    }
    if (is_digit(c)) return lex_number();
    if (c == '"') return lex_string();
    switch (c) {
      case '(':
        emit(Tok::LParen, 1);
        return;
      case ')':
        emit(Tok::RParen, 1);
        return;
      case '[':
        emit(Tok::LBracket, 1);
        return;
      case ']':
        emit(Tok::RBracket, 1);
        return;
      case '{':
        emit(Tok::LBrace, 1);
        return;
      case '}':
        emit(Tok::RBrace, 1);
        return;
      case ',':
        emit(Tok::Comma, 1);
        return;
      case ':':
        emit(Tok::Colon, 1);
        return;
      case ';':
        emit(Tok::Semicolon, 1);
        return;
      case '+':
        emit(Tok::Plus, 1);
        return;
      case '-':
        emit(Tok::Minus, 1);
        return;
      case '*':
        emit(Tok::Star, 1);
        return;
      case '/':
        emit(Tok::Slash, 1);
        return;
      case '^':
        emit(Tok::Caret, 1);
        return;
      case '%':
        emit(Tok::Percent, 1);
        return;
      case '.':
        if (peek() == '.') {
          emit(Tok::DotDot, 2);
        } else if (is_digit(peek())) {
          bad(1, "a number needs a digit before its decimal point",
              "write `0" + std::string(1, '.') + std::string(1, peek()) + "...`");
        } else {
          emit(Tok::Dot, 1);
        }
        return;
      case '=':
        emit(peek() == '=' ? Tok::Equal : Tok::Assign, peek() == '=' ? 2 : 1);
        return;
      case '<':
        emit(peek() == '=' ? Tok::LessEqual : Tok::Less, peek() == '=' ? 2 : 1);
        return;
      case '>':
        emit(peek() == '=' ? Tok::GreaterEqual : Tok::Greater, peek() == '=' ? 2 : 1);
        return;
      case '!':
        if (peek() == '=') {
          emit(Tok::NotEqual, 2);
        } else {
          bad(1, "unexpected character `!`", "write `not` to negate");
        }
        return;
      case '&':
        bad(peek() == '&' ? 2 : 1, "unexpected character `&`", "write `and`");
        return;
      case '|':
        bad(peek() == '|' ? 2 : 1, "unexpected character `|`", "write `or`");
        return;
      case '\'':
        bad(1, "unexpected character `'`", "strings are written in double quotes: \"text\"");
        return;
      default:
        break;
    }
    lex_bad_run();
  }

  // A run of bytes no token starts with: one diagnostic for all of them.
  void lex_bad_run() {
    std::size_t n = 0;
    bool has_nul = false, has_invalid = false, has_other = false;
    std::string first_char;
    while (pos_ + n < text_.size()) {
      char c = text_[pos_ + n];
      unsigned char u = static_cast<unsigned char>(c);
      if (c == '\0') {
        has_nul = true;
        ++n;
      } else if (u >= 0x80) {
        std::size_t len = utf8_length(text_, pos_ + n);
        if (len == 0) {
          has_invalid = true;
          ++n;
        } else {
          if (first_char.empty()) first_char = text_.substr(pos_ + n, len);
          has_other = true;
          n += len;
        }
      } else if (u < 0x20 && c != '\n' && c != '\t' && c != '\r') {
        has_other = true;
        if (first_char.empty()) first_char = "?";
        ++n;
      } else if (c == '$' || c == '@' || c == '`' || c == '?' || c == '~' || c == '\\' ||
                 u == 0x7F) {
        has_other = true;
        if (first_char.empty()) first_char = std::string(1, c);
        ++n;
      } else {
        break;
      }
    }
    if (n == 0) n = 1;  // cannot happen: lex_token only calls here for such bytes
    if (has_nul)
      bad(n, "NUL byte in the file", "a scenario is plain text; is this a binary file?");
    else if (has_invalid)
      bad(n, "invalid UTF-8 in the file", "save the file as UTF-8 text");
    else if (first_char.size() > 1)
      bad(n, "unexpected character `" + first_char + "`",
          "names use ASCII letters, digits and `_`; other text belongs in a string");
    else
      bad(n, "unexpected character `" + first_char + "`", "");
    (void)has_other;
  }

  void bad(std::size_t n, const std::string& message, const std::string& help) {
    Token& t = emit(Tok::Bad, n);
    reporter_.error(file_, t.where, message, help);
  }

  void lex_number() {
    std::size_t n = 0;
    while (pos_ + n < text_.size() && is_digit(text_[pos_ + n])) ++n;
    // A '.' belongs to the number only before a digit: `1..4` is a range.
    if (pos_ + n + 1 < text_.size() && text_[pos_ + n] == '.' && is_digit(text_[pos_ + n + 1])) {
      ++n;
      while (pos_ + n < text_.size() && is_digit(text_[pos_ + n])) ++n;
    }
    if (pos_ + n < text_.size() && (text_[pos_ + n] == 'e' || text_[pos_ + n] == 'E')) {
      std::size_t k = n + 1;
      if (pos_ + k < text_.size() && (text_[pos_ + k] == '+' || text_[pos_ + k] == '-')) ++k;
      if (pos_ + k < text_.size() && is_digit(text_[pos_ + k])) {
        while (pos_ + k < text_.size() && is_digit(text_[pos_ + k])) ++k;
        n = k;
      }
    }
    const char* begin = text_.data() + pos_;
    double value = 0;
    auto res = std::from_chars(begin, begin + n, value);
    Token& t = emit(Tok::Number, n);
    if (res.ec == std::errc::result_out_of_range || !std::isfinite(value)) {
      reporter_.error(file_, t.where, "number out of range", "");
      t.kind = Tok::Bad;
      return;
    }
    t.number = value;
  }

  void lex_string() {
    std::size_t n = 1;
    std::string value;
    bool closed = false;
    while (pos_ + n < text_.size()) {
      char c = text_[pos_ + n];
      if (c == '\n') break;
      if (c == '"') {
        ++n;
        closed = true;
        break;
      }
      if (c == '\\' && pos_ + n + 1 < text_.size() && text_[pos_ + n + 1] != '\n') {
        char e = text_[pos_ + n + 1];
        value += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        n += 2;
        continue;
      }
      value += c;
      ++n;
    }
    Token& t = emit(Tok::String, n);
    if (!closed) {
      reporter_.error(file_, {t.where.line, t.where.col, t.where.col + 1}, "unterminated string",
                      "close the string with `\"` on the same line");
      t.kind = Tok::Bad;
      return;
    }
    for (std::size_t i = 0; i < value.size();) {
      unsigned char u = static_cast<unsigned char>(value[i]);
      std::size_t len = utf8_length(value, i);
      if (len == 0 || u == 0) {
        reporter_.error(file_, t.where,
                        u == 0 ? "NUL byte in a string" : "invalid UTF-8 in a string",
                        "save the file as UTF-8 text");
        t.kind = Tok::Bad;
        return;
      }
      i += len;
    }
    t.text = value;
  }

  const SourceFile& file_;
  const std::string& text_;
  Reporter& reporter_;
  std::vector<Comment>* comments_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

}  // namespace

std::vector<Token> lex(const SourceFile& file, Reporter& reporter, std::vector<Comment>* comments) {
  return Lexer(file, reporter, comments).run();
}

}  // namespace crazysim::dsl
