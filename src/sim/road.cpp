// What is ahead of a vehicle (docs/engine.md, step 4): the vehicle ahead on its lane, a
// standing obstacle, a stop line that holds it, the end of a lane it must leave by a lane
// change, its next scheduled stop, or, for the first vehicle of a lane, the same beyond the
// lane end along the connections its route takes, up to the look-ahead distance. A red stop
// line is a standing virtual vehicle whose tail lies g_min beyond the line, so that each
// vehicle stops with its front at the line (Treiber's red light as a standing vehicle).
#include "sim/road.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace psim {

namespace {

// next_connection from the route's plan.
ConnectionId planned_connection(const SimModel& m, const VehicleTable& veh, VehicleId i, LaneId lane_id,
                                std::int32_t pos, bool* leaves) {
  const Lane& lane = m.net.lane(lane_id);
  const RouteId r = veh.route[i.index()];
  *leaves = false;
  if (!r.valid() || m.junction_lane[lane_id.index()]) {
    if (lane.out.empty()) *leaves = true;
    return lane.out.empty() ? ConnectionId() : lane.out.front();
  }
  const RoutePlan& plan = m.routes.plan(r);
  const ConnectionId c = plan.at(static_cast<std::size_t>(pos))[static_cast<std::size_t>(lane.index)].conn;
  if (!c.valid() && static_cast<std::size_t>(pos) + 1 == plan.size()) *leaves = true;
  return c;
}

}  // namespace

ConnectionId next_connection(const SimModel& m, const VehicleTable& veh, VehicleId i, LaneId lane_id, std::int32_t pos,
                             bool* leaves) {
  const NextConnection& kept = veh.next_conn[i.index()];
  if (kept.pos == pos && kept.lane == lane_id) {
    *leaves = kept.leaves != 0;
    return kept.conn;
  }
  return planned_connection(m, veh, i, lane_id, pos, leaves);
}

void settle_on_lane(const SimModel& m, VehicleTable& veh, VehicleId i) {
  const std::size_t n = i.index();
  bool leaves = false;
  const LaneId lane = veh.lane[n];
  const ConnectionId c = planned_connection(m, veh, i, lane, veh.route_pos[n], &leaves);
  veh.next_conn[n] = {lane, veh.route_pos[n], c, static_cast<std::uint8_t>(leaves ? 1 : 0)};
  veh.wall[n] = wall_on(m, veh, i, lane);  // (from the connection just kept)
}

double wall_on(const SimModel& m, const VehicleTable& veh, VehicleId i, LaneId l) {
  bool leaves = false;
  const ConnectionId c = next_connection(m, veh, i, l, veh.route_pos[i.index()], &leaves);
  return c.valid() || leaves ? Road::kNoGap : m.net.lane(l).length;
}

double stop_distance(double v, double b, double dt, Update update) {
  if (update == Update::kBallistic) return v * v / (2.0 * b);
  // a speed model (Krauss) moves v(t + dt) dt per step: braking by b dt a step covers less
  const double bb = b * dt, k = std::floor(v / bb);
  return dt * (k * v - bb * k * (k + 1.0) / 2.0);
}

double Road::brake_distance(VehicleId i, double b) const {
  const std::size_t n = i.index();
  return stop_distance(veh.v[n], b, ctx.dt, veh.update[n]);
}

bool Road::still_held(VehicleId i, double dist) const {
  constexpr double kSameLine = 1e-6;  // m
  const std::size_t n = i.index();
  if (!(std::abs(veh.hold[n] - (veh.x[n] + dist)) < kSameLine)) return false;
  const double b_max = m.profile[veh.cls[n].index()].b_max;
  return brake_distance(i, b_max) <= dist + b_max * ctx.dt * ctx.dt;
}

bool Road::stop_line_blocks(const Connection& c, VehicleId i, double dist_to_line) const {
  bool can_stop = brake_distance(i) <= dist_to_line;
  if (c.stop) {
    const char s = signals.at(c.stop->signal, c.stop->link_index);
    // yellow and red: stop if the line can be reached at max(min(yellow_min_decel, b_max), b),
    // else go on rather than stop inside the junction (SUMO's rule), unless the line already
    // held i in the last step and still can
    if (s == 'y' || is_stop_state(s)) {
      const ClassProfile& p = m.profile[veh.cls[i.index()].index()];
      return brake_distance(i, std::max(std::min(m.cfg.yellow_min_decel, p.b_max), p.b)) <= dist_to_line ||
             still_held(i, dist_to_line);
    }
  }
  // a minor movement whose foes are in sight (SimConfig::minor_visibility): it can stop for
  // them at b_max (its cautious approach kept it able to, Road::speed_ahead)
  const bool minor = minor_now(c);  // (no foes, or it has priority now: false)
  const bool sees_foes = m.cfg.minor_visibility && minor && foes_in_sight(c, i, dist_to_line);
  if (!can_stop && sees_foes) can_stop = brake_distance(i, m.profile[veh.cls[i.index()].index()].b_max) <= dist_to_line;
  if (!can_stop) return false;
  // a stop sign or an all-way stop: stop at the line first (sim/right_of_way.cpp)
  if (must_stop_first(c, i)) return true;
  // keep the junction clear (SUMO's junction blocking rule): do not enter it while the lane
  // after it has no room for this vehicle behind a slow rearmost vehicle
  if (m.cfg.keep_clear && c.via.valid() && exit_blocked(c, i)) return true;
  if (!minor) return false;
  if (m.cfg.minor_visibility && !sees_foes) return false;  // its foes are not in sight yet
  // a minor movement that waits at the line: for the foes
  return c.wait < 0.0 && must_yield(c, i, dist_to_line, c.via.valid() ? m.net.lane(c.via).length : 0.0);
}

bool Road::held_by_signal(VehicleId i) const {
  const std::size_t n = i.index();
  const LaneId lane = veh.lane[n];
  bool leaves = false;
  const ConnectionId c = next_connection(i, lane, veh.route_pos[n], &leaves);
  return c.valid() && stop_line_blocks(m.net.connection(c), i, m.net.lane(lane).length - veh.x[n]);
}

void Road::beyond_diverging(std::size_t l, VehicleId i, VehicleId j, Ahead& a) const {
  const std::size_t n = i.index();
  const LaneId lane(static_cast<int>(l));
  const double v = veh.v[n], to_end = m.net.lanes[l].length - veh.x[n];
  if (to_end > v * v / (2.0 * m.profile[veh.cls[n].index()].b) + 2.0 * v * ctx.dt) return;
  bool leaves = false;
  const ConnectionId mine = next_connection(i, lane, veh.route_pos[n], &leaves);
  if (!mine.valid() || next_connection(j, lane, veh.route_pos[j.index()], &leaves) == mine) return;
  const Ahead b = leader_beyond(lane, i, to_end);
  if (room(i, b.leader, b.gap) < room(i, a.leader, a.gap)) a = {b.leader, b.gap, a.line};
}

double Road::speed_ahead(VehicleId i, LaneId lane_id, double dist_to_end) const {
  const std::size_t n = i.index();
  const double b = m.profile[veh.cls[n].index()].b, v = veh.v[n], factor = veh.speed_factor[n];
  const double horizon = v * v / (2.0 * b) + v * ctx.dt;  // farther on, nothing binds yet
  std::int32_t pos = veh.route_pos[n];
  double allowed = kNoGap, offset = dist_to_end;
  // SUMO's cautious approach to a minor movement (SimConfig::minor_visibility): a vehicle that
  // can stop before its line, or its wait point, d ahead and farther than the visibility
  // distance keeps to sqrt(2 b d), from which it could still stop there when it sees its
  // foes (SUMO: a speed it can slow from to the stopping speed for the visibility distance)
  const bool cautious = m.cfg.minor_visibility && m.has_foes;
  const double stop_dist = cautious ? brake_distance(i) : 0.0;
  auto cap = [&](const Connection& c, double d) {
    if (d > c.visibility && stop_dist <= d) allowed = std::min(allowed, std::sqrt(2.0 * b * d));
  };
  if (cautious && m.lane_wait[lane_id.index()] >= 0.0) {  // its own wait point on a junction lane
    const Connection& outer = m.net.connection(m.net.lane(lane_id).in.front());
    const double d = dist_to_end - (m.lane_length[lane_id.index()] - outer.wait);
    if (d > 0.0 && minor_at_wait_point(outer)) cap(outer, d);
  }
  for (int hops = 0; hops < 16 && offset < horizon; ++hops) {
    bool leaves = false;
    const ConnectionId cid = next_connection(i, lane_id, pos, &leaves);
    if (!cid.valid()) break;
    lane_id = m.net.connection(cid).next();
    const std::size_t next = lane_id.index();
    if (!m.junction_lane[next]) ++pos;
    const double u = m.lane_speed_limit[next] * factor;
    if (u < v) allowed = std::min(allowed, std::sqrt(u * u + 2.0 * b * offset));
    if (cautious) {
      const Connection& c = m.net.connection(cid);
      if (minor_now(c)) cap(c, offset);
      if (c.wait >= 0.0 && minor_at_wait_point(c)) cap(c, offset + c.wait);
    }
    offset += m.lane_length[next];
  }
  return allowed;
}

double Road::obstacle_gap(std::size_t lane, double x) const {
  double gap = kNoGap;
  for (std::size_t q : m.obstacles[lane]) {
    const Obstacle& o = m.net.obstacles[q];
    if (o.pos >= x) gap = std::min(gap, o.pos - o.length - x);
  }
  return gap;
}

constexpr double kAtWaitPoint = 0.5;  // m, how far past its wait point a vehicle still waits there

// Merging inside a junction, first come first served: where several junction lanes lead into
// one lane, the vehicle nearer to the merge point goes first, and the one behind follows it
// as if it were ahead on the same lane; side by side, it waits before the merge point.
void Road::merge_leader(LaneId via, VehicleId i, double offset, double& best, VehicleId& who) const {
  const std::size_t v = via.index();
  if (!m.merging[v]) return;
  const double mine = offset + m.lane_length[v];  // from the front of i to the merge point
  for (std::uint32_t q = m.feeders_first[v]; q < m.feeders_first[v + 1]; ++q) {
    const SimModel::MergeFeeder& fd = m.feeders[q];
    const LaneId f = fd.lane;
    const auto& order = lanes.order[f.index()];
    VehicleId j;
    double theirs = 0.0;  // from the front of j to the merge point
    if (!order.empty()) {
      // the way onto that junction lane; one with a wait point inside the junction (SUMO's
      // internal junction) holds its vehicles there for their foes first: one that has not
      // passed its wait point yields there, and waiting for it would wait for each other
      j = order.front();
      if (fd.wait >= 0.0 && veh.x[j.index()] <= fd.wait + kAtWaitPoint) continue;
      theirs = fd.length - veh.x[j.index()];
    } else {
      // nobody on that junction lane: the nearest vehicle on its way to it (sim/approaches.cpp;
      // with long steps a vehicle crosses short lanes in one step), if it is still the front
      // vehicle of the lane it was found on (a lane change this step may have moved it)
      const Approach& a = lanes.approach[f.index()];
      if (!a.vehicle.valid() || veh.lane[a.vehicle.index()] != a.from || lanes.order[a.from.index()].empty() ||
          lanes.order[a.from.index()].front() != a.vehicle)
        continue;
      j = a.vehicle;
      theirs = m.net.lane(a.from).length - veh.x[j.index()] + a.rest;
    }
    if (j == i || theirs > mine || (theirs == mine && veh.key[j.index()] > veh.key[i.index()])) continue;
    const double g = mine - theirs - veh.length[j.index()];
    if (g >= 0.0) {
      if (room(i, j, g) < room(i, who, best)) best = g, who = j;
      continue;
    }
    // side by side: its tail has not cleared the merge point, so i stops before that point,
    // as at a stop line (a standing obstacle: the CAH must not count on the other's speed)
    const double stop = std::max(0.0, mine - m.profile[veh.cls[i.index()].index()].g_min);
    if (stop < room(i, who, best)) best = stop, who = VehicleId();
  }
}

void Road::tail_beyond(const Connection& c, VehicleId i, double offset, Ahead& a, bool past_junction_lane) const {
  // on c's junction lane, or, when that is empty, on the lane after it if only that junction
  // lane leads there (a junction lane may be shorter than the vehicle that has just crossed it)
  LaneId next = c.next();
  if (past_junction_lane && c.via.valid() && lanes.order[next.index()].empty() && m.net.lane(c.to).in.size() == 1) {
    offset += m.net.lane(next).length;
    next = c.to;
  }
  const auto& order = lanes.order[next.index()];
  if (order.empty() || order.back() == i) return;
  const VehicleId j = order.back();
  // it becomes the leader if it leaves i less room (it drives on: taken as standing, a
  // vehicle turning off ahead would make i brake as for a wall)
  const double g = offset + veh.x[j.index()] - veh.length[j.index()];
  if (room(i, j, g) < room(i, a.leader, a.gap)) a = {j, g, a.line};
}

double Road::wait_point_hold(LaneId l, VehicleId i, double x) const {
  const Lane& lane = m.net.lane(l);
  if (lane.in.empty()) return kNoGap;
  const Connection& outer = m.net.connection(lane.in.front());
  const double to_wait = outer.wait - x;
  return wait_point_blocks(outer, i, to_wait) ? to_wait : kNoGap;
}

void Road::wait_behind(std::size_t l, VehicleId i, double x, Ahead& a) const {
  const double to_wait = wait_point_hold(LaneId(static_cast<int>(l)), i, x);
  if (to_wait == kNoGap) return;
  const double g = to_wait + m.profile[veh.cls[i.index()].index()].g_min;
  if (g < room(i, a.leader, a.gap)) a = {VehicleId(), g, to_wait};
}

double Road::shared_with(LaneId mine, LaneId other) const {
  const std::size_t l = mine.index();
  for (std::uint32_t q = m.siblings_first[l]; q < m.siblings_first[l + 1]; ++q)
    if (m.siblings[q].lane == other) return m.siblings[q].shared;
  return 0.0;
}

void Road::sibling_ahead(LaneId lane_id, VehicleId i, double x, Ahead& a) const {
  const std::size_t l = lane_id.index();
  for (std::uint32_t q = m.siblings_first[l]; q < m.siblings_first[l + 1]; ++q) {
    const auto& order = lanes.order[m.siblings[q].lane.index()];
    if (order.empty()) continue;
    const VehicleId j = order.back();
    const double tail = veh.x[j.index()] - veh.length[j.index()];
    // still in the shared part and ahead of i there (one beside it is not looked at)
    if (tail < m.siblings[q].shared && tail >= x && room(i, j, tail - x) < room(i, a.leader, a.gap))
      a = {j, tail - x, a.line};
  }
}

Road::Ahead Road::leader_beyond(LaneId lane_id, VehicleId i, double dist_to_end) const {
  const double g_min = m.profile[veh.cls[i.index()].index()].g_min;
  std::int32_t pos = veh.route_pos[i.index()];
  double offset = dist_to_end;  // distance from the front of i to the end of `lane_id`
  // the tail of a vehicle that left a lane of the way by another connection and still
  // reaches back over its end, or is still in the part of the junction the two junction lanes
  // share, the one that leaves i least room; it counts beside what is found further on
  Ahead diverging{VehicleId(), kNoGap};
  auto nearest = [&](Ahead a) {
    if (room(i, diverging.leader, diverging.gap) < room(i, a.leader, a.gap))
      a = {diverging.leader, diverging.gap, a.line};
    return a;
  };
  // on a junction lane: the vehicles merging from the others come first
  Ahead merging;
  const bool on_junction = m.junction_lane[lane_id.index()] != 0;
  if (on_junction) {
    const double x = m.net.lane(lane_id).length - dist_to_end;  // i's front on the junction lane
    sibling_ahead(lane_id, i, x, diverging);
    // before the wait point of its movement inside the junction
    const double to_wait = wait_point_hold(lane_id, i, x);
    if (to_wait != kNoGap) return nearest({VehicleId(), to_wait + g_min, to_wait});
  }
  if (on_junction) {
    merge_leader(lane_id, i, dist_to_end - m.lane_length[lane_id.index()], merging.gap, merging.leader);
    if (merging.gap != kNoGap) return nearest(merging);  // the merge point comes before the lane after it
  }
  // A vehicle that merged from another junction lane may still have its tail behind the
  // merge point (or, over a lane shorter than itself, behind lanes further back): its gap
  // along i's path is then negative, and i waits before the nearest merge point instead.
  double merge_at = -1.0;  // distance to the end of the first merging junction lane, < 0: none yet
  auto before_merge = [&](Ahead a) {
    if (a.gap < 0.0 && merge_at >= 0.0) a = {VehicleId(), merge_at, a.line};
    return a;
  };
  for (int hops = 0; hops < 64; ++hops) {
    if (merge_at < 0.0 && m.merging[lane_id.index()]) merge_at = offset;
    bool leaves = false;
    const ConnectionId cid = next_connection(i, lane_id, pos, &leaves);
    if (!cid.valid()) {
      if (leaves) return diverging;
      // the lane ends for this route: stop at its end, behind whoever is still crossing it
      Ahead a{VehicleId(), offset + g_min};
      for (ConnectionId other : m.net.lane(lane_id).out) tail_beyond(m.net.connection(other), i, offset, a, false);
      return nearest(before_merge(a));
    }
    const Connection& c = m.net.connection(cid);
    // vehicles that left this lane by another connection may still reach back over its end
    // (on the lanes ahead too: a lane may be shorter than a vehicle); one whose tail has
    // passed that end is on its own way
    Ahead here_diverging{VehicleId(), kNoGap};
    if (!m.cfg.shared_junction_start) {
      for (ConnectionId other : m.net.lane(lane_id).out)
        if (other != cid) tail_beyond(m.net.connection(other), i, offset, here_diverging, false);
      if (here_diverging.gap < offset) diverging = nearest(before_merge(here_diverging));
    } else {
      // (SimConfig::shared_junction_start) each counts while its tail is within what its
      // junction lane shares with i's
      for (ConnectionId other : m.net.lane(lane_id).out) {
        if (other == cid) continue;
        const Connection& o = m.net.connection(other);
        Ahead t{VehicleId(), kNoGap};
        tail_beyond(o, i, offset, t, false);
        if (t.gap == kNoGap || !(room(i, t.leader, t.gap) < room(i, here_diverging.leader, here_diverging.gap)))
          continue;
        if (t.gap < offset || (o.via.valid() && c.via.valid() && t.gap < offset + shared_with(c.via, o.via)))
          here_diverging = t;
      }
      if (here_diverging.gap != kNoGap) diverging = nearest(before_merge(here_diverging));
    }
    if (stop_line_blocks(c, i, offset)) {
      Ahead a{VehicleId(), offset + g_min, offset};
      tail_beyond(c, i, offset, a, true);
      return nearest(before_merge(a));
    }
    if (c.wait >= 0.0 && wait_point_blocks(c, i, offset + c.wait)) {
      Ahead a{VehicleId(), offset + c.wait + g_min, offset + c.wait};
      tail_beyond(c, i, offset, a, true);
      return nearest(before_merge(a));
    }
    if (offset > m.sight) return diverging;
    const LaneId next_id = c.next();
    const bool next_junction = m.junction_lane[next_id.index()] != 0;
    if (!next_junction) ++pos;
    // the rearmost vehicle and the rearmost obstacle of the next lane
    double best = std::numeric_limits<double>::infinity();
    const auto& order = lanes.order[next_id.index()];
    VehicleId who;
    if (!order.empty() && order.back() != i) {
      who = order.back();
      best = offset + veh.x[who.index()] - veh.length[who.index()];
      if (best < 0.0 && merge_at >= 0.0) best = merge_at, who = VehicleId();
    }
    const auto& obs = m.obstacles[next_id.index()];
    if (!obs.empty()) {
      const Obstacle& o = m.net.obstacles[obs.back()];
      const double g = offset + o.pos - o.length;
      if (g < room(i, who, best)) {
        best = g;
        who = VehicleId();
      }
    }
    if (next_junction) merge_leader(next_id, i, offset, best, who);
    if (veh.next_stop[i.index()] >= 0 && !next_junction) {
      Ahead s{who, best};
      stop_ahead(i, next_id, pos, offset, s);
      best = s.gap, who = s.leader;
    }
    if (std::isfinite(best)) return nearest({who, best});
    offset += m.lane_length[next_id.index()];
    lane_id = next_id;
  }
  return diverging;
}

void Road::yield_to_merger(std::size_t l, VehicleId i, Ahead& a) const {
  const std::size_t n = i.index();
  const ClassProfile& p = m.profile[veh.cls[n].index()];
  // it stops g_min behind the merger's tail; who is already nearer goes on
  const double d = lanes.yield_pos[l] - p.g_min - veh.x[n];
  if (!(d > 0.0) || !(d < room(i, a.leader, a.gap))) return;
  // only who can stop there at its comfortable deceleration makes room
  if (veh.v[n] * veh.v[n] > 2.0 * p.b * d) return;
  a = {VehicleId(), d, a.line};
}

}  // namespace psim
