// The one run pipeline (docs/engine.md, "One run pipeline"): any Scenario (a scenario file's,
// a SUMO configuration's, a discharge experiment's) is set up in the engine the same way (its
// routes, its initial vehicles, every vehicle of its demand with the class the run gives it)
// and stepped by one loop until every vehicle has arrived or its end, with observers attached
// (run/observers.hpp) that make the result.
#pragma once
#include <chrono>
#include <memory>
#include <vector>

#include "io/results/run_result.hpp"
#include "run/classes.hpp"
#include "run/demand.hpp"
#include "run/observer.hpp"
#include "run/scenario.hpp"
#include "sim/engine.hpp"

namespace psim {

struct RunOptions {
  EquipmentRequest equipment;  // --share, --equipped
  int platoons = -1;           // 1: platoon management on, 0: off, -1: the scenario's
  bool record_path = true;     // the time-space record, when the scenario has a path
  double end = -1.0;           // s; < 0: the scenario's end
  // A run that breaks (gridlock, an invariant) returns what it recorded up to then, its status
  // saying why (RunResult::status), instead of throwing.
  bool keep_partial = false;
  int threads = 1;  // of the engine's step (results are the same for any number)
  int part_vehicles = 2000;  // the fewest vehicles of a thread's part of the lanes (tests lower it)
  // s of simulated time between two renumberings of the vehicles' slots in lane order (0: none;
  // docs/engine.md, "Vehicles in lane order"). The results are the same; a caller that holds
  // slots between steps (the Python API) leaves it at 0.
  double renumber_every = 0.0;
  std::size_t renumber_from = Engine::kRenumberFrom;  // vehicles in the network for a renumbering (tests lower it)
  bool phase_times = false;  // the step's wall time per phase (RunResult::phase_s; --phase-times)
};

// The class of every vehicle of the demand under the run's equipment (run/classes.hpp).
std::vector<ClassChoice> vehicle_classes(const Scenario& s, const EquipmentRequest& request);

// One run of a scenario, stepped by its caller (run_scenario's loop, or a Python script): the
// engine set up with the scenario's routes, initial vehicles and demand, the observers that make
// the result, and the end. `s` and the `extra` observers must outlive the session.
class RunSession {
 public:
  // Throws InputError for options that do not fit the scenario.
  RunSession(const Scenario& s, const RunOptions& opt, const std::vector<Observer*>& extra = {});
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  // Whether the run is over: its last step is done, or (scenarios that stop when done) every
  // vehicle has arrived and none waits or is due later.
  bool done() const;
  // One step with its observers. Throws InvariantViolation (Gridlock) when the run breaks.
  void step();
  // The final checks and the observers' records; once, after the last step.
  RunResult finish();
  // The observers' records so far, for a run stopped by `status` ("gridlock", "invariant")
  // with the engine's `message`; no final checks.
  RunResult stopped(const std::string& status, const std::string& message);

  // A vehicle added now (from Python or TraCI): it is scheduled as a demand vehicle of class
  // `cls` and gets the next trip index, which it returns. Throws InputError.
  std::int32_t add_vehicle(ScenarioVehicle v, ClassId cls);
  const RunDemand& demand() const { return demand_; }

  Engine& engine() { return engine_; }
  const Engine& engine() const { return engine_; }
  const Scenario& scenario() const { return s_; }
  Step last_step() const { return last_; }

 private:
  const Scenario& s_;
  RunOptions opt_;
  Engine engine_;
  RunDemand demand_;
  std::vector<std::unique_ptr<Observer>> own_;
  std::vector<Observer*> observers_;
  Step last_ = 0;
  RunResult collect();
  std::chrono::steady_clock::time_point start_;
};

// Runs s to its end; `extra` observers see the run too (a caller's own records). Throws
// InvariantViolation (Gridlock) when the run breaks (unless opt.keep_partial), InputError for
// options that do not fit the scenario.
RunResult run_scenario(const Scenario& s, const RunOptions& opt, const std::vector<Observer*>& extra = {});

// Every inserted vehicle has arrived or is in the network, and every due departure has been
// inserted or waits to enter; else InvariantViolation.
void check_conservation(const Engine& engine, std::size_t departures);

}  // namespace psim
