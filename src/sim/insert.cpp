// Phase 1, insertion (docs/scenarios.md, "Insertion"): every vehicle whose departure step has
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

#include "sim/phases.hpp"
#include "sim/road.hpp"

namespace psim {

void insert_sorted(LaneState& lanes, const VehicleTable& veh, LaneId lane, VehicleId i) {
  auto& order = lanes.order[lane.index()];
  order.push_back(i);
  // bubble towards the front while the vehicle ahead in the list is behind it
  for (std::size_t k = order.size() - 1; k > 0 && veh.x[order[k - 1].index()] < veh.x[i.index()]; --k)
    std::swap(order[k - 1], order[k]);
}

void lead_own_platoon(const SimModel& m, const StepContext& ctx, VehicleTable& veh, PlatoonData& platoons,
                      VehicleId i) {
  const std::size_t n = i.index();
  if (!m.classes[veh.cls[n]].cooperative || !m.cfg.platoons.enabled) return;
  veh.plat_id[n] = static_cast<std::int32_t>(platoons.platoons.size());
  veh.plat_state[n] = PlatoonState::kStandalone;
  veh.plat_since[n] = ctx.step;
  platoons.live.push_back(veh.plat_id[n]);
  platoons.platoons.push_back({{i}});
}

VehicleId place_vehicle(const SimModel& m, const StepContext& ctx, VehicleTable& veh, LaneState& lanes,
                        PlatoonData& platoons, ClassId cls, LaneId lane, double x, double v, RouteId route) {
  const VehicleId id = veh.push(cls, lane, x, v, m.classes[cls].length, ctx.step);
  veh.route[id.index()] = route;
  lead_own_platoon(m, ctx, veh, platoons, id);
  veh.next_lane_change_check[id.index()] = ctx.step + id.value % m.lc_every;
  veh.wall[id.index()] = wall_on(m, veh, id, lane);
  insert_sorted(lanes, veh, lane, id);
  return id;
}

namespace {

bool try_insert(const SimModel& m, const StepContext& ctx, const Departure& d, VehicleTable& veh, LaneState& lanes,
                PlatoonData& platoons, std::vector<VehicleId>& stopping) {
  const VehicleClass& cls = m.classes[d.cls];
  const ClassProfile& k = m.of(d.cls);
  LaneId lane = d.lane;
  if (!lane.valid()) {
    // the best lane of the route's first link
    const auto& first = m.plans[d.route.index()].at.front();
    const Link& link = m.net.link(m.routes[d.route.index()].links.front());
    double best_run = -1.0, best_room = -1.0;
    for (std::size_t q = 0; q < link.lanes.size(); ++q) {
      const auto& order = lanes.order[link.lanes[q].index()];
      const double room = order.empty() ? m.net.lane(link.lanes[q]).length
                                        : veh.x[order.back().index()] - veh.length[order.back().index()];
      constexpr double kSameRun = 1.0;  // m
      if (first[q].run > best_run + kSameRun || (first[q].run > best_run - kSameRun && room > best_room)) {
        best_run = std::max(best_run, first[q].run);
        best_room = room;
        lane = link.lanes[q];
      }
    }
  }
  const Lane& l = m.net.lane(lane);
  const double x = d.x >= 0.0 ? d.x : std::min(cls.length, l.length);
  // the vehicles ahead of and behind the entry point
  const auto& order = lanes.order[lane.index()];
  std::size_t ahead = order.size();
  while (ahead > 0 && veh.x[order[ahead - 1].index()] < x) --ahead;
  double v = d.v;
  if (ahead > 0) {
    const VehicleId j = order[ahead - 1];
    const double gap = veh.x[j.index()] - veh.length[j.index()] - x;
    if (d.v >= 0.0) {
      if (gap < k.g_min + d.v * k.tau) return false;
    } else {
      if (gap < k.g_min) return false;
      const double v_l = veh.v[j.index()];
      v = std::sqrt(v_l * v_l + 2.0 * k.b * (gap - k.g_min));
    }
  } else if (d.v < 0.0) {
    v = l.speed_limit * d.speed_factor;
  }
  if (d.v < 0.0) v = std::min({v, l.speed_limit * d.speed_factor, k.v_max});
  if (ahead < order.size()) {
    const VehicleId j = order[ahead];
    if (x - cls.length - veh.x[j.index()] < k.g_min) return false;
  }
  const VehicleId id = place_vehicle(m, ctx, veh, lanes, platoons, d.cls, lane, x, v, d.route);
  veh.trip[id.index()] = d.trip;
  if (!d.stops.empty()) {
    veh.stop_list[id.index()] = d.stops;
    veh.next_stop[id.index()] = 0;
    stopping.push_back(id);
  }
  veh.speed_factor[id.index()] = d.speed_factor;
  veh.planned_depart[id.index()] = d.step;
  return true;
}

}  // namespace

void insert_departures(const SimModel& m, const StepContext& ctx, InsertionQueue& q, VehicleTable& veh,
                       LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& stopping, Counters& counters) {
  // the ones already waiting first, then those due now, each in order
  while (q.next_pending < q.pending.size() && q.pending[q.next_pending].step <= ctx.step)
    q.waiting.push_back(std::move(q.pending[q.next_pending++]));
  if (q.next_pending == q.pending.size() && q.next_pending > 0) {
    q.pending.clear();
    q.next_pending = 0;
  }
  if (q.waiting.empty()) return;
  // entry points that refused a vehicle this step (per lane, or per first link); the flags
  // are kept between steps and cleared behind use
  q.lane_blocked.resize(m.net.lanes.size(), 0);
  q.link_blocked.resize(m.net.links.size(), 0);
  auto flag = [&](const Departure& d) -> char& {
    return d.lane.valid() ? q.lane_blocked[d.lane.index()]
                          : q.link_blocked[m.routes[d.route.index()].links.front().index()];
  };
  std::size_t kept = 0;
  for (std::size_t k = 0; k < q.waiting.size(); ++k) {
    Departure& d = q.waiting[k];
    char& blocked = flag(d);
    if (!blocked && try_insert(m, ctx, d, veh, lanes, platoons, stopping)) continue;
    if (d.step == ctx.step) ++counters.delayed_insertions;
    blocked = 1;
    if (kept != k) q.waiting[kept] = std::move(d);
    ++kept;
  }
  q.waiting.resize(kept);
  for (const Departure& d : q.waiting) flag(d) = 0;
}

}  // namespace psim
