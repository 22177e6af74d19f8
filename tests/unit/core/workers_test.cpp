// core: the team of threads of the parallel phases (core/workers.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/workers.hpp"

namespace psim {
namespace {

// Every part runs once in every run, each on its own thread, and a run returns only when all
// its parts have: over many runs back to back (the helpers spin between them) and over runs
// far apart (they sleep between them and must be woken).
TEST(Workers, EveryPartRunsOnceInEveryRun) {
  for (const int threads : {2, 3, 7}) {
    Workers team(threads);
    ASSERT_EQ(team.size(), threads);
    std::vector<std::atomic<int>> calls(static_cast<std::size_t>(threads));
    auto count = [&](int runs, std::chrono::milliseconds pause) {
      for (int r = 0; r < runs; ++r) {
        std::vector<std::thread::id> who(static_cast<std::size_t>(threads));
        team.run([&](int p) {
          calls[static_cast<std::size_t>(p)].fetch_add(1);
          who[static_cast<std::size_t>(p)] = std::this_thread::get_id();
        });
        for (int p = 0; p < threads; ++p) ASSERT_EQ(calls[static_cast<std::size_t>(p)].load(), r + 1) << p;
        EXPECT_EQ(who[0], std::this_thread::get_id());  // part 0 on the caller
        EXPECT_EQ(std::set<std::thread::id>(who.begin(), who.end()).size(), static_cast<std::size_t>(threads));
        if (pause.count() > 0) std::this_thread::sleep_for(pause);
      }
      for (auto& c : calls) c.store(0);
    };
    count(2000, std::chrono::milliseconds(0));
    count(4, std::chrono::milliseconds(10));  // longer than the helpers spin
  }
}

// The exception of the lowest part that threw is rethrown, after all parts have returned; the
// team runs on after it.
TEST(Workers, RethrowsTheLowestPartsExceptionAndRunsOn) {
  Workers team(3);
  std::atomic<int> returned{0};
  try {
    team.run([&](int p) {
      returned.fetch_add(1);
      if (p >= 1) throw std::runtime_error("part " + std::to_string(p));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "part 1");
  }
  EXPECT_EQ(returned.load(), 3);
  int sum = 0;
  std::vector<int> got(3, 0);
  team.run([&](int p) { got[static_cast<std::size_t>(p)] = p + 1; });
  for (int v : got) sum += v;
  EXPECT_EQ(sum, 6);
}

TEST(Workers, OneThreadRunsOnTheCaller) {
  Workers team(1);
  EXPECT_EQ(team.size(), 1);
  std::thread::id who;
  int calls = 0;
  team.run([&](int p) {
    EXPECT_EQ(p, 0);
    ++calls;
    who = std::this_thread::get_id();
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(who, std::this_thread::get_id());
}

}  // namespace
}  // namespace psim
