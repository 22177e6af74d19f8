// One simulation step: the only place the update order lives (docs/engine.md, "One step").
//   0. renumber     every renumber_every steps (set_renumbering; off by default): the vehicles'
//                   slots in lane order (their keys stay)
//   1. insert       vehicles whose departure step has come, if their entry point is free;
//                   teleporting vehicles (SUMO runs) that find room ahead on their route
//   2. signals      every signal program's state at t (actuated ones by gap control)
//   2b approaches  the nearest vehicle on its way to each empty junction lane that merges
//                   (the lanes with vehicles are listed, and the lanes cut into parts for the
//                   threads first, sim/lane_parts.hpp; the list is made again after lane changes)
//   3. lane change  each vehicle every lc_every steps (staggered): mandatory or MOBIL, applied
//                   one at a time in lane order so that no two vehicles take the same gap;
//                   platoon members that left the network split off, leaders broadcast
//   4. leaders      nearest vehicle, obstacle or holding stop line ahead, from the state at t;
//                   the platoon state machine; the model each vehicle uses now, its situation
//   5. accelerate   every kernel from the state at t into `a` (synchronous update: nothing moves
//                   before every vehicle has its acceleration); each model's kernel runs over
//                   its vehicles in one vectorized loop (accel_batch.cpp)
//   5b commands    a vehicle under a speed command (set between steps) is driven to it
//   5c lane change  a vehicle falling behind the one that blocks its mandatory change slows
//   6. integrate    all vehicles move at once (the one integrator); in the same pass their
//                   trip statistics and the gridlock watch (or teleports due)
//   7. detect       detector crossings on the vehicles' lanes
//   8. lane ends    moves across connections at lane ends, detectors on the lanes entered; exits
//   9. stops        the dwell of vehicles at their scheduled stops
//  10. teleports    vehicles due leave their lanes
//  11. ++step       t = step * dt is computed, never accumulated
// With the phase clock on (Engine::time_phases), each phase's wall time is summed.
// Invariants are checked on the way: a negative gap (phase 4, and after the last step), a NaN
// or infinite acceleration (phase 5), a negative speed or non-finite position (phase 6).
#include "sim/engine.hpp"
#include "sim/lane_parts.hpp"
#include "sim/phases.hpp"

namespace psim {

void Engine::step() {
  const SimModel& m = model_;
  SimData& d = data_;
  const StepContext& ctx = d.ctx;
  PhaseClock& clock = phase_clock_;
  clock.start();
  if (renumber_every_ > 0 && ctx.step > 0 && ctx.step % renumber_every_ == 0 && in_network() >= renumber_from_)
    renumber_vehicles(d, *workers_);
  clock.lap(PhaseClock::kRenumber);
  insert_departures(m, ctx, d.queue, d.veh, d.lanes, d.platoons, d.stopping, d.counters, d.scratch.lane_parts,
                    dry_tries_from(), *workers_);
  if (!d.teleports.under_way.empty()) continue_teleports(m, ctx, d.teleports, d.veh, d.lanes, d.platoons, d.arrivals);
  clock.lap(PhaseClock::kInsert);
  update_signals(m, ctx, d.lanes, d.veh, d.detectors, d.signals);
  clock.lap(PhaseClock::kSignals);
  list_occupied(d.lanes);
  cut_lanes();
  register_approaches(m, ctx, d.signals, d.veh, d.lanes, d.scratch, *workers_);
  clock.lap(PhaseClock::kApproaches);
  const std::int64_t changes = d.counters.lane_changes;
  change_lanes(m, ctx, d.signals, d.platoons, d.veh, d.lanes, d.counters, d.scratch);
  if (d.counters.lane_changes != changes) list_occupied(d.lanes);
  if (m.cfg.platoons.enabled) manage_platoons(m, ctx, d.veh, d.platoons);
  clock.lap(PhaseClock::kLaneChange);
  find_leaders(m, ctx, d.lanes, d.signals, d.veh, d.platoons, d.counters, d.scratch, *workers_);
  clock.lap(PhaseClock::kLeaders);
  accelerate(m, ctx, d.scratch, d.veh, *workers_);
  if (!d.commanded.empty()) apply_speed_commands(m, ctx, d.veh, d.commanded);
  if (!d.lanes.slow_downs.empty()) slow_down_for_lane_changes(m, ctx, d.lanes, d.veh);
  clock.lap(PhaseClock::kAccelerate);
  integrate(m, ctx, d.lanes, d.veh, in_network(), d.counters, d.teleports, d.scratch, *workers_);
  clock.lap(PhaseClock::kIntegrate);
  detect(m, ctx, d.lanes, d.veh, d.detectors);
  clock.lap(PhaseClock::kDetect);
  cross_lane_ends(m, ctx, d.veh, d.lanes, d.platoons, d.detectors, d.arrivals, d.counters, d.scratch, *workers_);
  clock.lap(PhaseClock::kLaneEnds);
  if (!d.stopping.empty()) update_stops(m, ctx, d.veh, d.stopping);
  if (!d.teleports.due.empty()) start_teleports(m, ctx, d.teleports, d.veh, d.lanes, d.platoons, d.counters);
  clock.lap(PhaseClock::kStops);
  ++d.ctx.step;
}

}  // namespace psim
