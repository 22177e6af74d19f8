// The one run pipeline (docs/engine.md, "One run pipeline"): any Scenario (a scenario file's,
// a SUMO configuration's, a discharge experiment's) is set up in the engine the same way (its
// routes, its initial vehicles, every vehicle of its demand with the class the run gives it)
// and stepped by one loop until every vehicle has arrived or its end, with observers attached
// (run/observers.hpp) that make the result.
#pragma once
#include <vector>

#include "io/results/run_result.hpp"
#include "run/classes.hpp"
#include "run/observer.hpp"
#include "run/scenario.hpp"

namespace psim {

struct RunOptions {
  EquipmentRequest equipment;  // --share, --equipped
  int platoons = -1;           // 1: platoon management on, 0: off, -1: the scenario's
  bool record_path = true;     // the time-space record, when the scenario has a path
  double end = -1.0;           // s; < 0: the scenario's end
};

// The class of every vehicle of the demand under the run's equipment (run/classes.hpp).
std::vector<ClassChoice> vehicle_classes(const Scenario& s, const EquipmentRequest& request);

// Runs s; `extra` observers see the run too (a caller's own records). Throws InvariantViolation
// (Gridlock) when the run breaks, InputError for options that do not fit the scenario.
RunResult run_scenario(const Scenario& s, const RunOptions& opt, const std::vector<Observer*>& extra = {});

// Every inserted vehicle has arrived or is in the network, and every due departure has been
// inserted or waits to enter; else InvariantViolation.
void check_conservation(const Engine& engine, std::size_t departures);

}  // namespace psim
