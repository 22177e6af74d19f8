// A SUMO configuration's run (docs/sumo.md): the files as read (io/sumo/scenario_reader.hpp)
// made a Scenario. Each vType is a vehicle class (SUMO's Krauss and IDM); each vehicle is one
// trip, with its vType drawn from its distribution, its speed factor, its route (a trip's by
// shortest path), its departure lane and speed, and its stops; the engine is configured as
// SUMO runs (teleports, collisions counted, the junction keep-clear rule, strategic lane changes).
#pragma once
#include "io/sumo/scenario_reader.hpp"
#include "run/scenario.hpp"

namespace psim {

// Throws InputError (file:line) for a vehicle that cannot run.
Scenario sumo_scenario(SumoScenario raw);

}  // namespace psim
