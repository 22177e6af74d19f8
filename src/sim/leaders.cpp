// Phase "find leaders": for every vehicle, the nearest thing ahead from the state at t:
// the vehicle ahead on its lane, a standing obstacle, a stop line that holds it, the end
// of a lane it must leave by a lane change, or, for the first vehicle of a lane, the same
// beyond the lane end along the connections its route takes, up to the look-ahead
// distance. A red stop line is a standing virtual vehicle whose tail lies g_min beyond the
// line, so that each vehicle stops with its front at the line (issue 4, "Traffic on networks").
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/diag.hpp"
#include "sim/world.hpp"

namespace psim {

ConnectionId World::next_connection(VehicleId i, LaneId lane_id, std::int32_t pos, bool* leaves) const {
  const Lane& lane = net_.lane(lane_id);
  const RouteId r = veh_.route[i.index()];
  *leaves = false;
  if (!r.valid() || net_.link(lane.link).internal) {
    if (lane.out.empty()) *leaves = true;
    return lane.out.empty() ? ConnectionId() : lane.out.front();
  }
  const auto& at = plans_[r.index()].at;
  const ConnectionId c = at[static_cast<std::size_t>(pos)][static_cast<std::size_t>(lane.index)].conn;
  if (!c.valid() && static_cast<std::size_t>(pos) + 1 == at.size()) *leaves = true;
  return c;
}

double World::wall_on(VehicleId i, LaneId l) const {
  bool leaves = false;
  const ConnectionId c = next_connection(i, l, veh_.route_pos[i.index()], &leaves);
  return c.valid() || leaves ? kNoGap : net_.lane(l).length;
}

bool World::minor_now(const Connection& c) const {
  if (c.foes.empty()) return false;
  if (c.stop) {
    const char s = signal_state_[c.stop->signal.index()][c.stop->link_index];
    return s == 'g' || s == 'o';
  }
  return c.state != 'M' && c.state != 'O';
}

double World::brake_distance(VehicleId i) const {
  const std::size_t n = i.index();
  const double v = veh_.v[n], b = class_b_[veh_.cls[n].index()];
  if (!veh_.speed_model[n]) return v * v / (2.0 * b);
  // a speed model (Krauss) moves v(t + dt) dt per step: braking by b dt a step covers less
  const double dt = ctx_.dt, bb = b * dt, k = std::floor(v / bb);
  return dt * (k * v - bb * k * (k + 1.0) / 2.0);
}

bool World::stop_line_blocks(const Connection& c, VehicleId i, double dist_to_line) const {
  const bool can_stop = brake_distance(i) <= dist_to_line;
  if (c.stop) {
    const char s = signal_state_[c.stop->signal.index()][c.stop->link_index];
    // yellow: stop if the line can be reached at the comfortable deceleration b, else go
    if (is_stop_state(s)) return s != 'y' || can_stop;
  }
  if (!can_stop) return false;
  // keep the junction clear (SUMO's junction blocking rule): do not enter it while the lane
  // after it has no room for this vehicle behind a slow rearmost vehicle
  if (cfg_.keep_clear && c.via.valid() && exit_blocked(c, i)) return true;
  if (c.foes.empty()) return false;
  // a minor movement that waits at the line: for the foes
  return c.wait < 0.0 && minor_now(c) && must_yield(c, i, dist_to_line, c.via.valid() ? net_.lane(c.via).length : 0.0);
}

bool World::exit_blocked(const Connection& c, VehicleId i) const {
  constexpr double kMoving = 1.0;  // m/s, a rearmost vehicle this fast is taken to make room
  const auto& order = lane_order_[c.to.index()];
  if (order.empty()) return false;  // an empty lane has room
  const VehicleId rear = order.back();
  if (veh_.v[rear.index()] > kMoving) return false;
  double room = veh_.x[rear.index()] - veh_.length[rear.index()];
  // the vehicles inside the junction on the way there need their room first
  for (const VehicleId j : lane_order_[c.via.index()]) room -= veh_.length[j.index()] + class_g_min_[veh_.cls[j.index()].index()];
  const std::size_t n = i.index();
  return room < veh_.length[n] + class_g_min_[veh_.cls[n].index()];
}

bool World::wait_point_blocks(const Connection& c, VehicleId i, double dist) const {
  if (c.wait < 0.0 || dist < 0.0 || !minor_now(c)) return false;
  return brake_distance(i) <= dist && must_yield(c, i, dist, net_.lane(c.via).length - c.wait);
}

// Gap acceptance (a simplification of SUMO's approach windows): i waits while a foe vehicle
// is inside the junction on a foe movement, or approaches a foe's line (not held by a red
// signal) and would get there before i has cleared the junction, plus a safety margin. The
// first vehicles of the foe's lane are looked at; a foe standing close behind its own leader
// is held there and does not count. As SUMO's impatience, a vehicle that has stood waiting
// for w s counts on foes to brake at min(1, w / 180 s) of their b: a foe that could stop
// before its line that way does not count either, and after 90 s a foe standing inside the
// junction no longer blocks.
bool World::must_yield(const Connection& c, VehicleId i, double dist, double rest) const {
  constexpr double kMargin = 1.0;      // s, accepted gap beyond the time to clear
  constexpr double kHorizon = 150.0;   // m, foe vehicles farther from their line are ignored
  constexpr int kPerLane = 3;          // the first vehicles of each lane are looked at
  constexpr double kTimeToImpatience = 180.0;  // s, SUMO's --time-to-impatience
  const std::size_t n = i.index();
  const double impatience = std::min(1.0, static_cast<double>(veh_.standing[n]) * ctx_.dt / kTimeToImpatience);
  // time to cover d from speed v at acceleration a, up to the speed v_top
  auto time_to = [](double d, double v, double a, double v_top) {
    v_top = std::max(v_top, v);
    const double t_top = (v_top - v) / a, d_top = 0.5 * (v + v_top) * t_top;
    if (d <= d_top) return (std::sqrt(v * v + 2.0 * a * d) - v) / a;
    return t_top + (d - d_top) / std::max(v_top, 0.1);
  };
  const double v_in = c.via.valid() ? net_.lane(c.via).speed_limit : net_.lane(c.from).speed_limit;
  const double t_clear = time_to(dist + rest + veh_.length[n], veh_.v[n], class_a_max_[veh_.cls[n].index()],
                                 std::min(v_in * veh_.speed_factor[n], class_v_max_[veh_.cls[n].index()]));
  // vehicle j, d m before the foe's line on `lane` at route position `pos`: 0 if it does not
  // take foe movement f; else 1 if it would be there too soon, -1 if not (nor would the
  // vehicles behind it)
  auto threat = [&](VehicleId j, LaneId lane, std::int32_t pos, double d, ConnectionId f) {
    const std::size_t m = j.index();
    const RouteId r = veh_.route[m];
    ConnectionId takes;
    if (r.valid() && !net_.link(net_.lane(lane).link).internal) {
      const auto& at = plans_[r.index()].at;
      if (static_cast<std::size_t>(pos) >= at.size()) return 0;
      takes = at[static_cast<std::size_t>(pos)][static_cast<std::size_t>(net_.lane(lane).index)].conn;
    } else {
      bool leaves = false;
      takes = next_connection(j, lane, pos, &leaves);
    }
    if (takes != f) return 0;
    const double vj = veh_.v[m];
    if (vj < 0.5 && veh_.gap[m] < 5.0) return -1;  // held behind its leader
    if (impatience > 0.0 && vj * vj < 2.0 * impatience * class_b_[veh_.cls[m].index()] * d) return -1;
    const double t = time_to(d, vj, class_a_max_[veh_.cls[m].index()], net_.lane(lane).speed_limit);
    return t < t_clear + kMargin ? 1 : -1;
  };
  for (const ConnectionId f : c.foes) {
    const Connection& fc = net_.connection(f);
    if (fc.stop && is_stop_state(signal_state_[fc.stop->signal.index()][fc.stop->link_index])) continue;
    if (fc.via.valid() && !lane_order_[fc.via.index()].empty()) {
      // a foe inside the junction blocks, unless i has waited long and the foes there stand
      // (jammed: impatient drivers squeeze past them, and nobody could move otherwise)
      bool all_stand = impatience >= 0.5;
      for (const VehicleId j : lane_order_[fc.via.index()]) all_stand = all_stand && veh_.v[j.index()] < 0.1;
      if (!all_stand) return true;
    }
    const Lane& from = net_.lane(fc.from);
    const auto& order = lane_order_[fc.from.index()];
    int verdict = 0;
    for (std::size_t k = 0; k < order.size() && k < kPerLane && verdict == 0; ++k) {
      const VehicleId j = order[k];
      const double d = from.length - veh_.x[j.index()];
      if (d > kHorizon) break;
      verdict = threat(j, fc.from, veh_.route_pos[j.index()], d, f);
    }
    if (verdict > 0) return true;
  }
  return false;
}

double World::obstacle_gap(std::size_t lane, double x) const {
  double gap = kNoGap;
  for (std::size_t q : lane_obstacles_[lane]) {
    const Obstacle& o = net_.obstacles[q];
    if (o.pos >= x) gap = std::min(gap, o.pos - o.length - x);
  }
  return gap;
}

// Merging inside a junction, first come first served: where several junction lanes lead into
// one lane, the vehicle nearer to the merge point goes first, and the one behind follows it
// as if it were ahead on the same lane; side by side, it waits before the merge point.
void World::merge_leader(LaneId via, VehicleId i, double offset, double& best, VehicleId& who) const {
  const Lane& v = net_.lane(via);
  if (v.out.empty()) return;
  const Lane& to = net_.lane(net_.connection(v.out.front()).to);
  if (to.in.size() < 2) return;
  const double mine = offset + v.length;  // from the front of i to the merge point
  for (ConnectionId cid : to.in) {
    const LaneId f = net_.connection(cid).from;
    if (f == via) continue;
    const auto& order = lane_order_[f.index()];
    VehicleId j;
    double theirs = 0.0;  // from the front of j to the merge point
    if (!order.empty()) {
      j = order.front();
      theirs = net_.lane(f).length - veh_.x[j.index()];
    } else {
      // nobody on that junction lane: the first vehicle on its way to it, unless a stop line
      // holds it (with long steps a vehicle crosses a short junction lane in one step)
      const Lane& fl = net_.lane(f);
      if (fl.in.empty()) continue;
      const ConnectionId outer = fl.in.front();
      const Connection& oc = net_.connection(outer);
      const auto& approach = lane_order_[oc.from.index()];
      if (approach.empty()) continue;
      j = approach.front();
      const double d = net_.lane(oc.from).length - veh_.x[j.index()];
      theirs = d + fl.length;
      if (j == i || theirs > mine) continue;  // (the cheap test first)
      bool leaves = false;
      if (next_connection(j, oc.from, veh_.route_pos[j.index()], &leaves) != outer || stop_line_blocks(oc, j, d))
        continue;
    }
    if (j == i || theirs > mine || (theirs == mine && j.value > i.value)) continue;
    const double g = mine - theirs - veh_.length[j.index()];
    if (g >= 0.0) {
      if (g < best) best = g, who = j;
      continue;
    }
    // side by side: its tail has not cleared the merge point, so i stops before that point,
    // as at a stop line (a standing obstacle: the CAH must not count on the other's speed)
    const double stop = std::max(0.0, mine - class_g_min_[veh_.cls[i.index()].index()]);
    if (stop < best) best = stop, who = VehicleId();
  }
}

void World::tail_beyond(const Connection& c, VehicleId i, double offset, Ahead& a) const {
  const auto& order = lane_order_[c.next().index()];
  if (order.empty() || order.back() == i) return;
  const VehicleId j = order.back();
  // taken as standing (a stays an obstacle): never less cautious than either alone
  a.gap = std::min(a.gap, offset + veh_.x[j.index()] - veh_.length[j.index()]);
}

World::Ahead World::leader_beyond(LaneId lane_id, VehicleId i, double dist_to_end) const {
  const double g_min = class_g_min_[veh_.cls[i.index()].index()];
  std::int32_t pos = veh_.route_pos[i.index()];
  double offset = dist_to_end;  // distance from the front of i to the end of `lane_id`
  // on a junction lane: the vehicles merging from the others come first
  Ahead merging;
  const Lane& here = net_.lane(lane_id);
  if (net_.link(here.link).internal && !here.in.empty()) {
    // before the wait point of its movement inside the junction
    const Connection& outer = net_.connection(here.in.front());
    const double to_wait = outer.wait - (here.length - dist_to_end);
    if (wait_point_blocks(outer, i, to_wait)) return {VehicleId(), to_wait + g_min};
  }
  if (net_.link(here.link).internal) {
    merge_leader(lane_id, i, dist_to_end - net_.lane(lane_id).length, merging.gap, merging.leader);
    if (merging.gap != kNoGap) return merging;  // the merge point comes before the lane after it
  }
  // A vehicle that merged from another junction lane may still have its tail behind the
  // merge point (or, over a lane shorter than itself, behind lanes further back): its gap
  // along i's path is then negative, and i waits before the nearest merge point instead.
  double merge_at = -1.0;  // distance to the end of the first merging junction lane, < 0: none yet
  auto before_merge = [&](Ahead a) {
    if (a.gap < 0.0 && merge_at >= 0.0) a = {VehicleId(), merge_at};
    return a;
  };
  for (int hops = 0; hops < 64; ++hops) {
    if (merge_at < 0.0 && merging_lane_[lane_id.index()]) merge_at = offset;
    bool leaves = false;
    const ConnectionId cid = next_connection(i, lane_id, pos, &leaves);
    if (!cid.valid()) {
      if (leaves) return {};
      // the lane ends for this route: stop at its end, behind whoever is still crossing it
      Ahead a{VehicleId(), offset + g_min};
      for (ConnectionId other : net_.lane(lane_id).out) tail_beyond(net_.connection(other), i, offset, a);
      return before_merge(a);
    }
    const Connection& c = net_.connection(cid);
    // vehicles that left this lane by another connection may still reach back over its end
    // (on the lanes ahead too: a lane may be shorter than a vehicle)
    Ahead diverging{VehicleId(), kNoGap};
    for (ConnectionId other : net_.lane(lane_id).out)
      if (other != cid) tail_beyond(net_.connection(other), i, offset, diverging);
    diverging = before_merge(diverging);
    if (stop_line_blocks(c, i, offset)) {
      Ahead a{VehicleId(), std::min(offset + g_min, diverging.gap)};
      tail_beyond(c, i, offset, a);
      return before_merge(a);
    }
    if (c.wait >= 0.0 && wait_point_blocks(c, i, offset + c.wait)) {
      Ahead a{VehicleId(), std::min(offset + c.wait + g_min, diverging.gap)};
      tail_beyond(c, i, offset, a);
      return before_merge(a);
    }
    if (offset > cfg_.lookahead) return diverging;
    const LaneId next_id = c.next();
    const Lane& next = net_.lane(next_id);
    if (!net_.link(next.link).internal) ++pos;
    // the rearmost vehicle and the rearmost obstacle of the next lane
    double best = std::numeric_limits<double>::infinity();
    const auto& order = lane_order_[next_id.index()];
    VehicleId who;
    if (!order.empty() && order.back() != i) {
      who = order.back();
      best = offset + veh_.x[who.index()] - veh_.length[who.index()];
      if (best < 0.0 && merge_at >= 0.0) best = merge_at, who = VehicleId();
    }
    const auto& obs = lane_obstacles_[next_id.index()];
    if (!obs.empty()) {
      const Obstacle& o = net_.obstacles[obs.back()];
      const double g = offset + o.pos - o.length;
      if (g < best) {
        best = g;
        who = VehicleId();
      }
    }
    if (net_.link(next.link).internal) merge_leader(next_id, i, offset, best, who);
    if (veh_.next_stop[i.index()] >= 0 && !net_.link(next.link).internal) {
      Ahead s{who, best};
      stop_ahead(i, next_id, pos, offset, s);
      best = s.gap, who = s.leader;
    }
    if (diverging.gap < best) return diverging;
    if (std::isfinite(best)) return {who, best};
    offset += next.length;
    lane_id = next_id;
  }
  return {};
}

void World::collision(VehicleId i, VehicleId j, double gap) const {
  const auto& c = classes_[veh_.cls[i.index()]];
  std::string other = j.valid() ? fmt::format("vehicle {} (lane '{}', x = {:.6f} m, v = {:.6f} m/s)", j.value,
                                              net_.lane(veh_.lane[j.index()]).id, veh_.x[j.index()], veh_.v[j.index()])
                                : std::string("an obstacle or stop line");
  throw InvariantViolation(fmt::format(
      "collision at step {} (t = {:.2f} s): vehicle {} (class {}, lane '{}', x = {:.6f} m, v = {:.6f} m/s, "
      "a = {:.6f} m/s^2) has gap {:.6f} m to {}",
      ctx_.step, ctx_.t(), i.value, c.name, net_.lane(veh_.lane[i.index()]).id, veh_.x[i.index()],
      veh_.v[i.index()], veh_.a[i.index()], gap, other));
}

void World::find_leaders() {
  for (std::size_t l = 0; l < lane_order_.size(); ++l)
    for (std::size_t k = 0; k < lane_order_[l].size(); ++k) {
      Ahead a = nearest_ahead(l, k);
      store_leader(lane_order_[l][k], a);
    }
}

}  // namespace psim
