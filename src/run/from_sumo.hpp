// A SUMO configuration's run (docs/sumo.md): the files as read (io/sumo/scenario_reader.hpp)
// made a Scenario. Each vType in use is a vehicle class (SUMO's Krauss and IDM, or a platoonsim
// class or model a <param> names), beside the platoonsim classes; each vehicle is one trip,
// with its vType drawn from its distribution, its speed factor, its route (a trip's by shortest
// path), its departure lane and speed, its stops, and its equipment draws (cars only); the
// engine is configured as SUMO runs (teleports, collisions counted, strategic lane changes).
#pragma once
#include "io/sumo/scenario_reader.hpp"
#include "run/scenario.hpp"

namespace psim {

// The platoonsim classes beside the vTypes (docs/classes.md): what equipment and a vType's
// platoonsim.class name.
struct SumoClasses {
  std::vector<VehicleClassSpec> platoonsim = default_class_specs();
  std::string preset = "paper-table";
};

// Throws InputError (file:line) for a vehicle that cannot run. Trips are routed on `threads`
// threads (the same routes for any number).
Scenario sumo_scenario(SumoScenario raw, const SumoClasses& classes = {}, int threads = 1);

}  // namespace psim
