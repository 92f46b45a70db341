// `crazysim lsp`: the language server for scenario files on stdin/stdout
// (runtime/lsp/server.h). Editors start it themselves (editors/README.md). Whatever else
// would print on stdout (nothing should) goes to stderr: stdout carries only the protocol.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <streambuf>

#include "runtime/cli/commands.h"
#include "runtime/lsp/server.h"

namespace crazysim::cli {

namespace {

// An unbuffered-enough output stream on a file descriptor (flushed after every frame).
class FdBuf : public std::streambuf {
 public:
  explicit FdBuf(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  ~FdBuf() override { sync(); }

 protected:
  int overflow(int c) override {
    if (sync() != 0) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    const char* p = pbase();
    while (p < pptr()) {
      ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n <= 0) return -1;
      p += n;
    }
    setp(buf_, buf_ + sizeof buf_);
    return 0;
  }

 private:
  int fd_;
  char buf_[1 << 14];
};

int run_lsp() {
  std::fflush(stdout);
  int protocol = ::dup(STDOUT_FILENO);
  if (protocol < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
    std::fprintf(stderr, "crazysim lsp: cannot set up stdout\n");
    return 3;
  }
  std::ios::sync_with_stdio(false);
  FdBuf buf(protocol);
  std::ostream out(&buf);
  int code = rt::lsp::serve(std::cin, out);
  out.flush();
  ::close(protocol);
  return code;
}

}  // namespace

void add_lsp_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "lsp", "Language server for .scn files on stdin/stdout (editors start it; editors/)");
  cmd->callback([&run] { run = [] { return run_lsp(); }; });
}

}  // namespace crazysim::cli
