// The parts of a network run that every input format shares (TOML scenarios and SUMO
// files): stepping until the demand is done, the conservation check, the counts and the
// per-trip records of the result.
#pragma once
#include <functional>

#include "exp/network_scenario.hpp"
#include "sim/engine.hpp"

namespace psim {

// Steps `world` until every scheduled vehicle has arrived or `last` steps are done; calls
// `before` before and `after` after each step (either may be empty). Ends with the
// no-collision check on the final state; returns the wall time in s.
double run_world(Engine& world, Step last, const std::function<void()>& before, const std::function<void()>& after);

// Every inserted vehicle has arrived or is in the network, and every due departure has been
// inserted or waits to enter; else InvariantViolation.
void check_conservation(const Engine& world, std::size_t departures);

// inserted, arrived, in_network, waiting, not_yet_due, counters, steps, sim_time, crossings,
// node and detector ids, link counts.
void collect_counts(const Engine& world, std::size_t demand, NetworkRunResult& res);

// The record of arrived vehicle i, except what only the caller knows (trip, origin,
// destination, route id, equipped).
TripRecord trip_record(const Engine& world, VehicleId i);

}  // namespace psim
