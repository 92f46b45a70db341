// One scenario file's text with its line table, so that diagnostics can quote lines.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace crazysim::dsl {

// The folder part of a path, with its trailing '/'; "" for a bare file name.
std::string directory_of(const std::string& path);

class SourceFile {
 public:
  SourceFile(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  // The text of 1-based line `line` without its end of line; "" when out of range.
  std::string_view line(int line) const;
  int line_count() const { return static_cast<int>(line_starts_.size()); }

 private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;  // byte offset of each line
};

}  // namespace crazysim::dsl
