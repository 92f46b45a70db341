// Fenced code blocks of a markdown file, and running the crazysim program the way a reader
// would: the helpers of the documentation tests (tests/docs/*_test.cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crazysim::docs {

struct Block {
  std::string tag;   // the info string after the opening fence: "scn", "console", ...
  std::string text;  // the lines between the fences, each ending in '\n'
  int line = 0;      // of the block's first line, in the markdown file (1-based)
};

// Every fenced block (a line starting with ```, after any indentation, opens and closes one;
// the opening fence's indentation is taken off the lines inside), in file order.
std::vector<Block> fenced_blocks(const std::string& markdown);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr, interleaved
};

// Runs `command` with bash in `dir`, with the crazysim program first on PATH (as `crazysim`)
// and `$?` set to `previous_exit` (so that a quoted `echo $?` prints the previous exit code).
CommandResult run_in(const std::string& dir, const std::string& command, int previous_exit = 0);

// A scratch directory for one test, emptied, with `tutorials`, `scenarios` and `docs` linked
// to the source tree's so that commands quoted from the repository's root run as quoted.
std::string scratch_dir(const std::string& name);

// Whether `actual` is the line `expected` as a reader sees it: equal text, numbers equal within
// 10 % + 0.01 (a quoted margin stays true through small changes of the physics, not through a
// change of verdict), and wall-clock figures ("simulated in 0.22 s", "54.0x real time") free.
bool line_matches(const std::string& expected, const std::string& actual);

// Every line of `expected` (skipping blank lines and "...") found in `actual`, in order; on
// failure returns the first expected line not found.
bool transcript_matches(const std::string& expected, const std::string& actual,
                        std::string* missing);

std::string source_dir();
std::vector<std::string> lab_dirs();  // tutorials/lab*/, sorted, relative to the source dir

// A lab whose graded file is flown by a cflib script ("# flown by cflib: SCRIPT" in a
// graded block, lab 10): its (scenario, script) pairs, relative to the lab; empty otherwise.
std::vector<std::pair<std::string, std::string>> cflib_flights(const std::string& lab);

// Why the stock cflib cannot run here ("" when it can): the vendored copy the build names
// (CRAZYSIM_VENDOR_DIR, outside the repository: a clone without it has none), Debian's
// python3, and the modules cflib imports. When it can, run_in's commands have it: PYTHON
// and PYTHONPATH are set for tutorials/fly_cflib.sh and tutorials/grade.sh.
std::string cflib_missing();

}  // namespace crazysim::docs
