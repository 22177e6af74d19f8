// Wall time per phase of the step (docs/engine.md, "One step"), summed over the steps: laps of
// a steady clock between the phases, taken only when switched on (`run --phase-times`). It
// tells where a run's time goes; the results do not depend on it.
#pragma once
#include <array>
#include <chrono>
#include <cstddef>

namespace psim {

class PhaseClock {
 public:
  // The phases as the step runs them; each lap holds the sub-phases listed in step.cpp under it.
  enum Phase : std::size_t {
    kRenumber,
    kInsert,  // with teleported vehicles re-entering
    kSignals,
    kApproaches,  // with the lanes cut into parts for the threads
    kLaneChange,  // with platoon management
    kLeaders,
    kAccelerate,  // with speed commands and the slowing for blocked lane changes
    kIntegrate,
    kDetect,
    kLaneEnds,
    kStops,  // with teleports starting
    kCount
  };
  static constexpr std::array<const char*, kCount> kNames = {"renumber",    "insert",    "signals",    "approaches",
                                                             "lane_change", "leaders",   "accelerate", "integrate",
                                                             "detect",      "lane_ends", "stops"};

  void enable() { on_ = true; }
  bool on() const { return on_; }
  void start() {
    if (on_) last_ = Clock::now();
  }
  // The time since the last lap (or start) goes to phase p.
  void lap(Phase p) {
    if (!on_) return;
    const Clock::time_point t = Clock::now();
    seconds_[p] += std::chrono::duration<double>(t - last_).count();
    last_ = t;
  }
  const std::array<double, kCount>& seconds() const { return seconds_; }

 private:
  using Clock = std::chrono::steady_clock;
  bool on_ = false;
  Clock::time_point last_{};
  std::array<double, kCount> seconds_{};
};

}  // namespace psim
