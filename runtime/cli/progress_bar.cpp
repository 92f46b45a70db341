#include "runtime/cli/progress_bar.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace crazysim::cli {

ProgressBar::ProgressBar(std::FILE* out, int runs, double total_sim_s)
    : out_(out), runs_(runs), total_sim_s_(total_sim_s), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::advance(double sim_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  sim_s_ += sim_s;
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  draw_locked();
}

void ProgressBar::run_done() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  draw_locked();
}

void ProgressBar::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!drawn_) return;
  std::fputs("\r\033[2K", out_);
  std::fflush(out_);
  drawn_ = false;
}

void ProgressBar::draw_locked() {
  constexpr int kWidth = 30;
  double share = total_sim_s_ > 0 ? std::min(1.0, sim_s_ / total_sim_s_) : 0;
  int filled = static_cast<int>(share * kWidth + 0.5);
  auto now = std::chrono::steady_clock::now();
  double wall = std::chrono::duration<double>(now - start_).count();
  std::string bar(filled, '#');
  bar += std::string(kWidth - filled, '-');
  fmt::print(out_, "\r\033[2K[{}] {}/{} runs  {:.1f}/{:.1f} s simulated  {:.1f}x real time", bar,
             done_, runs_, sim_s_, total_sim_s_, wall > 0 ? sim_s_ / wall : 0.0);
  std::fflush(out_);
  drawn_ = true;
  last_draw_ = now;
}

}  // namespace crazysim::cli
