// The observers of a run (docs/outputs.md): trip records, detector crossings and counts, the
// time-space record of a path, platoon statistics (the FCD output: run/fcd.hpp). The pipeline attaches
// those a run asks for; a caller may attach its own (run/observer.hpp).
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "run/demand.hpp"
#include "run/observer.hpp"
#include "run/scenario.hpp"

namespace psim {

// The record of every arrived vehicle, with its origin, destination and id, and whether it
// was equipped (run/classes.hpp), from the run's demand.
class TripObserver : public Observer {
 public:
  explicit TripObserver(const RunDemand& demand) : demand_(demand) {}
  void finish(const Engine& e, RunResult& r) override;

 private:
  const RunDemand& demand_;
};

// The counts of the run: vehicles inserted, arrived, waiting; detector crossings; vehicles per
// link and per class; the most vehicles in the network at once.
class CountObserver : public Observer {
 public:
  void after_step(const Engine& e) override;
  void finish(const Engine& e, RunResult& r) override;

 private:
  std::size_t peak_ = 0;
};

// Every vehicle on the scenario's time-space path, and the signal state at its stop lines,
// every path.every steps in [path.begin, path.end].
class TimeSpaceObserver : public Observer {
 public:
  explicit TimeSpaceObserver(const TimeSpacePath& path) : path_(path) {}
  void before_step(const Engine& e) override;
  void finish(const Engine&, RunResult& r) override;

 private:
  const TimeSpacePath& path_;
  std::vector<TrajectoryPoint> points_;
  std::vector<SignalSample> signals_;
};

// Platoon events, stop-line crossings inside platoons, and the platoons of each size every 1 s.
class PlatoonObserver : public Observer {
 public:
  explicit PlatoonObserver(const Engine& e);
  void after_step(const Engine& e) override;
  void finish(const Engine& e, RunResult& r) override;

 private:
  Step every_;
  std::vector<std::pair<double, std::vector<std::int32_t>>> sizes_;
};

}  // namespace psim
