// Phase "lane change" (issue 4): each vehicle on a multi-lane link considers a change every
// lc_every_ steps, staggered by its id (its first check is id mod lc_every_ steps after it
// enters) so that a share of them does so at each step.
//   mandatory     its lane leaves the route within min(best, mandatory_distance) of where it
//                 is, where `best` is the farthest any lane of the link continues on the route
//                 (net/route.hpp): it moves one lane towards such a lane as soon as that is safe
//                 (MOBIL's safety rule with the larger b_safe_mandatory; no incentive needed);
//   discretionary otherwise, to a neighbour lane that also continues far enough, when MOBIL's
//                 safety and incentive rules hold (model/lane_change/mobil.hpp), and not within
//                 `cooldown` of its last change. A platoon member that changes lanes splits
//                 its platoon (sim/platoons.hpp).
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
  lc_candidates_.clear();
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    if (lane_order_[l].empty()) continue;
    const Link& link = net_.link(net_.lanes[l].link);
    if (link.internal || link.lanes.size() < 2) continue;
    const auto& order = lane_order_[l];
    for (std::size_t k = 0; k < order.size(); ++k) {
      Step& next = veh_.next_lane_change_check[order[k].index()];
      if (next > ctx_.step) continue;
      next = ctx_.step + lc_every_;
      lc_candidates_.emplace_back(order[k], k);
    }
  }
  for (const auto& [i, k] : lc_candidates_) consider_lane_change(i, k);
}

World::LaneNeed World::lane_need(VehicleId i) const {
  const std::size_t n = i.index();
  const Lane& lane = net_.lane(veh_.lane[n]);
  const Link& link = net_.link(lane.link);
  // How far each lane of the link continues on the route from here (infinite: no route).
  const int m = static_cast<int>(link.lanes.size());
  LaneNeed need;
  PSIM_ASSERT(m <= kMaxLanes, "too many lanes on a link");
  need.lanes = m;
  if (veh_.route[n].valid()) {
    const auto& at = plans_[veh_.route[n].index()].at[static_cast<std::size_t>(veh_.route_pos[n])];
    const double x = veh_.x[n];
    for (int q = 0; q < m; ++q) {
      // the same relative position on lane q (lanes of a link mostly have one length)
      const double len_q = net_.lane(link.lanes[static_cast<std::size_t>(q)]).length;
      const double x_q = len_q == lane.length ? x : x * len_q / lane.length;
      need.rem[static_cast<std::size_t>(q)] = at[static_cast<std::size_t>(q)].run - x_q;
    }
  } else {
    std::fill(need.rem.begin(), need.rem.begin() + m, std::numeric_limits<double>::infinity());
  }
  const double best = *std::max_element(need.rem.begin(), need.rem.begin() + m);
  need.enough = std::min(best, cfg_.lane_change.mandatory_distance);
  if (need.rem[static_cast<std::size_t>(lane.index)] >= need.enough) return need;
  // mandatory: one lane towards the nearest lane that continues far enough
  for (int d = 1; d < m && need.mandatory_target < 0; ++d) {
    if (lane.index + d < m && need.rem[static_cast<std::size_t>(lane.index + d)] >= need.enough)
      need.mandatory_target = lane.index + 1;
    else if (lane.index - d >= 0 && need.rem[static_cast<std::size_t>(lane.index - d)] >= need.enough)
      need.mandatory_target = lane.index - 1;
  }
  return need;
}

void World::consider_lane_change(VehicleId i, std::size_t k_hint) {
  const std::size_t n = i.index();
  if (veh_.x[n] < veh_.length[n]) return;  // its tail is still on the lane behind
  const Lane& lane = net_.lane(veh_.lane[n]);
  // discretionary changes at every lc_discretionary_every_-th consideration (staggered by id)
  const bool discretionary = lc_discretionary_every_ <= 1 ||
                             (ctx_.step / lc_every_ + static_cast<Step>(i.value)) % lc_discretionary_every_ == 0;
  // without a discretionary turn, only a lane that leaves the route soon, while another lane
  // goes on farther, needs a look (lane_need's mandatory rule, on the plan's best run)
  if (!discretionary && veh_.route[n].valid()) {
    const RoutePlan& plan = plans_[veh_.route[n].index()];
    const std::size_t p = static_cast<std::size_t>(veh_.route_pos[n]);
    const double own = plan.at[p][static_cast<std::size_t>(lane.index)].run;
    if (own - veh_.x[n] >= cfg_.lane_change.mandatory_distance || own >= plan.best_run[p]) return;
  }
  const auto& order = lane_order_[veh_.lane[n].index()];
  std::size_t k = k_hint;
  if (!(k < order.size() && order[k] == i)) {  // moved since: earlier changes of this step
    const auto it = std::partition_point(order.begin(), order.end(),
                                         [&](VehicleId j) { return veh_.x[j.index()] > veh_.x[n]; });
    k = static_cast<std::size_t>(it - order.begin());
  }
  PSIM_ASSERT(k < order.size() && order[k] == i, "lane order out of sync");
  const LaneNeed need = lane_need(i);
  if (need.rem[static_cast<std::size_t>(lane.index)] < need.enough) {
    if (need.mandatory_target >= 0) try_change(i, k, need.mandatory_target, true);
    return;
  }
  const Step last = veh_.last_lane_change[n];
  if (last >= 0 && static_cast<double>(ctx_.step - last) * ctx_.dt < cfg_.lane_change.cooldown) return;
  if (!discretionary) return;
  const int m = need.lanes;
  for (int target : {lane.index + 1, lane.index - 1})
    if (target >= 0 && target < m && need.rem[static_cast<std::size_t>(target)] >= need.enough &&
        try_change(i, k, target, false))
      return;
}

void World::request_room(LaneId to, double tail) {
  yield_pos_[to.index()] = tail;
  yield_until_[to.index()] = ctx_.step + lc_every_ + 1;  // renewed at the next consideration
}

// Two standing vehicles side by side that each must move into the other's lane trade
// places (SUMO's swap), or else neither could ever go.
bool World::try_swap(VehicleId i, VehicleId j) {
  constexpr double kStanding = 0.5;  // m/s
  const std::size_t n = i.index(), o = j.index();
  if (veh_.v[n] > kStanding || veh_.v[o] > kStanding || veh_.x[o] < veh_.length[o]) return false;
  const LaneId li = veh_.lane[n], lj = veh_.lane[o];
  if (lane_need(j).mandatory_target != net_.lane(li).index) return false;
  auto& oi = lane_order_[li.index()];
  auto& oj = lane_order_[lj.index()];
  const auto ki = std::find(oi.begin(), oi.end(), i) - oi.begin();
  const auto kj = std::find(oj.begin(), oj.end(), j) - oj.begin();
  // each takes the other's place in the lane order and keeps its own position (so its
  // distance to the lane end, where both must stop, does not change)
  oi[static_cast<std::size_t>(ki)] = j;
  oj[static_cast<std::size_t>(kj)] = i;
  veh_.lane[n] = lj;
  veh_.lane[o] = li;
  // undo if that makes anyone overlap
  auto fits = [&](const std::vector<VehicleId>& order, std::size_t k) {
    const std::size_t q = order[k].index();
    if (k > 0 && veh_.x[order[k - 1].index()] - veh_.length[order[k - 1].index()] - veh_.x[q] < 0.0) return false;
    if (k + 1 < order.size() && veh_.x[q] - veh_.length[q] - veh_.x[order[k + 1].index()] < 0.0) return false;
    return true;
  };
  update_wall(i);
  update_wall(j);
  // and each can stop at its emergency deceleration before what is now ahead of it (also a
  // vehicle beyond the lane end, still crossing it)
  auto room = [&](std::size_t lane, std::size_t k) {
    const VehicleId v = lane_order_[lane][k];
    const double speed = veh_.v[v.index()];
    return nearest_ahead(lane, k).gap > speed * speed / (2.0 * class_b_max_[veh_.cls[v.index()].index()]) + 0.1;
  };
  const bool clear = room(lj.index(), static_cast<std::size_t>(kj)) && room(li.index(), static_cast<std::size_t>(ki));
  if (!clear || !fits(oi, static_cast<std::size_t>(ki)) || !fits(oj, static_cast<std::size_t>(kj))) {
    oi[static_cast<std::size_t>(ki)] = i;
    oj[static_cast<std::size_t>(kj)] = j;
    veh_.lane[n] = li;
    veh_.lane[o] = lj;
    update_wall(i);
    update_wall(j);
    return false;
  }
  veh_.last_lane_change[n] = veh_.last_lane_change[o] = ctx_.step;
  lane_changes_ += 2;
  return true;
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
  const Ahead lead_after = ahead_at(to, x_t, i, ahead, wall_on(i, to));
  const bool forced = mandatory && static_cast<double>(veh_.standing[n]) * ctx_.dt >= cfg_.lane_change.force_after;
  if (!(lead_after.gap > 0.0)) {
    if (forced) request_room(to, x_t - len);
    return mandatory && lead_after.leader.valid() && try_swap(i, lead_after.leader);
  }
  VehicleId follower;
  Ahead follower_now;
  double follower_gap = kNoGap;
  double follower_limit = tl.speed_limit;
  if (ahead < order_t.size()) {
    follower = order_t[ahead];
    follower_gap = x_t - len - veh_.x[follower.index()];
    follower_now = ahead_at(to, veh_.x[follower.index()], follower, ahead, veh_.wall[follower.index()]);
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
  if (follower.valid() && !(follower_gap > 0.0)) {
    if (forced) request_room(to, x_t - len);
    return mandatory && ahead < order_t.size() && try_swap(i, follower);
  }
  // Kinematic safety, whatever the models expect of each other (a CAH follower trusts its
  // leader to keep going): each of the changer and its new follower can stop behind the
  // vehicle ahead of it at its emergency deceleration if that one brakes as hard.
  constexpr double kSafetyMargin = 0.5;  // m
  auto can_stop_behind = [&](VehicleId back, double v_front, double gap) {
    const double v = veh_.v[back.index()];
    return gap >= (v * v - v_front * v_front) / (2.0 * class_b_max_[veh_.cls[back.index()].index()]) + kSafetyMargin;
  };
  const double v_lead = lead_after.leader.valid() ? veh_.v[lead_after.leader.index()] : 0.0;
  if (lead_after.gap != kNoGap && !can_stop_behind(i, v_lead, lead_after.gap)) return false;
  if (follower.valid() && !can_stop_behind(follower, veh_.v[n], follower_gap)) {
    if (forced) request_room(to, x_t - len);
    return false;
  }

  // MOBIL (model/lane_change/mobil.hpp): first the accelerations as they are now
  LaneChangeAccels acc;
  const Ahead lead_now = nearest_ahead(cur.index(), k);
  acc.self_now = accel_behind(i, lead_now, lane.speed_limit);
  acc.self_after = accel_behind(i, lead_after, tl.speed_limit);
  if (follower.valid()) acc.new_follower_now = accel_behind(follower, follower_now, follower_limit);
  const auto& order = lane_order_[cur.index()];
  const VehicleId o = k + 1 < order.size() ? order[k + 1] : VehicleId();
  if (o.valid()) acc.old_follower_now = accel_behind(o, {i, x - len - veh_.x[o.index()]}, lane.speed_limit);
  const MobilParams& mp = cfg_.lane_change.mobil;
  if (!mandatory) {
    // A discretionary change whose incentive stays <= 0 even if both followers were to reach
    // the highest acceleration any model gives is rejected before the rest is evaluated.
    const double best_gain = (follower.valid() ? std::max(0.0, max_a_max_ - acc.new_follower_now) : 0.0) +
                             (o.valid() ? std::max(0.0, max_a_max_ - acc.old_follower_now) : 0.0);
    if (!(acc.self_after - acc.self_now + mp.politeness * best_gain - mp.threshold > 0.0)) return false;
  }
  if (follower.valid()) acc.new_follower_after = accel_behind(follower, {i, follower_gap}, follower_limit);
  if (o.valid()) {
    const double x_o = veh_.x[o.index()];
    const Ahead o_after = lead_now.gap == kNoGap ? Ahead{} : Ahead{lead_now.leader, lead_now.gap + x - x_o};
    acc.old_follower_after = accel_behind(o, o_after, lane.speed_limit);
  }
  MobilParams p = mp;
  if (mandatory) p.b_safe = cfg_.lane_change.b_safe_mandatory;
  // A vehicle that has stood at the end of its lane for `force_after` takes any gap the new
  // follower can still stop behind at its comfortable deceleration b (drivers let it in).
  bool follower_can_stop = true;
  if (follower.valid()) {
    const double v_f = veh_.v[follower.index()];
    constexpr double kMargin = 0.5;  // m
    follower_can_stop = follower_gap > v_f * v_f / (2.0 * class_b_[veh_.cls[follower.index()].index()]) + kMargin;
  }
  if (!(forced && follower_can_stop) && !mobil_safe(p, acc)) {
    if (forced) request_room(to, x_t - len);
    return false;
  }
  if (!mandatory && !(mobil_advantage(p, acc) > 0.0)) return false;

  // apply: the vehicle moves sideways to the same relative position
  auto& from_order = lane_order_[cur.index()];
  from_order.erase(from_order.begin() + static_cast<std::ptrdiff_t>(k));
  order_t.insert(order_t.begin() + static_cast<std::ptrdiff_t>(ahead), i);
  veh_.x_prev[n] += x_t - x;
  veh_.x[n] = x_t;
  veh_.lane[n] = to;
  update_wall(i);
  veh_.last_lane_change[n] = ctx_.step;
  ++lane_changes_;
  return true;
}

}  // namespace psim
