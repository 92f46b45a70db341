#include "dsl/frontend.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "dsl/evaluator.h"
#include "dsl/lexer.h"
#include "dsl/parser.h"
#include "dsl/reporter.h"

namespace crazysim::dsl {

namespace {

constexpr std::size_t kMaxFileBytes = 16 * 1024 * 1024;

// Reads a whole file; nullopt with `why` set when it cannot.
std::optional<std::string> read_file(const std::string& path, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  // In chunks, stopping past the limit: a device such as /dev/zero never ends.
  std::string s;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    s.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (s.size() > kMaxFileBytes) {
      why = "the file is larger than 16 MB";
      return std::nullopt;
    }
  }
  if (in.bad()) {
    why = "read error";
    return std::nullopt;
  }
  return s;
}

std::unique_ptr<ParsedFile> parse_text(std::string text, const std::string& name,
                                       Reporter& reporter, Work& work) {
  auto parsed = std::make_unique<ParsedFile>();
  work.bytes += text.size();
  parsed->source = std::make_unique<SourceFile>(name, std::move(text));
  parsed->tokens = lex(*parsed->source, reporter);
  work.tokens += parsed->tokens.size();
  parsed->syntax = parse(*parsed->source, parsed->tokens, reporter);
  return parsed;
}

LoadResult finish(Reporter& reporter, std::vector<Scenario> variants) {
  LoadResult result;
  result.diagnostics = std::move(reporter.diagnostics());
  if (result.ok()) result.variants = std::move(variants);
  return result;
}

}  // namespace

bool LoadResult::ok() const {
  for (const auto& d : diagnostics)
    if (d.severity == Diagnostic::Severity::Error) return false;
  return true;
}

LoadResult load_scenario_text(std::string_view text, const std::string& file) {
  return load_scenario_text(text, file, Limits{});
}

LoadResult load_scenario_text(std::string_view text, const std::string& file,
                              const Limits& limits) {
  Reporter reporter;
  Work work;
  std::unique_ptr<ParsedFile> main = parse_text(std::string(text), file, reporter, work);
  // Imported files are parsed once, however often the variants evaluate them.
  std::map<std::string, std::unique_ptr<ParsedFile>> imports;
  std::map<std::string, bool> failed;
  ImportLoader loader = [&](const std::string& path, const SourceFile& from,
                            SourceRange where) -> const ParsedFile* {
    std::string full = (!path.empty() && path[0] == '/') ? path : directory_of(from.name()) + path;
    auto it = imports.find(full);
    if (it != imports.end()) return it->second.get();
    if (failed.count(full)) return nullptr;
    std::string why;
    auto content = path.empty() ? std::nullopt : read_file(full, why);
    if (!content) {
      failed[full] = true;
      reporter.error(from, where,
                     "cannot import `" + path + "`: " + (path.empty() ? "empty name" : why),
                     "the path is relative to the importing file");
      return nullptr;
    }
    auto parsed = parse_text(std::move(*content), full, reporter, work);
    const ParsedFile* raw = parsed.get();
    imports[full] = std::move(parsed);
    return raw;
  };
  std::vector<Scenario> variants = evaluate(*main, reporter, loader, limits, &work);
  LoadResult result = finish(reporter, std::move(variants));
  result.work = work;
  return result;
}

LoadResult load_scenario_file(const std::string& path) {
  std::string why;
  auto content = read_file(path, why);
  if (!content) {
    Reporter reporter;
    reporter.file_error(path, "cannot read the file: " + why, "check the path");
    return finish(reporter, {});
  }
  return load_scenario_text(*content, path);
}

}  // namespace crazysim::dsl
