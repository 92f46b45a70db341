// An open scenario file of the language server: its text, and that text lexed and parsed
// (errors allowed: the parser resumes at the next statement, so a file being typed still
// has a tree for hover, completion and definitions).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/source_file.h"
#include "dsl/token.h"

namespace crazysim::rt::lsp {

// "file:///a/b%20c.scn" -> "/a/b c.scn"; another scheme is returned as it is.
std::string path_of_uri(const std::string& uri);
// "/a/b c.scn" -> "file:///a/b%20c.scn".
std::string uri_of_path(const std::string& path);

struct Document {
  Document(std::string uri, std::string text, long long version);
  std::string uri, path, text;
  long long version = 0;
  std::unique_ptr<dsl::SourceFile> file;
  std::vector<dsl::Token> tokens;  // Newline and End included, as the lexer gives them
  std::vector<dsl::Comment> comments;
  dsl::ast::File tree;
  // The drones of the scenario as the front end evaluated it (fleets' members included):
  // set by diagnostics() when the file has no error.
  std::vector<std::string> drones;

  // The token at byte `offset` (or the one ending right there), not Newline or End.
  const dsl::Token* token_at(std::size_t offset) const;
  // The index of token `t` in `tokens`.
  std::size_t index_of(const dsl::Token* t) const {
    return static_cast<std::size_t>(t - tokens.data());
  }
};

// Every statement of the tree, nested ones included, in source order.
std::vector<const dsl::ast::Stmt*> all_statements(const dsl::ast::File& tree);
// The path an `import "name"` of the file at `path` reads.
std::string import_path(const std::string& path, const std::string& name);

}  // namespace crazysim::rt::lsp
