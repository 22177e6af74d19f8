#include "core/workers.hpp"

#include <algorithm>

namespace psim {

Workers::Workers(int threads) : errors_(static_cast<std::size_t>(std::max(1, threads))) {
  if (threads <= default_threads()) spin_ = kSpin;
  for (int k = 1; k < threads; ++k) helpers_.emplace_back([this, k] { helper(k); });
}

Workers::~Workers() {
  {
    const std::lock_guard lock(mutex_);
    stop_.store(true);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

namespace {

// Spins until done() or for `limit`; whether done() came true.
template <class F>
bool spin_until(F&& done, std::chrono::microseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  for (int k = 0;; ++k) {
    if (done()) return true;
    if ((k & 63) == 63 && std::chrono::steady_clock::now() >= end) return false;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
}

}  // namespace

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
    auto started = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    if (!spin_until(started, spin_)) {
      std::unique_lock lock(mutex_);
      start_.wait(lock, started);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load()) return;
    call(part);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      const std::lock_guard lock(mutex_);
      done_.notify_one();
    }
  }
}

void Workers::run(const std::function<void(int)>& f) {
  job_ = &f;
  std::fill(errors_.begin(), errors_.end(), nullptr);
  if (!helpers_.empty()) {
    pending_.store(static_cast<int>(helpers_.size()), std::memory_order_relaxed);
    {
      const std::lock_guard lock(mutex_);
      generation_.fetch_add(1, std::memory_order_release);
    }
    start_.notify_all();
  }
  call(0);
  auto finished = [&] { return pending_.load(std::memory_order_acquire) == 0; };
  if (!spin_until(finished, spin_)) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, finished);
  }
  job_ = nullptr;
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace psim
