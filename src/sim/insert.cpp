// Phase 1, insertion (docs/engine.md, "Insertion"): every vehicle whose departure step has
// come enters if its entry point is free, else it waits and is counted as delayed.
// Policy, first come first served per entry lane (per origin link when the lane is chosen):
//   lane   the given one, or on the route's first link the best, the least occupied or a
//          random lane (sim/departure.hpp);
//   place  the tail at the lane start, a given or random position, the first free gap, or
//          behind the last vehicle;
//   speed  a given one, kept, or the fastest up to the desired speed that the vehicle ahead
//          allows (entry_speed); the vehicle behind, on the entry lane or on a way into it,
//          keeps its secure gap. The vehicle ahead is looked for on the entry lane only.
#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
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
  veh.update[id.index()] = m.profile[cls.index()].update;  // until its first leaders phase says which model it uses
  lead_own_platoon(m, ctx, veh, platoons, id);
  veh.next_lane_change_check[id.index()] = ctx.step + veh.key[id.index()] % m.lc_every;
  settle_on_lane(m, veh, id);
  insert_sorted(lanes, veh, lane, id);
  return id;
}

namespace {

constexpr int kRandomFreeTries = 10;  // random positions before a free one (SUMO's random_free)
constexpr double kPositionEps = 0.1;  // m, kept clear between a found gap's ends

// The best lane of the route's first link: the lane that continues farthest on the route,
// and among those the one with the most room at its start. As in SUMO, lanes that go on to the
// route's end continue equally far, whatever their junction lanes' lengths, and so do lanes
// that go on for 3000 m or more.
LaneId best_lane(const SimModel& m, const VehicleTable& veh, const LaneState& lanes, const Departure& d) {
  // the route's first link is the entry point (insert_departures): a link of one lane needs no
  // look at the route's plan (a city's waiting vehicles are tried every step)
  const Link& link = m.net.links[static_cast<std::size_t>(d.entry) - m.net.lanes.size()];
  if (link.lanes.size() == 1) return link.lanes.front();
  const auto first = m.routes.plan(d.route).at(0);
  LaneId lane;
  double best_run = -1.0, best_room = -1.0;
  constexpr double kFarEnough = 3000.0;  // m (SUMO's look-ahead for the best lanes)
  for (std::size_t q = 0; q < link.lanes.size(); ++q) {
    const auto& order = lanes.order[link.lanes[q].index()];
    const double room = order.empty() ? m.net.lane(link.lanes[q]).length
                                      : veh.x[order.back().index()] - veh.length[order.back().index()];
    const bool to_the_end = first[q].cross == 0 && first[q].run >= 0.0;  // (a closed lane's run is negative)
    const double run = to_the_end ? kFarEnough : std::min(first[q].run, kFarEnough);
    constexpr double kSameRun = 1.0;  // m
    if (run > best_run + kSameRun || (run > best_run - kSameRun && room > best_room)) {
      best_run = std::max(best_run, run);
      best_room = room;
      lane = link.lanes[q];
    }
  }
  return lane;
}

// The lane chosen as `d.lane_choice` says (d.lane not given); invalid if none allows the class.
LaneId choose_lane(const SimModel& m, const VehicleTable& veh, const LaneState& lanes, const Departure& d,
                   RandomStream& draw) {
  if (d.lane_choice == DepartLane::kBest) return best_lane(m, veh, lanes, d);
  const Route& route = m.routes.route(d.route);
  std::vector<LaneId> allowed;
  for (LaneId l : m.net.link(route.links.front()).lanes)
    if (m.net.lane(l).allow & route.vclass) allowed.push_back(l);
  if (allowed.empty()) return LaneId();
  if (d.lane_choice == DepartLane::kRandom)
    return allowed[std::min(allowed.size() - 1, static_cast<std::size_t>(draw.uniform() * allowed.size()))];
  // kFree: the least occupied, by the share of its length taken by vehicles and their minimal gaps
  LaneId lane;
  double least = 0.0;
  for (LaneId l : allowed) {
    double taken = 0.0;
    for (VehicleId j : lanes.of(l)) taken += veh.length[j.index()] + m.of(veh.cls[j.index()]).g_min;
    const double share = taken / m.net.lane(l).length;
    if (!lane.valid() || share < least) {
      lane = l;
      least = share;
    }
  }
  return lane;
}

// The gap a vehicle at speed v needs behind a leader at v_l that brakes at b_l: the distance
// travelled in one headway plus the difference of the braking distances (SUMO's secure gap).
double secure_gap(const ClassProfile& k, double v, double v_l, double b_l) {
  return std::max(0.0, v * k.tau + v * v / (2.0 * k.b) - v_l * v_l / (2.0 * b_l));
}

// Whether vehicle j, `gap` behind a new vehicle of profile k entering at v, keeps its minimal
// gap plus its secure gap should the new one brake at its b_max.
bool keeps_secure_gap(const SimModel& m, const VehicleTable& veh, VehicleId j, double gap, double v,
                      const ClassProfile& k) {
  const ClassProfile& kj = m.of(veh.cls[j.index()]);
  return gap >= kj.g_min + secure_gap(kj, veh.v[j.index()], v, k.b_max);
}

}  // namespace

// The speed at which the vehicle may enter `lane` with its front at x, or < 0 when it may not
// (also for a teleported vehicle's re-entry, sim/teleport.cpp):
//   ahead   adapted (`adapt`): the fastest up to `want` from which braking at b stops g_min
//           behind the vehicle ahead, v = sqrt(v_l^2 + 2 b (g - g_min)); else `want` if the gap
//           is at least g_min + want tau;
//   behind  the vehicle behind, on the lane or on a way into it, keeps its secure gap plus
//           its g_min;
//   inside  a vehicle that enters inside the lane (`inside`) and adapts its speed can stop
//           at b before the lane's end, which it cannot see beyond.
double entry_speed(const SimModel& m, const VehicleTable& veh, const LaneState& lanes, ClassId cls, LaneId lane,
                   double x, double want, bool adapt, bool inside) {
  const ClassProfile& k = m.of(cls);
  const double length = m.classes[cls].length;
  const auto& order = lanes.of(lane);
  std::size_t ahead = order.size();
  while (ahead > 0 && veh.x[order[ahead - 1].index()] < x) --ahead;
  double v = want;
  if (ahead > 0) {
    const VehicleId j = order[ahead - 1];
    const double gap = veh.x[j.index()] - veh.length[j.index()] - x;
    if (!adapt) {
      if (gap < k.g_min + want * k.tau) return -1.0;
    } else {
      if (gap < k.g_min) return -1.0;
      const double v_l = veh.v[j.index()];
      v = std::min(v, std::sqrt(v_l * v_l + 2.0 * k.b * (gap - k.g_min)));
    }
  }
  if (adapt && inside) v = std::min(v, std::sqrt(2.0 * k.b * std::max(0.0, m.net.lane(lane).length - x)));
  if (ahead < order.size()) return keeps_secure_gap(m, veh, order[ahead], x - length - veh.x[order[ahead].index()], v, k)
                                      ? v
                                      : -1.0;
  // no vehicle behind on the lane: the nearest one on each way into it, on the junction lane
  // before it or, when that is empty, on the lane before that if it takes this way
  const double tail = x - length;
  auto clear_behind = [&](LaneId from, ConnectionId into, double before) {
    const auto& on = lanes.of(from);
    if (on.empty()) return true;
    const VehicleId j = on.front();
    bool leaves = false;
    // a junction lane has one way out
    if (!m.junction_lane[from.index()] && next_connection(m, veh, j, from, veh.route_pos[j.index()], &leaves) != into)
      return true;
    return keeps_secure_gap(m, veh, j, before + m.net.lane(from).length - veh.x[j.index()], v, k);
  };
  for (ConnectionId ci : m.net.lane(lane).in) {
    const LaneId from = m.net.connection(ci).from;
    if (!clear_behind(from, ci, tail)) return -1.0;
    if (!lanes.of(from).empty() || !m.junction_lane[from.index()]) continue;
    for (ConnectionId outer : m.net.lane(from).in)
      if (!clear_behind(m.net.connection(outer).from, outer, tail + m.net.lane(from).length)) return -1.0;
  }
  return v;
}

namespace {

// Places the vehicle as `d` says on `lane` if it may enter there now; false if not.
bool try_position(const SimModel& m, const StepContext& ctx, const Departure& d, VehicleTable& veh, LaneState& lanes,
                  PlatoonData& platoons, std::vector<VehicleId>& stopping, LaneId lane, RandomStream& draw) {
  const VehicleClass& cls = m.classes[d.cls];
  const ClassProfile& k = m.of(d.cls);
  const Lane& l = m.net.lane(lane);
  // the speed asked for, and whether it adapts to the vehicle ahead
  const double desired = std::min(l.speed_limit * d.speed_factor, k.v_max);
  double want = desired;
  bool adapt = true;
  switch (d.speed) {
    case DepartSpeed::kMax: break;
    case DepartSpeed::kRandom: want = draw.uniform() * desired; break;
    case DepartSpeed::kGiven: want = d.v, adapt = false; break;
    case DepartSpeed::kDesired: adapt = false; break;
    case DepartSpeed::kSpeedLimit: want = std::min(l.speed_limit, k.v_max), adapt = false; break;
  }
  const double base = std::min(cls.length, l.length);
  auto enter_at = [&](double x) {
    const double v = entry_speed(m, veh, lanes, d.cls, lane, x, want, adapt, d.pos != DepartPos::kBase);
    if (v < 0.0) return false;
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
  };
  // the first gap from the lane start that fits the vehicle: behind the last one, then in
  // front of each vehicle, upstream first, where that one keeps its secure gap
  auto enter_free = [&]() {
    if (enter_at(base)) return true;
    const auto& order = lanes.of(lane);
    for (std::size_t r = order.size(); r-- > 0;) {
      const std::size_t j = order[r].index();
      const ClassProfile& kj = m.of(veh.cls[j]);
      const double v = adapt && r > 0 ? std::min(want, veh.v[order[r - 1].index()]) : want;
      const double x = veh.x[j] + kj.g_min + secure_gap(kj, veh.v[j], v, k.b_max) + cls.length + kPositionEps;
      if (x > l.length) break;
      if (enter_at(x)) return true;
    }
    return false;
  };
  switch (d.pos) {
    case DepartPos::kBase: return enter_at(base);
    case DepartPos::kGiven: return enter_at(std::clamp(d.x < 0.0 ? d.x + l.length : d.x, 0.0, l.length));
    case DepartPos::kRandom: return enter_at(draw.uniform() * l.length);
    case DepartPos::kFree: return enter_free();
    case DepartPos::kRandomFree:
      for (int t = 0; t < kRandomFreeTries; ++t)
        if (enter_at(draw.uniform() * l.length)) return true;
      return enter_free();
    case DepartPos::kLast: {
      const auto& order = lanes.of(lane);
      if (order.empty()) return enter_at(l.length - kPositionEps);
      const std::size_t j = order.back().index();
      const double v = adapt ? std::min(want, veh.v[j]) : want;
      const double x =
          veh.x[j] - veh.length[j] - k.g_min - secure_gap(k, v, veh.v[j], m.of(veh.cls[j]).b_max) - kPositionEps;
      return x >= 0.0 && enter_at(x);
    }
  }
  return false;
}

bool try_insert(const SimModel& m, const StepContext& ctx, Departure& d, VehicleTable& veh, LaneState& lanes,
                PlatoonData& platoons, std::vector<VehicleId>& stopping) {
  RandomStream draw(d.draw_key ^ mix64(d.attempts++));
  const LaneId lane = d.lane.valid() ? d.lane : choose_lane(m, veh, lanes, d, draw);
  return lane.valid() && try_position(m, ctx, d, veh, lanes, platoons, stopping, lane, draw);
}

}  // namespace

void insert_departures(const SimModel& m, const StepContext& ctx, InsertionQueue& q, VehicleTable& veh,
                       LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& stopping, Counters& counters) {
  // the ones already waiting first, then those due now, each in order, with their entry point
  while (q.next_pending < q.pending.size() && q.pending[q.next_pending].step <= ctx.step) {
    Departure& d = q.waiting.emplace_back(std::move(q.pending[q.next_pending++]));
    d.entry = d.lane.valid() ? d.lane.value
                             : static_cast<std::int32_t>(m.net.lanes.size()) + m.routes.route(d.route).links.front().value;
  }
  if (q.next_pending == q.pending.size() && q.next_pending > 0) {
    q.pending.clear();
    q.next_pending = 0;
  }
  if (q.waiting.empty()) return;
  // entry points that refused a vehicle this step (per lane, or per first link); the flags
  // are kept between steps and cleared behind use
  q.blocked.resize(m.net.lanes.size() + m.net.links.size(), 0);
  auto flag = [&](const Departure& d) -> char& { return q.blocked[static_cast<std::size_t>(d.entry)]; };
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
