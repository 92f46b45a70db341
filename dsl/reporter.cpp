#include "dsl/reporter.h"

#include <utility>

namespace crazysim::dsl {

void Reporter::error(const SourceFile& file, SourceRange where, const std::string& message,
                     const std::string& help) {
  Diagnostic d;
  d.file = file.name();
  d.where = where;
  d.message = message;
  d.help = help;
  d.source_line = std::string(file.line(where.line));
  add(std::move(d));
}

void Reporter::warning(const SourceFile& file, SourceRange where, const std::string& message,
                       const std::string& help) {
  Diagnostic d;
  d.severity = Diagnostic::Severity::Warning;
  d.file = file.name();
  d.where = where;
  d.message = message;
  d.help = help;
  d.source_line = std::string(file.line(where.line));
  add(std::move(d));
}

void Reporter::file_error(const std::string& file, const std::string& message,
                          const std::string& help) {
  Diagnostic d;
  d.file = file;
  d.message = message;
  d.help = help;
  add(std::move(d));
}

bool Reporter::has(const std::string& file, SourceRange where, const std::string& message) const {
  for (const auto& old : diagnostics_)
    if (old.file == file && old.where.line == where.line && old.where.col == where.col &&
        old.message == message)
      return true;
  return false;
}

void Reporter::add(Diagnostic d) {
  if (d.severity == Diagnostic::Severity::Error) ++attempts_;
  // The same error from two sweep variants (or a loop body) is one error.
  for (const auto& old : diagnostics_)
    if (old.file == d.file && old.where.line == d.where.line && old.where.col == d.where.col &&
        old.message == d.message)
      return;
  if (capped_) return;
  if (d.severity == Diagnostic::Severity::Error) ++errors_;
  const std::string file = d.file;
  diagnostics_.push_back(std::move(d));
  if (errors_ == kMaxErrors) {
    // The front end stops at the limit, so no later error would bring the note.
    capped_ = true;
    Diagnostic stop;
    stop.severity = Diagnostic::Severity::Note;
    stop.file = file;
    stop.message = "stopping after " + std::to_string(kMaxErrors) +
                   " errors; later errors, if any, are not shown";
    diagnostics_.push_back(std::move(stop));
  }
}

}  // namespace crazysim::dsl
