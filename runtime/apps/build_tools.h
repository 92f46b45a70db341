// What the app build and the firmware build (runtime/fwbuild) share: reading a file, a
// stable content hash for cache keys, running a compiler through the shell, and picking the
// compiler's located errors out of its output.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace crazysim::rt::apps {

// The whole file ("" when it cannot be read).
std::string read_file(const std::filesystem::path& p);

// FNV-1a over strings, each followed by a separator, so ("ab", "c") != ("a", "bc").
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const std::string& s);
  std::string hex() const;  // 16 hex digits
};

// `s` quoted for the shell.
std::string shell_quote(const std::string& s);

// Runs `cmd` through the shell, output and errors together into `output`; its exit code,
// -1 when it could not run or did not exit.
int run_command(const std::string& cmd, std::string* output);

// The compiler's "file:line[:col]: [fatal ]error: text" lines.
std::vector<std::string> compiler_errors(const std::string& log);

}  // namespace crazysim::rt::apps
