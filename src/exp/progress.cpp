#include "exp/progress.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <unistd.h>

namespace psim {

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && total > 0), tty_(::isatty(2) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::tick() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  // terminal: redraw 10 times a second; otherwise a line every 5 s
  if (since >= (tty_ ? 0.1 : 5.0)) {
    last_ = now;
    draw(false);
  }
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  draw(true);
}

void Progress::draw(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  std::string line;
  if (tty_) {
    constexpr int kWidth = 30;
    const int fill = static_cast<int>(kWidth * static_cast<double>(done_) / static_cast<double>(total_));
    line = fmt::format("\r{} [{}{}] {}/{} runs  {:.0f} runs/s  ETA {:.0f} s ", label_, std::string(fill, '='),
                       std::string(kWidth - fill, ' '), done_, total_, rate, eta);
    if (final_line) line += "\n";
  } else {
    line = fmt::format("{}: {}/{} runs, {:.0f} runs/s, {}\n", label_, done_, total_, rate,
                       final_line ? fmt::format("done in {:.1f} s", elapsed) : fmt::format("ETA {:.0f} s", eta));
  }
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace psim
