// Phase "insert" (issue 4, "insertion at origins"): every vehicle whose departure step has
// come enters if its entry point is free, else it waits and is counted as delayed.
// Policy, first come first served per entry lane (per origin link when the lane is chosen):
//   lane   the given one, or on the route's first link the lane that continues farthest on
//          the route, and among those the one with the most room at its start;
//   place  the given position, or the front at the vehicle's length (the tail at the start);
//   speed  the given one if the vehicle ahead is at least g_min + v tau away, or else the
//          fastest up to the speed limit from which braking at b stops behind the vehicle
//          ahead: v = min(v_limit, v_max, sqrt(v_l^2 + 2 b (g - g_min)));
//   room   the vehicle behind must be at least g_min behind the new tail.
// Only vehicles on the entry lane are considered (origins start at the network's edge).
#include <algorithm>
#include <cmath>

#include "sim/world.hpp"

namespace psim {

bool World::try_insert(const Departure& d) {
  const VehicleClass& cls = classes_[d.cls];
  const Kinematics k = kinematics(cls.model);
  LaneId lane = d.lane;
  if (!lane.valid()) {
    // the best lane of the route's first link
    const auto& first = plans_[d.route.index()].at.front();
    const Link& link = net_.link(routes_[d.route.index()].links.front());
    double best_run = -1.0, best_room = -1.0;
    for (std::size_t q = 0; q < link.lanes.size(); ++q) {
      const auto& order = lane_order_[link.lanes[q].index()];
      const double room = order.empty() ? net_.lane(link.lanes[q]).length
                                        : veh_.x[order.back().index()] - veh_.length[order.back().index()];
      constexpr double kSameRun = 1.0;  // m
      if (first[q].run > best_run + kSameRun || (first[q].run > best_run - kSameRun && room > best_room)) {
        best_run = std::max(best_run, first[q].run);
        best_room = room;
        lane = link.lanes[q];
      }
    }
  }
  const Lane& l = net_.lane(lane);
  const double x = d.x >= 0.0 ? d.x : std::min(cls.length, l.length);
  // the vehicles ahead of and behind the entry point
  const auto& order = lane_order_[lane.index()];
  std::size_t ahead = order.size();
  while (ahead > 0 && veh_.x[order[ahead - 1].index()] < x) --ahead;
  double v = d.v;
  if (ahead > 0) {
    const VehicleId j = order[ahead - 1];
    const double gap = veh_.x[j.index()] - veh_.length[j.index()] - x;
    if (d.v >= 0.0) {
      if (gap < k.g_min + d.v * k.tau) return false;
    } else {
      if (gap < k.g_min) return false;
      const double v_l = veh_.v[j.index()];
      v = std::sqrt(v_l * v_l + 2.0 * k.b * (gap - k.g_min));
    }
  } else if (d.v < 0.0) {
    v = l.speed_limit * d.speed_factor;
  }
  if (d.v < 0.0) v = std::min({v, l.speed_limit * d.speed_factor, k.v_max});
  if (ahead < order.size()) {
    const VehicleId j = order[ahead];
    if (x - cls.length - veh_.x[j.index()] < k.g_min) return false;
  }
  const VehicleId id = add_vehicle(d.cls, lane, x, v, d.route);
  veh_.trip[id.index()] = d.trip;
  if (!d.stops.empty()) {
    stops_[id.index()] = d.stops;
    veh_.next_stop[id.index()] = 0;
    stopping_.push_back(id);
  }
  veh_.speed_factor[id.index()] = d.speed_factor;
  veh_.planned_depart[id.index()] = d.step;
  return true;
}

void World::insert_departures() {
  // the ones already waiting first, then those due now, each in order
  while (next_pending_ < pending_.size() && pending_[next_pending_].step <= ctx_.step)
    waiting_.push_back(std::move(pending_[next_pending_++]));
  if (next_pending_ == pending_.size() && next_pending_ > 0) {
    pending_.clear();
    next_pending_ = 0;
  }
  if (waiting_.empty()) return;
  // entry points that refused a vehicle this step (per lane, or per first link); the flags
  // are kept between steps and cleared behind use
  lane_blocked_.resize(net_.lanes.size(), 0);
  link_blocked_.resize(net_.links.size(), 0);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < waiting_.size(); ++k) {
    Departure& d = waiting_[k];
    char* blocked = d.lane.valid() ? &lane_blocked_[d.lane.index()]
                                   : &link_blocked_[routes_[d.route.index()].links.front().index()];
    if (!*blocked && try_insert(d)) continue;
    if (d.step == ctx_.step) ++delayed_insertions_;
    *blocked = 1;
    if (kept != k) waiting_[kept] = std::move(d);
    ++kept;
  }
  waiting_.resize(kept);
  for (const Departure& d : waiting_) {
    if (d.lane.valid()) lane_blocked_[d.lane.index()] = 0;
    else link_blocked_[routes_[d.route.index()].links.front().index()] = 0;
  }
}

}  // namespace psim
