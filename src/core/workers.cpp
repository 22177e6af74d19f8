#include "core/workers.hpp"

#include <algorithm>

namespace psim {

Workers::Workers(int threads) : errors_(static_cast<std::size_t>(std::max(1, threads))) {
  for (int k = 1; k < threads; ++k) helpers_.emplace_back([this, k] { helper(k); });
}

Workers::~Workers() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void Workers::call(int part) {
  try {
    (*job_)(part);
  } catch (...) {
    errors_[static_cast<std::size_t>(part)] = std::current_exception();
  }
}

void Workers::helper(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    // sleeps (a futex) until the generation moves on
    generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    call(part);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

void Workers::run(const std::function<void(int)>& f) {
  job_ = &f;
  std::fill(errors_.begin(), errors_.end(), nullptr);
  if (!helpers_.empty()) {
    pending_.store(static_cast<int>(helpers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
  }
  call(0);
  for (int left = pending_.load(std::memory_order_acquire); left != 0; left = pending_.load(std::memory_order_acquire))
    pending_.wait(left, std::memory_order_acquire);
  job_ = nullptr;
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace psim
