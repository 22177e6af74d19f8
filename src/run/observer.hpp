// What a run records is a set of observers attached to the one loop (run/pipeline.hpp), as
// SUMO's output devices: each sees the engine before the first step, before and after every
// step, and at the end, when it adds what it recorded to the run's result.
#pragma once
#include "io/results/run_result.hpp"
#include "sim/engine.hpp"

namespace psim {

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void start(const Engine&) {}
  virtual void before_step(const Engine&) {}
  virtual void after_step(const Engine&) {}
  virtual void finish(const Engine&, RunResult&) {}
};

}  // namespace psim
