// What the engine writes (MuJoCo's data, docs/engine.md): the vehicle table and the state
// of lanes, signals, detectors, the insertion queue, platoons and teleports, and the counters.
// Each phase (sim/phases.hpp) takes the parts it writes by reference and the rest as const.
#pragma once
#include <cstdint>
#include <exception>
#include <limits>
#include <utility>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"
#include "model/cf/situation.hpp"
#include "sim/accel_batch.hpp"
#include "sim/departure.hpp"
#include "sim/platoons.hpp"
#include "sim/vehicle_table.hpp"

namespace psim {

// The nearest vehicle on its way to an empty junction lane that merges into another, over
// empty lanes: it is `rest` m from the end of lane `from` (where it is the front vehicle) to
// that junction lane's end (sim/approaches.cpp).
struct Approach {
  VehicleId vehicle;
  LaneId from;
  double rest = 0.0;  // m
};

// A vehicle falling behind the one that blocks its mandatory change, or one that lets such a
// changer in ahead of it (sim/lane_change.cpp): that much less acceleration, or at most
// `at_most`, until the changer's next consideration.
struct SlowDown {
  VehicleId vehicle;
  double by = 0.0;                                          // m/s^2
  double at_most = std::numeric_limits<double>::infinity();  // m/s^2
  Step until = 0;                                           // holds while step < this
  VehicleId changer;                                        // the one let in (helping only)
  double weight = 1.0;  // how far it slows down so (helping: its class's ClassProfile::lc_help)
};

// Per lane: the vehicles on it, front first (x descending), a request to make room for a
// vehicle stuck at the end of a neighbour lane (sim/lane_change.cpp), and, for a merging
// junction lane, the vehicle approaching it. Besides, the lanes that have vehicles, and the
// vehicles slowing down for a change.
struct LaneState {
  std::vector<std::vector<VehicleId>> order;
  // the lanes with vehicles on them, in lane order, for the phases that visit lanes (a city's
  // are mostly empty): listed anew where insertion or lane changes may have changed them
  // (list_occupied, sim/lane_parts.hpp)
  std::vector<std::uint32_t> occupied;
  std::vector<double> yield_pos;  // m, where vehicles stop to let a merger in
  std::vector<Step> yield_until;  // the request holds while step < this
  std::vector<Approach> approach;  // per lane (merging junction lanes only)
  std::vector<LaneId> approached;  // the lanes with an approach entry
  std::vector<SlowDown> slow_downs;

  const std::vector<VehicleId>& of(LaneId l) const { return order[l.index()]; }
};

// Per signal: its phase state string at t, one character per link index; of an actuated
// program also its phase, when that began and when gap control looks again (sim/signals.cpp).
struct SignalState {
  std::vector<const char*> state;
  std::vector<std::int32_t> phase;  // the phase in force (fixed-time and actuated programs)
  std::vector<Step> since, next_check;
  std::vector<std::uint8_t> switched;  // 1: a command set its phase (switch_signal); it runs on from there
  char at(SignalId s, int link_index) const { return state[s.index()][link_index]; }
};

// One front-bumper crossing of a point detector (the paper's stop-bar detector).
struct Crossing {
  DetectorId detector;
  VehicleId vehicle;
  ClassId cls;
  Step step;       // the step during which the front crossed: (t, t + dt]
  double t;        // s, interpolated crossing time
  double headway;  // s, since the previous crossing at this detector (NaN for the first)
  double gap;      // m, gap to the leader at the start of the crossing step (inf: none)
  double speed;    // m/s, at the crossing
  double accel;    // m/s^2, applied during the crossing step
};

struct DetectorLog {
  std::vector<double> last_crossing_t;  // per detector, s (NaN: none yet)
  std::vector<double> last_clear_t;     // per detector, s: when the last crossing vehicle's tail passed
  std::vector<Crossing> crossings;      // of the detectors that are written (not a signal's own)
};

// Where an insertion try found room: the vehicle's front at x on `lane`, entering at v.
struct EntrySpot {
  LaneId lane;
  double x = 0.0, v = 0.0;
};

struct InsertionQueue {
  std::vector<Departure> pending;  // sorted by step; [next_pending, end) not yet due
  std::size_t next_pending = 0;
  // Due, waiting for room, in order, and beside them their entry points (Departure::lane, or
  // the route's first link numbered after the lanes: -1 once the departure has entered) and
  // their insertion attempts so far; those that entered are dropped in batches.
  std::vector<Departure> waiting;
  std::vector<std::int32_t> entry;
  std::vector<std::uint32_t> attempts;
  std::size_t entered = 0;    // how many of `waiting` have entered
  std::vector<char> blocked;  // per entry point: this step's refusals (all 0 between steps)
  // (insert.cpp, the dry tries on the threads) per waiting departure: its dry try's result (0:
  // none) and, where it found room, where; the first departure at each entry point, the part of
  // the lanes each lies in, and the firsts by part; per entry point: a vehicle put in this step
  // changed what a try there reads (all 0 between steps), and which those are
  enum DryResult : char { kNotDry = 0, kDryRefused, kDryFound };
  std::vector<DryResult> dry;
  std::vector<EntrySpot> dry_spot;
  std::vector<std::size_t> firsts, part_of, part_first, next_of_part, by_part;
  std::vector<char> touched;
  std::vector<std::int32_t> touched_list;

  std::size_t not_yet_due() const { return pending.size() - next_pending; }
  std::size_t still_waiting() const { return waiting.size() - entered; }
};

// The platoons by id (emptied ones stay: ids are never reused), the events and the
// stop-line crossings (per-vehicle platoon state is in the vehicle table).
struct PlatoonData {
  std::vector<Platoon> platoons;
  std::vector<std::int32_t> live;  // ids of those with members (pruned each step)
  std::vector<PlatoonEvent> events;
  std::vector<PlatoonCrossing> crossings;
};

// Teleports under way (sim/teleport.cpp): the vehicle, the route position it tries to
// enter, and the step at which it gives up that link for the next one.
struct Teleport {
  VehicleId vehicle;
  std::int32_t pos;
  Step next_link;
};

struct TeleportData {
  std::vector<Teleport> under_way;
  std::vector<VehicleId> due;  // this step's, from the gridlock watch
};

// A vehicle found overlapping what is ahead of it (counted under OnCollision::kCount), with
// what moved it there: "insertion" (one of the two entered in this step or the last),
// "lane_change" (one of them changed lanes in this step or the last), "junction" (the leader
// is on another lane: beyond the lane end, or merging), or "following" (motion on one lane).
struct CollisionEvent {
  Step step;
  double t;               // s
  VehicleId vehicle, leader;  // leader invalid: an obstacle, a stop line or the lane end
  LaneId lane, leader_lane;
  double gap;             // m, negative
  double v, v_leader;     // m/s
  const char* cause;
};

// A vehicle teleported after standing for gridlock_time (SUMO's time-to-teleport): where it
// stood and what held it.
struct TeleportEvent {
  Step step;
  double t;           // s
  VehicleId vehicle, leader;  // leader invalid: a stop line, an obstacle, the lane end or nothing
  LaneId lane;
  double pos;         // m, its front on the lane
  double gap;         // m, to what was ahead (inf: nothing)
  double waited;      // s stood
};

struct Counters {
  std::int64_t vehicle_updates = 0;
  std::int64_t delayed_insertions = 0;
  std::int64_t lane_changes = 0;
  std::int64_t wall_overshoots = 0;  // vehicles held at the end of a lane they overran a little
  std::int64_t collisions = 0;       // counted under OnCollision::kCount
  std::int64_t teleports = 0;
  std::vector<CollisionEvent> collision_events;  // each counted collision, in order
  std::vector<TeleportEvent> teleport_events;    // each teleport, in order
};

// A vehicle found on its way to an empty merging junction lane, `offset` m ahead of its front
// (approaches phase; the nearest one keeps the lane's entry).
struct ApproachFound {
  LaneId lane;
  Approach approach;
  double offset;  // m
};

// A detector crossing found while a vehicle moved on at a lane end, recorded after the moves
// (sim/lane_ends.cpp): i's front moved over [from, to) on `lane`, from v0 at acceleration a, to
// v1 at the end of the step.
struct PendingCrossing {
  VehicleId vehicle;
  LaneId lane;
  double from, to, v0, a, v1;
};

// What one part of the lanes produces in a phase on threads (sim/lane_parts.hpp), beside its
// vehicles' columns; merged in part order, which is lane order, after the phase. Each starts a
// cache line: each is written by one thread.
struct alignas(64) PartBuffers {
  std::vector<ApproachFound> approaches;         // (approaches)
  std::vector<SituationBatch> batches;           // per class (leaders)
  std::int64_t collisions = 0;                   // (leaders)
  std::vector<CollisionEvent> collision_events;  // (leaders)
  std::int64_t vehicle_updates = 0;              // (integrate)
  std::vector<VehicleId> stood;                  // stood for the gridlock time (integrate)
  std::vector<VehicleId> passed;                 // a lane's vehicles past its end (lane ends)
  std::vector<VehicleId> moved;                  // moved onto another lane, in lane order (lane ends)
  std::vector<VehicleId> arrived;                // left the network, in lane order (lane ends)
  std::vector<PendingCrossing> crossings;        // (lane ends)
  std::vector<VehicleId> settling;               // come onto this part's lanes (lane ends; one part: all moved)
  std::int64_t wall_overshoots = 0;              // (lane ends)
  std::exception_ptr error;                      // what stopped this part's moves (lane ends)
};

// The lanes cut into parts for the phases on threads (sim/lane_parts.hpp): part p is lanes
// [bounds[p], bounds[p + 1]); cut again from step `next_cut` (Engine::cut_lanes).
struct LaneParts {
  int count = 1;
  std::vector<std::size_t> bounds = {0, 0};
  Step next_cut = 0;
};

// Buffers a phase reuses from step to step (their content does not outlive the phase).
struct Scratch {
  std::vector<SituationBatch> batches;  // per class: the vehicles using its model
  std::vector<PartBuffers> parts;       // at least one per part of the cut (Engine::cut_lanes; in
                                        // the leaders phase part 0 writes straight into batches
                                        // and the counters)
  LaneParts lane_parts;                 // the cut of this step's phases on threads (Engine::cut_lanes)
  int batch_parts = 1;                  // the parts whose situations the leaders phase left
  std::vector<std::size_t> batch_rows;  // per class, where each part's rows start (accelerate)
  std::vector<std::pair<std::size_t, std::size_t>> batch_bad;    // per part, its first non-finite (class, row)
  std::vector<std::pair<VehicleId, std::size_t>> lc_candidates;  // with each one's place in its lane
  // per lane, m its vehicles and their minimal gaps take at the start of the lane-change phase
  // of step lane_taken_at (LaneChangeConfig::stay_near_best; an older step: not summed yet)
  std::vector<double> lane_taken;
  std::vector<Step> lane_taken_at;
  // Not a buffer, kept from step to step: the slots below it hold vehicles that have left the
  // network for good (the leaders phase keeps the gaps of the others; renumbering starts it
  // again at 0)
  std::size_t gone_below = 0;
};

struct SimData {
  StepContext ctx;
  VehicleTable veh;
  LaneState lanes;
  SignalState signals;
  DetectorLog detectors;
  InsertionQueue queue;
  PlatoonData platoons;
  std::vector<VehicleId> stopping;  // vehicles with a scheduled stop left
  std::vector<VehicleId> commanded;  // vehicles under a speed command (sim/commands.cpp)
  TeleportData teleports;
  std::vector<VehicleId> arrivals;  // vehicles that left the network, in the order they left
  std::vector<VehicleId> removed;   // vehicles taken out by a command, in that order
  Counters counters;
  Scratch scratch;
};

}  // namespace psim
