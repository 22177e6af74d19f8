// Phase "lane change" (issue 4): each vehicle on a multi-lane link considers a change every
// lc_every_ steps, staggered by its id so that a share of them does so at each step.
//   mandatory     its lane leaves the route within min(best, mandatory_distance) of where it
//                 is, where `best` is the farthest any lane of the link continues on the route
//                 (net/route.hpp): it moves one lane towards such a lane as soon as that is safe
//                 (MOBIL's safety rule; no incentive needed);
//   discretionary otherwise, to a neighbour lane that also continues far enough, when MOBIL's
//                 safety and incentive rules hold (model/lane_change/mobil.hpp), and not within
//                 `cooldown` of its last change.
// Changes are instantaneous and applied one at a time in lane order, so each decision sees
// the ones before it and no two vehicles take the same gap. A change needs room: the gaps to
// the new leader and to the new follower must be positive, and the follower may also be the
// first vehicle of a lane that feeds the target lane.
#include <algorithm>
#include <limits>

#include "sim/world.hpp"

namespace psim {

void World::change_lanes() {
  if (!cfg_.lane_change.enabled) return;
  std::vector<VehicleId> candidates;
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    if (lane_order_[l].empty()) continue;
    const Link& link = net_.link(net_.lanes[l].link);
    if (link.internal || link.lanes.size() < 2) continue;
    for (const VehicleId i : lane_order_[l])
      if ((ctx_.step + i.value) % lc_every_ == 0) candidates.push_back(i);
  }
  for (const VehicleId i : candidates) consider_lane_change(i);
}

void World::consider_lane_change(VehicleId i) {
  const std::size_t n = i.index();
  const Lane& lane = net_.lane(veh_.lane[n]);
  const Link& link = net_.link(lane.link);
  const auto& order = lane_order_[veh_.lane[n].index()];
  const auto it = std::partition_point(order.begin(), order.end(),
                                       [&](VehicleId j) { return veh_.x[j.index()] > veh_.x[n]; });
  const std::size_t k = static_cast<std::size_t>(it - order.begin());
  PSIM_ASSERT(k < order.size() && order[k] == i, "lane order out of sync");
  // How far each lane of the link continues on the route from here (infinite: no route).
  const int m = static_cast<int>(link.lanes.size());
  std::vector<double> rem(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
  if (veh_.route[n].valid()) {
    const auto& at = plans_[veh_.route[n].index()].at[static_cast<std::size_t>(veh_.route_pos[n])];
    for (int q = 0; q < m; ++q)
      rem[static_cast<std::size_t>(q)] =
          at[static_cast<std::size_t>(q)].run - veh_.x[n] * net_.lane(link.lanes[static_cast<std::size_t>(q)]).length / lane.length;
  }
  const double best = *std::max_element(rem.begin(), rem.end());
  const double need = std::min(best, cfg_.lane_change.mandatory_distance);
  auto enough = [&](int q) { return rem[static_cast<std::size_t>(q)] >= need; };
  if (!enough(lane.index)) {
    // mandatory: one lane towards the nearest lane that continues far enough
    int target = -1;
    for (int d = 1; d < m && target < 0; ++d) {
      if (lane.index + d < m && enough(lane.index + d)) target = lane.index + 1;
      else if (lane.index - d >= 0 && enough(lane.index - d)) target = lane.index - 1;
    }
    if (target >= 0) try_change(i, k, target, true);
    return;
  }
  const Step last = veh_.last_lane_change[n];
  if (last >= 0 && static_cast<double>(ctx_.step - last) * ctx_.dt < cfg_.lane_change.cooldown) return;
  for (int target : {lane.index + 1, lane.index - 1})
    if (target >= 0 && target < m && enough(target) && try_change(i, k, target, false)) return;
}

bool World::try_change(VehicleId i, std::size_t k, int target, bool mandatory) {
  const std::size_t n = i.index();
  const LaneId cur = veh_.lane[n];
  const Lane& lane = net_.lane(cur);
  const LaneId to = net_.link(lane.link).lanes[static_cast<std::size_t>(target)];
  const Lane& tl = net_.lane(to);
  const double x = veh_.x[n];
  const double len = veh_.length[n];
  const double x_t = x * tl.length / lane.length;
  auto& order_t = lane_order_[to.index()];
  const std::size_t ahead = static_cast<std::size_t>(
      std::partition_point(order_t.begin(), order_t.end(), [&](VehicleId j) { return veh_.x[j.index()] > x_t; }) -
      order_t.begin());

  // room ahead and behind on the target lane
  const Ahead lead_after = ahead_at(to, x_t, i, ahead);
  if (!(lead_after.gap > 0.0)) return false;
  VehicleId follower;
  Ahead follower_now;
  double follower_gap = kNoGap;
  double follower_limit = tl.speed_limit;
  if (ahead < order_t.size()) {
    follower = order_t[ahead];
    follower_gap = x_t - len - veh_.x[follower.index()];
    follower_now = ahead_at(to, veh_.x[follower.index()], follower, ahead);
  } else {
    for (const ConnectionId cid : tl.in) {  // the first vehicle of a lane feeding the target lane
      const LaneId up = net_.connection(cid).from;
      const auto& order_u = lane_order_[up.index()];
      if (order_u.empty() || order_u.front() == i) continue;
      const VehicleId u = order_u.front();
      const double g = net_.lane(up).length - veh_.x[u.index()] + x_t - len;
      if (g < follower_gap) {
        follower = u;
        follower_gap = g;
        follower_now = nearest_ahead(up.index(), 0);
        follower_limit = net_.lane(up).speed_limit;
      }
    }
  }
  if (follower.valid() && !(follower_gap > 0.0)) return false;

  // MOBIL (model/lane_change/mobil.hpp)
  LaneChangeAccels acc;
  const Ahead lead_now = nearest_ahead(cur.index(), k);
  acc.self_now = accel_behind(i, lead_now, lane.speed_limit);
  acc.self_after = accel_behind(i, lead_after, tl.speed_limit);
  if (follower.valid()) {
    acc.new_follower_now = accel_behind(follower, follower_now, follower_limit);
    acc.new_follower_after = accel_behind(follower, {i, follower_gap}, follower_limit);
  }
  const auto& order = lane_order_[cur.index()];
  if (k + 1 < order.size()) {
    const VehicleId o = order[k + 1];
    const double x_o = veh_.x[o.index()];
    acc.old_follower_now = accel_behind(o, {i, x - len - x_o}, lane.speed_limit);
    const Ahead o_after = lead_now.gap == kNoGap ? Ahead{} : Ahead{lead_now.leader, lead_now.gap + x - x_o};
    acc.old_follower_after = accel_behind(o, o_after, lane.speed_limit);
  }
  const MobilParams& p = cfg_.lane_change.mobil;
  if (!mobil_safe(p, acc)) return false;
  if (!mandatory && !(mobil_advantage(p, acc) > 0.0)) return false;

  // apply: the vehicle moves sideways to the same relative position
  auto& from_order = lane_order_[cur.index()];
  from_order.erase(from_order.begin() + static_cast<std::ptrdiff_t>(k));
  order_t.insert(order_t.begin() + static_cast<std::ptrdiff_t>(ahead), i);
  veh_.x_prev[n] += x_t - x;
  veh_.x[n] = x_t;
  veh_.lane[n] = to;
  veh_.last_lane_change[n] = ctx_.step;
  ++lane_changes_;
  return true;
}

}  // namespace psim
