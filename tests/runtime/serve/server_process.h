// Runs `crazysim serve` (the CRAZYSIM_BINARY) as a child process for integration tests:
// writes the scenario to a temporary file, lets the server take free ports
// (`--base-port 0`), waits for its ready line (which names the port), and stops it with
// SIGINT as a user's Ctrl-C would.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace crazysim::testing {

class ServerProcess {
 public:
  // Starts the server on `drones` free ports; `ok()` says whether it said it is ready.
  ServerProcess(const std::string& scenario_text, int drones, std::vector<std::string> extra = {}) {
    dir_ = std::filesystem::temp_directory_path() /
           ("crazysim-serve-" + std::to_string(::getpid()) + "-" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(dir_);
    const std::string file = (dir_ / "served.scn").string();
    std::ofstream(file) << scenario_text;
    std::vector<std::string> args = {CRAZYSIM_BINARY, "serve", file, "--base-port", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    spawn(args);
    ok_ = wait_for_ready(drones, 120000);
  }
  ~ServerProcess() {
    stop();
    std::filesystem::remove_all(dir_);
  }

  bool ok() const { return ok_; }
  std::string uri(int k) const { return "udp://127.0.0.1:" + std::to_string(base_port + k); }
  const std::string& output() const { return output_; }
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      pid_ = -1;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return false;
    }
    return true;
  }

  // Ctrl-C, then everything it prints until it exits; returns its exit code.
  int interrupt(int timeout_ms = 30000) {
    if (pid_ > 0) ::kill(pid_, SIGINT);
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (running() && std::chrono::steady_clock::now() < end) read_some(50);
    read_some(0);
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      pid_ = -1;
      exit_code_ = -1;
    }
    return exit_code_;
  }
  // Waits for the server to end by itself.
  int wait(int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (running() && std::chrono::steady_clock::now() < end) read_some(50);
    read_some(0);
    return running() ? interrupt() : exit_code_;
  }

  int base_port = 0;

 private:
  void spawn(const std::vector<std::string>& args) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out_fd_ = fds[0];
    output_.clear();
  }

  void read_some(int timeout_ms) {
    if (out_fd_ < 0) return;
    pollfd p{out_fd_, POLLIN, 0};
    while (::poll(&p, 1, timeout_ms) > 0) {
      char buffer[4096];
      const ssize_t n = ::read(out_fd_, buffer, sizeof buffer);
      if (n <= 0) {
        ::close(out_fd_);
        out_fd_ = -1;
        return;
      }
      output_.append(buffer, static_cast<std::size_t>(n));
      timeout_ms = 0;
    }
  }

  // "crazysim serve: ready (base port P)", after the URIs: set up, flying, and P is known.
  bool wait_for_ready(int drones, int timeout_ms) {
    const std::string ready = "crazysim serve: ready (base port ";
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
      read_some(50);
      const auto at = output_.find(ready);
      if (at != std::string::npos && output_.find(')', at) != std::string::npos) {
        base_port = std::atoi(output_.c_str() + at + ready.size());
        return base_port > 0 && output_.find(uri(drones - 1)) != std::string::npos;
      }
      if (!running()) return false;
    }
    return false;
  }

  void stop() {
    if (pid_ > 0) interrupt(5000);
    if (out_fd_ >= 0) ::close(out_fd_);
    out_fd_ = -1;
  }

  std::filesystem::path dir_;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int exit_code_ = -1;
  bool ok_ = false;
  std::string output_;
};

}  // namespace crazysim::testing
