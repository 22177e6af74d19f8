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

bool World::stop_line_blocks(const Connection& c, VehicleId i, double dist_to_line) const {
  if (!c.stop) return false;
  const char s = signal_state_[c.stop->signal.index()][c.stop->link_index];
  if (!is_stop_state(s)) return false;
  if (s != 'y') return true;
  // yellow: stop if the line can be reached at the comfortable deceleration b, else go
  const double v = veh_.v[i.index()];
  const double b = class_b_[veh_.cls[i.index()].index()];
  return v * v / (2.0 * b) <= dist_to_line;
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
    if (order.empty() || order.front() == i) continue;
    const VehicleId j = order.front();
    const double theirs = net_.lane(f).length - veh_.x[j.index()];
    if (theirs >= mine) continue;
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
  if (net_.link(net_.lane(lane_id).link).internal) {
    merge_leader(lane_id, i, dist_to_end - net_.lane(lane_id).length, merging.gap, merging.leader);
    if (merging.gap != kNoGap) return merging;  // the merge point comes before the lane after it
  }
  for (int hops = 0; hops < 64; ++hops) {
    bool leaves = false;
    const ConnectionId cid = next_connection(i, lane_id, pos, &leaves);
    if (!cid.valid()) {
      if (leaves) return {};
      // the lane ends for this route: stop at its end, behind whoever is still crossing it
      Ahead a{VehicleId(), offset + g_min};
      for (ConnectionId other : net_.lane(lane_id).out) tail_beyond(net_.connection(other), i, offset, a);
      return a;
    }
    const Connection& c = net_.connection(cid);
    // vehicles that left this lane by another connection may still reach back over its end
    Ahead diverging{VehicleId(), kNoGap};
    if (hops == 0)
      for (ConnectionId other : net_.lane(lane_id).out)
        if (other != cid) tail_beyond(net_.connection(other), i, offset, diverging);
    if (stop_line_blocks(c, i, offset)) {
      Ahead a{VehicleId(), std::min(offset + g_min, diverging.gap)};
      tail_beyond(c, i, offset, a);
      return a;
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
    if (diverging.gap < best) return diverging;
    if (std::isfinite(best)) return {who, best};
    offset += next.length;
    lane_id = next_id;
  }
  return {};
}

void World::collision(VehicleId i, VehicleId j, double gap) const {
  const auto& c = classes_[veh_.cls[i.index()]];
  std::string other = j.valid() ? fmt::format("vehicle {} (x = {:.6f} m, v = {:.6f} m/s)", j.value,
                                              veh_.x[j.index()], veh_.v[j.index()])
                                : std::string("an obstacle or stop line");
  throw InvariantViolation(fmt::format(
      "collision at step {} (t = {:.2f} s): vehicle {} (class {}, lane '{}', x = {:.6f} m, v = {:.6f} m/s, "
      "a = {:.6f} m/s^2) has gap {:.6f} m to {}",
      ctx_.step, ctx_.t(), i.value, c.name, net_.lane(veh_.lane[i.index()]).id, veh_.x[i.index()],
      veh_.v[i.index()], veh_.a[i.index()], gap, other));
}

void World::find_leaders() {
  for (std::size_t l = 0; l < lane_order_.size(); ++l)
    for (std::size_t k = 0; k < lane_order_[l].size(); ++k) store_leader(lane_order_[l][k], nearest_ahead(l, k));
}

}  // namespace psim
