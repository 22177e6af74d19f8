// What the machine charges, apart from the simulation (docs/performance.md, "What the machine
// charges"): the first touch of fresh memory, and a cache line handed from one core to another.
// They bound what a smaller peak memory and a second thread can gain.
//
// FirstTouch/MiB maps that much fresh memory (2 MiB pages where the kernel gives them), writes
// one byte per 4 KiB page and unmaps it: the page faults and the zeroing a run pays for its peak
// memory. Run it alone, once after a pause and once straight after (the two can differ by 5x on
// a virtual machine whose host takes back free memory):
//   build/platoonsim_bench --benchmark_filter=FirstTouch
// CacheLineHandoff: two threads on CPUs 0 and 1 take turns writing one cache line; ns_one_way
// is the time for one write to reach the other core, what each line costs that one thread
// writes and the other then reads.
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>

namespace {

void first_touch(benchmark::State& state) {
  const auto bytes = static_cast<std::size_t>(state.range(0)) << 20;
  for (auto _ : state) {
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) {
      state.SkipWithError("mmap failed");
      return;
    }
    madvise(p, bytes, MADV_HUGEPAGE);
    auto* bytes_at = static_cast<volatile char*>(p);
    for (std::size_t i = 0; i < bytes; i += 4096) bytes_at[i] = 1;
    munmap(p, bytes);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(bytes));
}
BENCHMARK(first_touch)->Name("FirstTouch")->Arg(170)->Iterations(1)->Unit(benchmark::kMillisecond);

bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

void cache_line_handoff(benchmark::State& state) {
  if (std::thread::hardware_concurrency() < 2) {
    state.SkipWithError("needs two CPUs");
    return;
  }
  constexpr std::int64_t kRounds = 100000;  // round trips per iteration
  alignas(64) std::atomic<std::int64_t> line{0};
  std::atomic<bool> stop{false};
  // the other core answers each odd value with the next even one
  std::thread other([&] {
    pin_to(1);
    for (std::int64_t expect = 1;; expect += 2) {
      while (line.load(std::memory_order_acquire) != expect)
        if (stop.load(std::memory_order_relaxed)) return;
      line.store(expect + 1, std::memory_order_release);
    }
  });
  const bool pinned = pin_to(0);
  std::int64_t v = 0;
  for (auto _ : state) {
    for (std::int64_t k = 0; k < kRounds; ++k, v += 2) {
      line.store(v + 1, std::memory_order_release);
      while (line.load(std::memory_order_acquire) != v + 2) {
      }
    }
  }
  stop.store(true, std::memory_order_relaxed);
  other.join();
  if (!pinned) state.SkipWithError("could not pin to CPU 0");
  state.counters["ns_one_way"] = benchmark::Counter(static_cast<double>(state.iterations() * kRounds * 2),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(cache_line_handoff)->Name("CacheLineHandoff")->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
