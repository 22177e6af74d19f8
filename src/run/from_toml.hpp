// A scenario file's run (docs/scenarios.md): the network built from it with its detectors,
// the demand drawn as trips (Poisson departures per demand row from the row's own random
// stream, routed by shortest path, the class draws of every trip from its own stream, so that
// every share has the same trips), the report groups and the time-space path.
#pragma once
#include "io/scenario_file.hpp"
#include "run/scenario.hpp"

namespace psim {

struct TomlOptions {
  double demand_scale = 1.0;  // every demand row's flow times this
};

// Throws InputError for a bad scenario (file:line).
Scenario toml_scenario(const ScenarioSpec& spec, ClassTable classes, const TomlOptions& opt = {});

}  // namespace psim
