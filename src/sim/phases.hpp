// The phases of one step (sim/step.cpp runs them in order; docs/engine.md explains why that
// order). Each is a function of the immutable model and the step context, and takes by
// reference exactly the parts of the data it writes, the rest as const: a signature says
// what a phase touches.
#pragma once
#include <vector>

#include "core/workers.hpp"
#include "sim/data.hpp"
#include "sim/model.hpp"

namespace psim {

// 0. renumbering (renumber.cpp), every so many steps when the run asks for it: the vehicles'
// slots in lane order, and every slot kept anywhere mapped to the new one; the columns on the
// workers.
void renumber_vehicles(SimData& d, Workers& workers);
// 1. insert (insert.cpp): vehicles whose departure step has come, if their entry point is free;
// when the first departures at their entry points are at least `dry_from`, the tries that fail
// are found first on the parts of the lanes (`parts`: the cut of the step before).
void insert_departures(const SimModel& m, const StepContext& ctx, InsertionQueue& queue, VehicleTable& veh,
                       LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& stopping, Counters& counters,
                       const LaneParts& parts, std::size_t dry_from, Workers& workers);
// 1b. teleporting vehicles (teleport.cpp) that find room ahead on their route re-enter, or arrive.
void continue_teleports(const SimModel& m, const StepContext& ctx, TeleportData& teleports, VehicleTable& veh,
                        LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& arrivals);
// 2. signals (signals.cpp): every program's state at t; actuated programs switch by gap
// control on their detectors. start_signals sets the state at step 0.
void start_signals(const SimModel& m, const StepContext& ctx, SignalState& signals);
// The time whose phase a fixed-time program shows in the step that starts at t: t, or, with
// signals_switch_early (SUMO), the end of the step after it less a microsecond. SUMO applies a
// switch in the step whose time is the last at or before it, and that step's motion is the one
// its outputs record at that time, which is our step before it (docs/sumo.md, "Fixed-time
// signals").
inline double fixed_time_shown(const SimConfig& cfg, double t) {
  constexpr double kBeforeEnd = 1e-6;  // s
  return cfg.signals_switch_early ? t + 2.0 * cfg.dt - kBeforeEnd : t;
}
void update_signals(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const VehicleTable& veh,
                    const DetectorLog& detectors, SignalState& signals);
// A command between steps (SUMO's setPhase and setPhaseDuration): signal s shows `phase` from
// now for `duration` s, then runs its phases in order from there (a fixed-time program by
// their durations, no longer by its cycle from the offset). Throws InputError.
void switch_signal(const SimModel& m, const StepContext& ctx, SignalState& signals, SignalId s, int phase,
                   double duration);
// 2b. approaches (approaches.cpp): the nearest vehicle on its way to each empty junction lane
// that merges, for the merge rule (Road::merge_leader); the search on the workers.
void register_approaches(const SimModel& m, const StepContext& ctx, const SignalState& signals,
                         const VehicleTable& veh, LaneState& lanes, Scratch& scratch, Workers& workers);
// 3. lane changes (lane_change.cpp): mandatory and MOBIL, one at a time in lane order.
void change_lanes(const SimModel& m, const StepContext& ctx, const SignalState& signals, const PlatoonData& platoons,
                  VehicleTable& veh, LaneState& lanes, Counters& counters, Scratch& scratch);
// 3b. platoons (platoons.cpp): members that left the network split off; leaders broadcast.
void manage_platoons(const SimModel& m, const StepContext& ctx, VehicleTable& veh, PlatoonData& platoons);
// 4. leaders (leaders.cpp): the nearest thing ahead of every vehicle, its platoon state, the
// model it uses now and its situation, into that model's batch; checks "no collision".
// On the workers (sim/lane_parts.hpp) without platoon management.
void find_leaders(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const SignalState& signals,
                  VehicleTable& veh, PlatoonData& platoons, Counters& counters, Scratch& scratch, Workers& workers);
// 5. accelerate (leaders.cpp): the leaders phase's parts merged, each model's kernel over its
// batch, into veh.a; checks finiteness. On the workers when the leaders phase was.
void accelerate(const SimModel& m, const StepContext& ctx, Scratch& scratch, VehicleTable& veh, Workers& workers);
// 5b. commands (commands.cpp): a vehicle under a speed command gets the acceleration that
// drives it there (within its limits and the safe bound) instead of its model's.
void apply_speed_commands(const SimModel& m, const StepContext& ctx, VehicleTable& veh,
                          std::vector<VehicleId>& commanded);
// 5c. (lane_change.cpp) a vehicle that falls behind the one blocking its mandatory change gets
// that much less acceleration, no lower than its comfortable deceleration (or its model's).
void slow_down_for_lane_changes(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh);
// 6. integrate (integrate.cpp): every vehicle moves by the one integrator; its odometer, its
// trip statistics (time loss, waiting, stops) and the gridlock watch (or teleports due), on
// the workers. `in_network` bounds the vehicles on the lanes from above.
void integrate(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh,
               std::size_t in_network, Counters& counters, TeleportData& teleports, Scratch& scratch, Workers& workers);
// 7. detect (detectors.cpp): the fronts that crossed a detector on their lane this step.
void detect(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const VehicleTable& veh,
            DetectorLog& detectors);
// 8. lane ends (lane_ends.cpp): vehicles past a lane end move on along the connection their
// route takes (detectors and platoon crossings on the way), or leave the network; on the
// threads by this step's parts of the lanes.
void cross_lane_ends(const SimModel& m, const StepContext& ctx, VehicleTable& veh, LaneState& lanes,
                     PlatoonData& platoons, DetectorLog& detectors, std::vector<VehicleId>& arrivals,
                     Counters& counters, Scratch& scratch, Workers& workers);
// 9. stops (stops.cpp): the dwell at scheduled stops.
void update_stops(const SimModel& m, const StepContext& ctx, VehicleTable& veh, std::vector<VehicleId>& stopping);
// 10. teleports (teleport.cpp): the vehicles due leave their lanes (and their platoons).
void start_teleports(const SimModel& m, const StepContext& ctx, TeleportData& teleports, VehicleTable& veh,
                     LaneState& lanes, PlatoonData& platoons, Counters& counters);

// Shared by phases.
// Vehicle i, if cooperative and platoons are on, becomes the standalone leader of a new
// platoon of one (insert.cpp; on insertion, and on re-entry after a teleport).
void lead_own_platoon(const SimModel& m, const StepContext& ctx, VehicleTable& veh, PlatoonData& platoons,
                      VehicleId i);
// Puts a vehicle of class c on `lane` at x with speed v now (insert.cpp; no checks), as the
// leader of a platoon of one when it is cooperative and platoons are on.
VehicleId place_vehicle(const SimModel& m, const StepContext& ctx, VehicleTable& veh, LaneState& lanes,
                        PlatoonData& platoons, ClassId c, LaneId lane, double x, double v, RouteId route);
// The speed at which a vehicle of class cls may enter `lane` with its front at x, or < 0 when
// the vehicles ahead or behind (on the lane or on a way into it) leave no room (insert.cpp).
double entry_speed(const SimModel& m, const VehicleTable& veh, const LaneState& lanes, ClassId cls, LaneId lane,
                   double x, double want, bool adapt, bool inside);
// Inserts i into its lane's order at its place (front first).
void insert_sorted(LaneState& lanes, const VehicleTable& veh, LaneId lane, VehicleId i);
// The detector crossings of i's front moving over [from, to) on `lane` in this step, from
// speed v0 at acceleration a to v1 (detectors.cpp).
void record_crossings(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, VehicleId i, LaneId lane,
                      double from, double to, double v0, double a, double v1, DetectorLog& detectors);
// The leader table for the current state, with the no-collision check (leaders.cpp); the
// check on a run's final state.
void store_leaders(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const SignalState& signals,
                   VehicleTable& veh, Counters& counters);

}  // namespace psim
