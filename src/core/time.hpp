// Simulation time: an integer step count plus the step length (CONVENTIONS "time").
// t = step * dt is always computed, never accumulated, so no rounding drift.
#pragma once
#include <cstdint>

namespace psim {

using Step = std::int64_t;

struct StepContext {
  double dt = 0.05;  // s, step length
  Step step = 0;     // number of steps done so far
  double t() const { return static_cast<double>(step) * dt; }  // s
};

}  // namespace psim
