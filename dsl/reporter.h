// The one path every error of the front end takes: located, de-duplicated, capped.
#pragma once

#include <string>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/source_file.h"

namespace crazysim::dsl {

class Reporter {
 public:
  static constexpr int kMaxErrors = 50;

  // Reports an error at `where` in `file`; `help` may be empty.
  void error(const SourceFile& file, SourceRange where, const std::string& message,
             const std::string& help = "");
  // A warning at `where`: printed like an error, but the scenario still runs; it does not
  // count among the errors nor the attempts.
  void warning(const SourceFile& file, SourceRange where, const std::string& message,
               const std::string& help = "");
  // Reports a problem of the whole file (no location).
  void file_error(const std::string& file, const std::string& message,
                  const std::string& help = "");

  // True when an error with this message was already reported at this place.
  bool has(const std::string& file, SourceRange where, const std::string& message) const;

  int error_count() const { return errors_; }
  // Every error asked for, repeats included: it grows whenever something went wrong.
  long attempts() const { return attempts_; }
  bool has_errors() const { return errors_ > 0; }
  bool full() const { return errors_ >= kMaxErrors; }
  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

 private:
  void add(Diagnostic d);

  std::vector<Diagnostic> diagnostics_;
  int errors_ = 0;
  bool capped_ = false;
  long attempts_ = 0;
};

}  // namespace crazysim::dsl
