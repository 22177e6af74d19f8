// A fixed team of threads for the parallel parts of a step (docs/engine.md, "Threads"): the
// caller and size() - 1 helpers, started once. run(f) calls f(k) for every part k in
// [0, size()) at once and returns when all have returned. Which thread runs a part does not
// matter to the results: callers give each part its own output and merge the parts in order.
// A step runs its parallel phases a fraction of a millisecond apart, and waking a sleeping
// thread takes about as long in a virtual machine: so a helper first spins for its next part
// (and the caller for the helpers) for up to kSpin before it sleeps; unless the team has more
// threads than the machine has cores, where a spinning thread would keep the others waiting.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace psim {

class Workers {
 public:
  // threads >= 1 (1: run() calls f(0) on the caller, nothing is started).
  explicit Workers(int threads);
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  int size() const { return static_cast<int>(helpers_.size()) + 1; }
  // f(k) for k in [0, size()), part 0 on the calling thread. If parts throw, the exception of
  // the lowest such part is rethrown here (the one a serial loop over the parts would meet).
  void run(const std::function<void(int)>& f);

 private:
  void helper(int part);
  void call(int part);

  static constexpr std::chrono::microseconds kSpin{2000};
  std::chrono::microseconds spin_{0};  // kSpin, or 0 where the team outnumbers the cores

  std::vector<std::thread> helpers_;
  std::vector<std::exception_ptr> errors_;  // per part, of the current run
  // A run is published by a new generation_ (written under mutex_, so that a helper about to
  // sleep sees it or is woken), and ends when pending_ reaches 0 (the last helper then takes
  // mutex_ before it wakes the caller). job_ and errors_ are read and written between the two.
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // a new value starts a run (or the stop)
  std::atomic<int> pending_{0};               // helpers still in the current run
  std::atomic<bool> stop_{false};
};

// The default number of threads of a run: the machine's.
int default_threads();

}  // namespace psim
