// The road as the vehicles see it at t: a read-only view of the model and of the lanes,
// vehicles and signals, with the questions several phases ask of it (sim/road.cpp,
// sim/right_of_way.cpp): what is ahead of a vehicle, which connection it takes at a lane end,
// whether a stop line holds it, whether it must yield. Nothing here writes.
#pragma once
#include <limits>

#include "sim/data.hpp"
#include "sim/model.hpp"

namespace psim {

// The connection vehicle i takes at the end of `lane` when it is at route position pos;
// invalid: none (`leaves` tells whether it leaves the network there or must change lanes).
ConnectionId next_connection(const SimModel& m, const VehicleTable& veh, VehicleId i, LaneId lane, std::int32_t pos,
                             bool* leaves);
// How far a vehicle at speed v travels braking at `decel` (the Euler sum with steps of dt for a
// speed model, as Krauss moves; v^2 / 2 decel for a ballistic one).
double stop_distance(double v, double decel, double dt, Update update);
// Lane-local x of l's end if i must leave l (a lane change is due), else infinity.
double wall_on(const SimModel& m, const VehicleTable& veh, VehicleId i, LaneId l);
// After i's lane, route or route position changed: its connection at the end of its lane
// (veh.next_conn, which next_connection reads first) and its wall.
void settle_on_lane(const SimModel& m, VehicleTable& veh, VehicleId i);

struct Road {
  const SimModel& m;
  const StepContext& ctx;
  const VehicleTable& veh;
  const LaneState& lanes;
  const SignalState& signals;

  static constexpr double kNoGap = std::numeric_limits<double>::infinity();

  // The nearest thing ahead of a vehicle, from the state at t.
  struct Ahead {
    VehicleId leader;     // invalid: an obstacle, a holding stop line, or nothing
    double gap = kNoGap;  // m; kNoGap: free road within the look-ahead
    double line = kNoGap; // m from its front to a line that holds it (it may not pass it this
                          // step, whatever is nearer); kNoGap: none
  };

  // Of the k-th vehicle (front first) of lane l.
  Ahead nearest_ahead(std::size_t l, std::size_t k) const;
  // Of vehicle i if its front were at x on lane l, where `first_ahead` is the number of
  // vehicles of l ahead of x and `wall` is where l ends for i's route (wall_on).
  Ahead ahead_at(LaneId l, double x, VehicleId i, std::size_t first_ahead, double wall) const;
  // A vehicle whose lane does not continue on its route must stop at the lane end (its
  // "wall", kept in veh.wall) even while it follows a vehicle that goes on: the wall
  // replaces the leader when it is nearer than where that leader could stop.
  void apply_wall(Ahead& a, VehicleId i, double dist_to_wall) const {
    const ClassProfile& p = m.profile[veh.cls[i.index()].index()];
    const double g = dist_to_wall + p.g_min;
    if (g < room(i, a.leader, a.gap)) a = {VehicleId(), g, a.line};
  }
  // For i at x on junction lane l, before its wait point and behind a vehicle that has passed
  // it: the wait point replaces the vehicle ahead in `a` when it blocks i and is nearer.
  void wait_behind(std::size_t l, VehicleId i, double x, Ahead& a) const;
  // The distance from i, at x on junction lane l, to the wait point there when it holds i
  // (kNoGap: it has none, or it lets i go).
  double wait_point_hold(LaneId l, VehicleId i, double x) const;
  double wall_on(VehicleId i, LaneId l) const { return psim::wall_on(m, veh, i, l); }
  ConnectionId next_connection(VehicleId i, LaneId lane, std::int32_t pos, bool* leaves) const {
    return psim::next_connection(m, veh, i, lane, pos, leaves);
  }
  // Whether the stop line of c holds i, `dist_to_line` before it: a stop state of its
  // signal, the keep-clear rule, or a minor movement that waits at the line for its foes.
  bool stop_line_blocks(const Connection& c, VehicleId i, double dist_to_line) const;
  // For i behind j on lane l: when j leaves l by another connection than i and i may reach
  // l's end within its braking distance and two steps, the nearest thing beyond the end on
  // i's way replaces j in `a` if it leaves i less room.
  void beyond_diverging(std::size_t l, VehicleId i, VehicleId j, Ahead& a) const;
  // The highest speed from which i, `dist_to_end` before the end of `lane`, reaches every
  // lower speed limit on its way within its braking distance by braking at its b, each at the
  // start of its lane (a turn's junction lane): sqrt(u^2 + 2 b d), with u the limit times i's
  // speed factor; kNoGap if none binds. SUMO's vehicles slow down for a turn before it.
  double speed_ahead(VehicleId i, LaneId lane, double dist_to_end) const;
  // Whether a stop line that holds i is the nearest thing ahead of it on its way.
  bool held_by_signal(VehicleId i) const;
  // How far i travels braking at `decel` from now (the Euler sum for speed models); by
  // default at its comfortable b.
  double brake_distance(VehicleId i, double decel) const;
  double brake_distance(VehicleId i) const { return brake_distance(i, m.profile[veh.cls[i.index()].index()].b); }
  // Whether i, which a line `dist` ahead held in the last step, can still stop there at its
  // emergency deceleration b_max, allowing for what one discrete step of braking misses
  // (b_max dt^2; the line is then held, sim/integrate.cpp): a model may brake harder than b.
  bool still_held(VehicleId i, double dist) const;

  // Right of way (sim/right_of_way.cpp): whether c is a minor movement now; whether i, `dist`
  // before the point where it waits (the stop line, or c.wait inside the junction), must wait
  // there for a vehicle in or approaching one of c's foes, `rest` m of junction lane after
  // that point; whether the lane after c's junction lane lacks room for i (behind a slow
  // rearmost vehicle); whether i, `dist` before c's wait point inside the junction, stops there.
  bool minor_now(const Connection& c) const;
  // Whether a vehicle past c's line yields at c's wait point inside the junction: unless its
  // signal shows a major green ('G', or 'O' when off), or c has priority now without one.
  bool minor_at_wait_point(const Connection& c) const;
  // Whether i, `dist` before c's line or wait point, has its foes in sight (SUMO's visibility,
  // SimConfig::minor_visibility): within c.visibility, or at its last chance to stop there
  // (after this step's acceleration it could not stop at b_max before it any more).
  bool foes_in_sight(const Connection& c, VehicleId i, double dist) const;
  // Whether c is a stop sign or all-way stop ('s', 'w') at which i has not stopped yet.
  bool must_stop_first(const Connection& c, VehicleId i) const;
  bool must_yield(const Connection& c, VehicleId i, double dist, double rest) const;
  bool exit_blocked(const Connection& c, VehicleId i) const;
  // What of the junction junction lane `other` shares with `mine` (m along `other`; 0: none or
  // not SimConfig::shared_junction_start)
  double shared_with(LaneId mine, LaneId other) const;
  // The rearmost vehicle of each junction lane that leaves the same lane as `lane_id`, if its
  // tail is still in the part the two share and ahead of x, the front of i on `lane_id`: into
  // `a` if it leaves i less room
  void sibling_ahead(LaneId lane_id, VehicleId i, double x, Ahead& a) const;
  bool wait_point_blocks(const Connection& c, VehicleId i, double dist) const;

  // The gap from x on `lane` to the tail of the nearest obstacle ahead (kNoGap: none).
  double obstacle_gap(std::size_t lane, double x) const;
  // The nearest thing beyond the end of `lane`, `dist_to_end` ahead of i's front, along the
  // connections i's route takes, up to the look-ahead.
  Ahead leader_beyond(LaneId lane, VehicleId i, double dist_to_end) const;
  // The gap of the stop ahead `a` shrinks to the tail of the rearmost vehicle past connection
  // c when that is nearer (a vehicle still crossing the end of a lane where i must stop): on
  // c's junction lane, or, with `past_junction_lane`, when that is empty, on the lane after it.
  void tail_beyond(const Connection& c, VehicleId i, double offset, Ahead& a, bool past_junction_lane) const;
  // How far ahead of i a leader `gap` ahead could come to a stop at i's comfortable
  // deceleration (an invalid leader stands): of two things ahead, the one with less room
  // limits i more (Krauss' safe speed and the safety bound grow with it, docs/engine.md).
  // A leader it touches or overlaps always counts (the no-collision check sees it).
  double room(VehicleId i, VehicleId leader, double gap) const {
    if (!leader.valid() || !(gap > 0.0)) return gap;
    // the leader's stopping distance at i's b, as i's model counts it (a speed model such as
    // Krauss moves v(t + dt) dt per step: from 3.3 m/s at 1 s steps and b = 4.5 it stops at once)
    const ClassProfile& p = m.profile[veh.cls[i.index()].index()];
    return gap + stop_distance(veh.v[leader.index()], p.b, ctx.dt, p.update);
  }
  // A vehicle on another junction lane into the same lane, nearer to the merge point than i
  // (which is `offset` from the start of junction lane `via`), becomes i's leader if it
  // leaves i less room.
  void merge_leader(LaneId via, VehicleId i, double offset, double& best, VehicleId& who) const;
  // The next scheduled stop of i as an obstacle when it is nearer than `a` (`offset`: the
  // distance from i's front to the start of `lane`, which is at route position `pos`).
  void stop_ahead(VehicleId i, LaneId lane, std::int32_t pos, double offset, Ahead& a) const;
  // Courtesy: on a lane asked to make room for a merger, a vehicle behind the merger's tail
  // that can stop comfortably stops there (sim/lane_change.cpp).
  void yield_to_merger(std::size_t l, VehicleId i, Ahead& a) const;
};

// Inline: the common case (a vehicle ahead on the same lane, no obstacle) is a subtraction.
// The view's references are read into locals once per call (not once per column access).
[[gnu::always_inline]] inline Road::Ahead Road::nearest_ahead(std::size_t l, std::size_t k) const {
  const SimModel& mo = m;
  const VehicleTable& vt = veh;
  const auto& order = lanes.order[l];
  const VehicleId i = order[k];
  const std::size_t n = i.index();
  const double x = vt.x[n];
  Ahead a;
  if (!mo.obstacles[l].empty()) a.gap = obstacle_gap(l, x);
  if (k > 0) {
    const VehicleId j = order[k - 1];
    const double g = vt.x[j.index()] - vt.length[j.index()] - x;
    if (a.gap == kNoGap || room(i, j, g) <= a.gap) a = {j, g};
    if (vt.wall[n] != kNoGap) apply_wall(a, i, vt.wall[n] - x);
    // on a junction lane with a wait point that the vehicle ahead has passed: i yields there too
    if (mo.lane_wait[l] > x && vt.x[j.index()] > mo.lane_wait[l]) wait_behind(l, i, x, a);
    // on a junction lane that merges into another: the vehicles merging from the others too
    if (mo.merging[l]) merge_leader(LaneId(static_cast<int>(l)), i, -x, a.gap, a.leader);
    // the vehicle ahead leaves the lane by another connection: what is beyond the lane end on
    // i's way counts too once i may get there
    if (a.leader == j && mo.net.lanes[l].out.size() > 1) beyond_diverging(l, i, j, a);
  } else if (a.gap == kNoGap) {
    a = leader_beyond(LaneId(static_cast<int>(l)), i, mo.net.lanes[l].length - x);
  } else if (vt.wall[n] != kNoGap) {
    apply_wall(a, i, vt.wall[n] - x);
  }
  if (vt.next_stop[n] >= 0) stop_ahead(i, LaneId(static_cast<int>(l)), vt.route_pos[n], -x, a);
  return a;
}

inline Road::Ahead Road::ahead_at(LaneId l, double x, VehicleId i, std::size_t first_ahead, double wall) const {
  const SimModel& mo = m;
  const VehicleTable& vt = veh;
  Ahead a;
  if (!mo.obstacles[l.index()].empty()) a.gap = obstacle_gap(l.index(), x);
  if (first_ahead > 0) {
    const VehicleId j = lanes.order[l.index()][first_ahead - 1];
    const double g = vt.x[j.index()] - vt.length[j.index()] - x;
    if (a.gap == kNoGap || room(i, j, g) <= a.gap) a = {j, g};
    if (wall != kNoGap) apply_wall(a, i, wall - x);
    if (mo.lane_wait[l.index()] > x && vt.x[j.index()] > mo.lane_wait[l.index()]) wait_behind(l.index(), i, x, a);
  } else if (a.gap == kNoGap) {
    a = leader_beyond(l, i, mo.net.lane(l).length - x);
  } else if (wall != kNoGap) {
    apply_wall(a, i, wall - x);
  }
  if (vt.next_stop[i.index()] >= 0) stop_ahead(i, l, vt.route_pos[i.index()], -x, a);
  return a;
}

}  // namespace psim
