#include "core/workers.hpp"

#include <algorithm>

namespace psim {

Workers::Workers(int threads) : errors_(static_cast<std::size_t>(std::max(1, threads))) {
  for (int k = 1; k < threads; ++k) helpers_.emplace_back([this, k] { helper(k); });
}

Workers::~Workers() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    ++generation_;
  }
  start_.notify_all();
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
  std::unique_lock lock(mutex_);
  for (;;) {
    start_.wait(lock, [&] { return generation_ != seen; });
    seen = generation_;
    if (stop_) return;
    lock.unlock();
    call(part);
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

void Workers::run(const std::function<void(int)>& f) {
  {
    const std::lock_guard lock(mutex_);
    job_ = &f;
    std::fill(errors_.begin(), errors_.end(), nullptr);
    pending_ = static_cast<int>(helpers_.size());
    ++generation_;
  }
  if (!helpers_.empty()) start_.notify_all();
  call(0);
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    job_ = nullptr;
  }
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace psim
