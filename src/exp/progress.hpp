// Progress of a sweep on stderr: a bar with rate and ETA redrawn in place on a terminal,
// plain periodic lines otherwise (logs, CI).
#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace psim {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled);
  void tick();     // one run finished (thread-safe)
  void finish();   // final line

 private:
  void draw(bool final_line);
  std::string label_;
  std::size_t total_, done_ = 0;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mu_;
};

}  // namespace psim
