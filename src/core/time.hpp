// Simulation time: an integer step count plus the step length (docs/engine.md, "State").
// t = step * dt is always computed, never accumulated, so no rounding drift.
#pragma once
#include <cmath>
#include <cstdint>

namespace psim {

using Step = std::int64_t;

// The step length of the paper's experiments (paper eqs. 1-2 at dt = 0.05 s), and the
// default of every input that does not give one.
inline constexpr double kDefaultDt = 0.05;  // s

struct StepContext {
  double dt = kDefaultDt;  // s, step length
  Step step = 0;           // number of steps done so far
  double t() const { return static_cast<double>(step) * dt; }  // s
  // The whole number of steps nearest to `seconds`.
  Step steps(double seconds) const { return static_cast<Step>(std::llround(seconds / dt)); }
};

}  // namespace psim
