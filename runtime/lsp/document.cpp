#include "runtime/lsp/document.h"

#include <cctype>

#include "dsl/lexer.h"
#include "dsl/parser.h"
#include "dsl/reporter.h"

namespace crazysim::rt::lsp {

namespace {

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void collect(const dsl::ast::Block& b, std::vector<const dsl::ast::Stmt*>& out) {
  for (const auto& s : b) {
    if (!s) continue;
    out.push_back(s.get());
    collect(s->block, out);
    collect(s->else_block, out);
  }
}

}  // namespace

std::string path_of_uri(const std::string& uri) {
  const std::string scheme = "file://";
  if (uri.compare(0, scheme.size(), scheme) != 0) return uri;
  std::string rest = uri.substr(scheme.size());
  // file://host/path: the host part is dropped (only localhost makes sense here).
  std::size_t slash = rest.find('/');
  rest = slash == std::string::npos ? "/" : rest.substr(slash);
  std::string out;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size() && hex(rest[i + 1]) >= 0 && hex(rest[i + 2]) >= 0) {
      out += static_cast<char>(hex(rest[i + 1]) * 16 + hex(rest[i + 2]));
      i += 2;
    } else {
      out += rest[i];
    }
  }
  return out;
}

std::string uri_of_path(const std::string& path) {
  static const char* digits = "0123456789ABCDEF";
  std::string out = "file://";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += digits[c >> 4];
      out += digits[c & 15];
    }
  }
  return out;
}

Document::Document(std::string u, std::string t, long long v)
    : uri(std::move(u)), path(path_of_uri(uri)), text(std::move(t)), version(v) {
  file = std::make_unique<dsl::SourceFile>(path, text);
  dsl::Reporter quiet;  // the diagnostics come from the whole front end (diagnostics.cpp)
  tokens = dsl::lex(*file, quiet, &comments);
  tree = dsl::parse(*file, tokens, quiet);
}

const dsl::Token* Document::token_at(std::size_t offset) const {
  const dsl::Token* ending = nullptr;
  for (const auto& t : tokens) {
    if (t.kind == dsl::Tok::Newline || t.kind == dsl::Tok::End) continue;
    if (offset >= t.offset && offset < t.offset + t.length) return &t;
    if (offset == t.offset + t.length) ending = &t;
    if (t.offset > offset) break;
  }
  return ending;
}

std::vector<const dsl::ast::Stmt*> all_statements(const dsl::ast::File& tree) {
  std::vector<const dsl::ast::Stmt*> out;
  collect(tree.statements, out);
  return out;
}

std::string import_path(const std::string& path, const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  return dsl::directory_of(path) + name;
}

}  // namespace crazysim::rt::lsp
