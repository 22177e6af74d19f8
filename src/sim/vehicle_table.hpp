// Vehicle state as structure of arrays (docs/engine.md, "State"); the index is the VehicleId,
// the vehicle's slot. Every per-vehicle column lives here: kinematics, leader, route, trip
// statistics, lane changing, platoon state and leader information, stops. Slots are never
// reused: a vehicle that leaves stays in the table, inactive. A run may renumber the slots in
// lane order (sim/renumber.cpp); `key` is the number a vehicle keeps for good, the order it
// was added in, which its random draws and its place in outputs follow.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"
#include "sim/flags.hpp"
#include "sim/platoons.hpp"

namespace psim {

// A stop on a vehicle's route (SUMO's <stop>, a bus at its bus stop): on the link at route
// position `route_pos` its front stands at `pos` for `duration` steps, then it drives on. It
// changes to the stop's lane on the way (if it cannot, it stops in the lane it is in).
struct VehicleStop {
  std::int32_t route_pos = 0;
  double pos = 0.0;   // m, lane-local
  Step duration = 0;
  std::int32_t lane = -1;  // the stop's lane index on its link; -1: any
};

// The connection a vehicle's route takes at the end of `lane` from route position `pos`
// (invalid: none; `leaves`: it leaves the network there), kept for its current lane so that
// the per-step look-ups do not read the route's plan (a cache miss each on a city's routes).
struct NextConnection {
  LaneId lane;
  std::int32_t pos = -1;  // -1: nothing kept
  ConnectionId conn;
  std::uint8_t leaves = 0;
};

// What the lane changes read of a vehicle's route plan on its lane at its route position, kept
// while it stays there (sim/lane_change.cpp reads it every step, the plan itself seldom).
struct LanePlanHere {
  RouteId route;
  LaneId lane;
  std::int32_t pos = -1;  // -1: nothing kept
  double run = 0.0;       // m its lane goes on along the route from the lane's start (LanePlan::run)
  double calm = 0.0;      // m: while run - x is at least this, no look for a mandatory change is
                          // needed (-inf: no lane of the link goes on farther)
};

struct VehicleTable {
  // Hot state, read and written every step.
  std::vector<double> x;       // m, front bumper, lane-local position
  std::vector<double> x_prev;  // m, x one step earlier, in the coordinates of the lane it was on
  std::vector<double> v;       // m/s, speed
  std::vector<double> a;       // m/s^2, acceleration from the state at t, applied from t to t + dt
                               // (computed for all vehicles before any moves: synchronous update;
                               // no kernel reads another vehicle's a, the CAH uses v - v_prev)
  std::vector<double> v_prev;  // m/s, speed one step earlier (leader acceleration for the CAH)
  std::vector<double> length;  // m
  std::vector<LaneId> lane;
  std::vector<ClassId> cls;
  std::vector<Update> update;  // kSpeed: the model used this step is speed-based (Krauss)

  // The nearest thing ahead, found at the start of each step from the state at t. The
  // leader's speed and acceleration are read from its own columns (0 for obstacles).
  std::vector<VehicleId> leader;  // leading vehicle; invalid for an obstacle, a stop line or none
  std::vector<double> gap;        // m, to the leader's tail (obstacle, virtual stop vehicle); inf: none
  std::vector<double> gap_last;   // m, the gap of the last completed leaders phase: what right of
                                  // way reads of other vehicles (the same whatever the lane order)

  // Route: the link sequence it follows and its position on it (invalid route: the
  // vehicle takes each lane's first connection and leaves where there is none).
  std::vector<RouteId> route;
  std::vector<std::int32_t> route_pos;  // index in the route of the current link (or of the
                                        // last one before the junction lane it is on)
  std::vector<double> wall;  // m, lane-local end of the lane when the route leaves it there
                             // (a lane change is due), inf otherwise
  std::vector<NextConnection> next_conn;  // the connection its route takes at its lane's end
                                          // (sim/road.hpp, settle_on_lane)
  std::vector<double> hold;  // m, lane-local position of the line that holds it this step (a red
                             // or yield line, a wait point; set for a lane's front vehicle), inf: none
  std::vector<double> speed_factor;  // its desired speed is this times the speed limit (SUMO's speedFactor)

  // Trip record and the gridlock watch (sim/trip_clock.hpp).
  std::vector<std::uint8_t> active;  // 0 once the vehicle has left the network (or while teleporting)
  std::vector<std::int32_t> trip;    // demand index (same across scenario variants), -1: none
  std::vector<Step> planned_depart;  // the departure step asked for
  std::vector<Step> depart_step;     // the step it entered (later when the entry was occupied)
  std::vector<Step> arrive_step;     // -1 while in the network
  std::vector<double> distance;      // m driven since insertion
  std::vector<LaneId> depart_lane, arrive_lane;    // where it entered and left (SUMO's tripinfo)
  std::vector<double> depart_pos, depart_speed;    // m, m/s at insertion
  std::vector<double> arrive_pos, arrive_speed;    // m, m/s when it left
  std::vector<double> time_loss;     // s, integral of 1 - v / v_allowed (SUMO's timeLoss)
  std::vector<double> waiting;       // s with v < 0.1 m/s (SUMO's waitingTime)
  std::vector<std::int32_t> stops;   // times the speed fell below 0.1 m/s
  std::vector<std::int32_t> standing;     // consecutive steps below 0.1 m/s (gridlock watch)
  std::vector<Contact> contact;  // kOverlapping while it overlaps its leader (collisions counted, SUMO runs)
  std::vector<ConnectionId> stopped_at;   // the stop-sign or all-way-stop connection it has stopped at

  // Lane changing (sim/lane_change.cpp).
  std::vector<Step> last_lane_change;        // step of the last lane change, -1: none
  std::vector<double> lc_lookahead;  // m/s, the speed its strategic lane-change distance counts on (LC2013)
  std::vector<Step> next_lane_change_check;  // first step of its next lane-change consideration
  std::vector<LanePlanHere> lc_plan_here;

  // Scheduled stops (sim/stops.cpp).
  std::vector<std::vector<VehicleStop>> stop_list;  // in route order
  std::vector<std::int32_t> next_stop;    // index of its next stop in stop_list, -1: none left
  std::vector<Step> stop_until;           // while standing at a stop: the step it leaves; -1: not standing
  std::vector<double> stop_time;          // s stood at stops (SUMO's stopTime)

  // Platoon management (sim/platoons.cpp).
  std::vector<PlatoonState> plat_state;
  std::vector<std::int32_t> plat_id;      // its platoon; -1: not cooperative (or platoons off)
  std::vector<Step> plat_since;           // step of the last state change
  std::vector<VehicleId> plat_target;     // joining: the vehicle closed in on
  std::vector<Step> plat_hold;            // it starts no join before this step (a leave command)
  // Leader information (what a platoon leader broadcast, read by its followers info_delay
  // later): a ring of `info_ring` slots per vehicle, vehicle n at [n * info_ring, (n + 1) * info_ring).
  std::size_t info_ring = 1;
  std::vector<double> info_a;             // m/s^2
  std::vector<Intent> info_intent;

  // Commands given between steps (sim/commands.cpp; SUMO's TraCI setSpeed, slowDown,
  // setMaxSpeed, changeLane).
  std::vector<double> max_speed;     // m/s, its own speed cap (setMaxSpeed), inf: none
  std::vector<double> cmd_speed;     // m/s, the speed a command drives it to, NaN: none
  std::vector<double> cmd_from;      // m/s, its speed when a ramp (slowDown) began
  std::vector<Step> cmd_start;       // the step the ramp began
  std::vector<Step> cmd_end;         // the step the ramp reaches cmd_speed and ends; -1: holds (setSpeed)
  std::vector<std::int32_t> lc_want;  // lane index it keeps to on each link (changeLane), -1: none
  std::vector<Step> lc_want_until;    // the request holds while step < this
  std::vector<std::uint8_t> removed;  // 1: taken out of the network by a command (no trip record)

  // The vehicle's own number (the slot it was added in) and, per number, its slot now: the
  // same as long as nothing renumbers the slots.
  std::vector<std::int32_t> key;
  std::vector<VehicleId> slot_of_key;

  std::size_t size() const { return x.size(); }
  // Slot k's vehicle has left the network for good: it arrived or was removed by a command (a
  // teleporting vehicle is off its lanes too, but comes back).
  bool gone(std::size_t k) const { return arrive_step[k] >= 0 || removed[k]; }

  // f(column) for every per-vehicle column (not the leader information rings, not
  // slot_of_key): what renumbering permutes. A column added above must be added here
  // (the test Renumbering.PermutesEveryColumnOfTheVehicleTable counts them).
  template <class F>
  void for_each_column(F&& f) {
    f(x), f(x_prev), f(v), f(a), f(v_prev), f(length), f(lane), f(cls), f(update);
    f(leader), f(gap), f(gap_last);
    f(route), f(route_pos), f(wall), f(next_conn), f(hold), f(speed_factor);
    f(active), f(trip), f(planned_depart), f(depart_step), f(arrive_step), f(distance), f(depart_lane), f(arrive_lane),
        f(depart_pos), f(depart_speed), f(arrive_pos), f(arrive_speed), f(time_loss), f(waiting), f(stops), f(standing),
        f(contact), f(stopped_at);
    f(last_lane_change), f(lc_lookahead), f(next_lane_change_check), f(lc_plan_here);
    f(stop_list), f(next_stop), f(stop_until), f(stop_time);
    f(plat_state), f(plat_id), f(plat_since), f(plat_target), f(plat_hold);
    f(max_speed), f(cmd_speed), f(cmd_from), f(cmd_start), f(cmd_end), f(lc_want), f(lc_want_until), f(removed);
    f(key);
  }

  // Room for n vehicles in every column and leader information ring, so that adding up to n
  // moves none of them.
  void reserve(std::size_t n) {
    for_each_column([n](auto& column) { column.reserve(n); });
    slot_of_key.reserve(n);
    info_a.reserve(n * info_ring);
    info_intent.reserve(n * info_ring);
  }

  VehicleId push(ClassId c, LaneId l, double pos, double speed, double len, Step now) {
    const VehicleId id(static_cast<std::int32_t>(x.size()));
    constexpr double kInf = std::numeric_limits<double>::infinity();
    x.push_back(pos);
    x_prev.push_back(pos);
    v.push_back(speed);
    a.push_back(0.0);
    v_prev.push_back(speed);
    length.push_back(len);
    lane.push_back(l);
    cls.push_back(c);
    update.push_back(Update::kBallistic);
    leader.push_back(VehicleId());
    gap.push_back(kInf);
    gap_last.push_back(kInf);
    route.push_back(RouteId());
    route_pos.push_back(0);
    wall.push_back(kInf);
    next_conn.emplace_back();
    hold.push_back(kInf);
    speed_factor.push_back(1.0);
    active.push_back(1);
    trip.push_back(-1);
    planned_depart.push_back(now);
    depart_step.push_back(now);
    arrive_step.push_back(-1);
    distance.push_back(0.0);
    depart_lane.push_back(l);
    arrive_lane.push_back(LaneId());
    depart_pos.push_back(pos);
    depart_speed.push_back(speed);
    arrive_pos.push_back(0.0);
    arrive_speed.push_back(0.0);
    time_loss.push_back(0.0);
    waiting.push_back(0.0);
    stops.push_back(0);
    standing.push_back(0);
    contact.push_back(Contact::kClear);
    stopped_at.push_back(ConnectionId());
    last_lane_change.push_back(-1);
    lc_lookahead.push_back(speed);
    next_lane_change_check.push_back(now);
    lc_plan_here.emplace_back();
    stop_list.emplace_back();
    next_stop.push_back(-1);
    stop_until.push_back(-1);
    stop_time.push_back(0.0);
    plat_state.push_back(PlatoonState::kStandalone);
    plat_id.push_back(-1);
    plat_since.push_back(now);
    plat_target.push_back(VehicleId());
    plat_hold.push_back(0);
    max_speed.push_back(kInf);
    cmd_speed.push_back(std::numeric_limits<double>::quiet_NaN());
    cmd_from.push_back(0.0);
    cmd_start.push_back(-1);
    cmd_end.push_back(-1);
    lc_want.push_back(-1);
    lc_want_until.push_back(-1);
    removed.push_back(0);
    key.push_back(id.value);  // (slots are renumbered only among the vehicles already there)
    slot_of_key.push_back(id);
    info_a.resize(info_a.size() + info_ring, 0.0);
    info_intent.resize(info_intent.size() + info_ring, Intent::kCruise);
    return id;
  }
};

}  // namespace psim
