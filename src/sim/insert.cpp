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
LaneId best_lane(const SimModel& m, const VehicleTable& veh, const LaneState& lanes, const Departure& d,
                 std::int32_t entry) {
  // the route's first link is the entry point (insert_departures): a link of one lane needs no
  // look at the route's plan (a city's waiting vehicles are tried every step)
  const Link& link = m.net.links[static_cast<std::size_t>(entry) - m.net.lanes.size()];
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
                   std::int32_t entry, RandomStream& draw) {
  if (d.lane_choice == DepartLane::kBest) return best_lane(m, veh, lanes, d, entry);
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
// gap plus its secure gap should the new one brake at its b (its decel, which the followers'
// models count on, as SUMO's insertion does: docs/engine.md, "Insertion").
bool keeps_secure_gap(const SimModel& m, const VehicleTable& veh, VehicleId j, double gap, double v,
                      const ClassProfile& k) {
  const ClassProfile& kj = m.of(veh.cls[j.index()]);
  return gap >= kj.g_min + secure_gap(kj, veh.v[j.index()], v, k.b);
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

// Whether the vehicle may enter `lane` now as `d` says: where (its front) and at what speed.
bool try_position(const SimModel& m, const Departure& d, const VehicleTable& veh, const LaneState& lanes, LaneId lane,
                  RandomStream& draw, EntrySpot& spot) {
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
    spot = {lane, x, v};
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
      const double x = veh.x[j] + kj.g_min + secure_gap(kj, veh.v[j], v, k.b) + cls.length + kPositionEps;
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
          veh.x[j] - veh.length[j] - k.g_min - secure_gap(k, v, veh.v[j], m.of(veh.cls[j]).b) - kPositionEps;
      return x >= 0.0 && enter_at(x);
    }
  }
  return false;
}

// Attempt `attempt` of `d`, at entry point `entry` (its random draws are that attempt's stream):
// whether it may enter, and where.
bool try_insert(const SimModel& m, const Departure& d, std::int32_t entry, std::uint32_t attempt,
                const VehicleTable& veh, const LaneState& lanes, EntrySpot& spot) {
  RandomStream draw(d.draw_key ^ mix64(attempt));
  const LaneId lane = d.lane.valid() ? d.lane : choose_lane(m, veh, lanes, d, entry, draw);
  return lane.valid() && try_position(m, d, veh, lanes, lane, draw, spot);
}

// Puts the vehicle of `d` where its try found room.
void enter(const SimModel& m, const StepContext& ctx, const Departure& d, const EntrySpot& spot, VehicleTable& veh,
           LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& stopping) {
  const VehicleId id = place_vehicle(m, ctx, veh, lanes, platoons, d.cls, spot.lane, spot.x, spot.v, d.route);
  veh.trip[id.index()] = d.trip;
  if (!d.stops.empty()) {
    veh.stop_list[id.index()] = d.stops;
    veh.next_stop[id.index()] = 0;
    stopping.push_back(id);
  }
  veh.speed_factor[id.index()] = d.speed_factor;
  veh.planned_depart[id.index()] = d.step;
}

// A vehicle put on `lane` changes what a try reads at these entry points: the lane's own and
// its link's, and those of the lanes it leads into, over one junction lane (entry_speed looks
// for the vehicle behind there, and choose_lane at every lane of the first link).
void mark_touched(const SimModel& m, InsertionQueue& q, LaneId lane) {
  auto mark = [&](LaneId l) {
    for (const std::size_t e : {l.index(), m.net.lanes.size() + m.net.lane(l).link.index()})
      if (!q.touched[e]) q.touched[e] = 1, q.touched_list.push_back(static_cast<std::int32_t>(e));
  };
  mark(lane);
  for (ConnectionId c : m.net.lane(lane).out) {
    const LaneId next = m.net.connection(c).to;
    mark(next);
    if (m.junction_lane[next.index()])
      for (ConnectionId c2 : m.net.lane(next).out) mark(m.net.connection(c2).to);
  }
}

// With threads and many waiting, the first departure at each entry point is tried dry on the
// part of the lanes its entry lies in (by the last cut, so that each thread mostly reads what
// it wrote), against the state at the phase's start. A try there gives what it gives
// in the serial loop (a refusal, or the same place and speed), unless a vehicle put in before
// it changed what it reads (mark_touched); so the loop takes that result instead of trying
// again, and every result is the one a serial loop gives, for any number of threads. (The
// waiting departures are not written while they wait: their entry points and attempts are kept
// beside them, so that the other thread's reads of them stay in its cache.)
void try_dry(const SimModel& m, const VehicleTable& veh, const LaneState& lanes, const LaneParts& parts,
             std::size_t dry_from, InsertionQueue& q, Workers& workers) {
  q.firsts.clear();
  for (std::size_t k = 0; k < q.waiting.size(); ++k) {
    if (q.entry[k] < 0) continue;
    char& seen = q.blocked[static_cast<std::size_t>(q.entry[k])];
    if (!seen) seen = 1, q.firsts.push_back(k);
  }
  for (std::size_t k : q.firsts) q.blocked[static_cast<std::size_t>(q.entry[k])] = 0;
  if (q.firsts.size() < dry_from) return;
  // the firsts by part, each part's in order
  const std::size_t count = static_cast<std::size_t>(parts.count);
  const auto inner = parts.bounds.begin() + 1;  // the bounds between parts
  auto part_of = [&](std::int32_t entry) {
    const std::size_t e = static_cast<std::size_t>(entry);
    const LaneId lane = e < m.net.lanes.size() ? LaneId(entry) : m.net.links[e - m.net.lanes.size()].lanes.front();
    return static_cast<std::size_t>(
        std::upper_bound(inner, inner + static_cast<std::ptrdiff_t>(count - 1), lane.index()) - inner);
  };
  q.part_first.assign(count + 1, 0);
  q.part_of.resize(q.firsts.size());
  for (std::size_t f = 0; f < q.firsts.size(); ++f) ++q.part_first[(q.part_of[f] = part_of(q.entry[q.firsts[f]])) + 1];
  for (std::size_t p = 0; p < count; ++p) q.part_first[p + 1] += q.part_first[p];
  q.by_part.resize(q.firsts.size());
  q.next_of_part.assign(q.part_first.begin(), q.part_first.end() - 1);
  for (std::size_t f = 0; f < q.firsts.size(); ++f) q.by_part[q.next_of_part[q.part_of[f]]++] = q.firsts[f];
  q.dry.assign(q.waiting.size(), InsertionQueue::kNotDry);
  if (q.dry_spot.size() < q.waiting.size()) q.dry_spot.resize(q.waiting.size());
  workers.run([&](int part) {
    const std::size_t p = static_cast<std::size_t>(part);
    if (p >= count) return;
    for (std::size_t f = q.part_first[p]; f < q.part_first[p + 1]; ++f) {
      const std::size_t k = q.by_part[f];
      q.dry[k] = try_insert(m, q.waiting[k], q.entry[k], q.attempts[k], veh, lanes, q.dry_spot[k])
                     ? InsertionQueue::kDryFound
                     : InsertionQueue::kDryRefused;
    }
  });
}

}  // namespace

void insert_departures(const SimModel& m, const StepContext& ctx, InsertionQueue& q, VehicleTable& veh,
                       LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& stopping, Counters& counters,
                       const LaneParts& parts, std::size_t dry_from, Workers& workers) {
  // the ones already waiting first, then those due now, each in order, with their entry point
  const std::size_t first_due_now = q.waiting.size();
  while (q.next_pending < q.pending.size() && q.pending[q.next_pending].step <= ctx.step) {
    const Departure& d = q.waiting.emplace_back(std::move(q.pending[q.next_pending++]));
    q.entry.push_back(d.lane.valid() ? d.lane.value
                                     : static_cast<std::int32_t>(m.net.lanes.size()) +
                                           m.routes.route(d.route).links.front().value);
    q.attempts.push_back(0);
  }
  if (q.next_pending == q.pending.size() && q.next_pending > 0) {
    q.pending.clear();
    q.next_pending = 0;
  }
  if (q.still_waiting() == 0) return;
  // entry points that refused a vehicle this step (per lane, or per first link); the flags
  // are kept between steps and cleared behind use
  q.blocked.resize(m.net.lanes.size() + m.net.links.size(), 0);
  q.dry.clear();
  if (workers.size() > 1 && parts.count > 1 && q.still_waiting() >= dry_from) {
    q.touched.resize(q.blocked.size(), 0);
    try_dry(m, veh, lanes, parts, dry_from, q, workers);
  }
  const bool dry = !q.dry.empty();
  EntrySpot spot;
  for (std::size_t k = 0; k < q.waiting.size(); ++k) {
    const std::int32_t e = q.entry[k];
    if (e < 0) continue;
    char& blocked = q.blocked[static_cast<std::size_t>(e)];
    if (!blocked) {
      // a dry try's result stands where nothing it read has changed (the attempt was its)
      const bool dry_stands = dry && q.dry[k] != InsertionQueue::kNotDry && !q.touched[static_cast<std::size_t>(e)];
      const bool found = dry_stands ? q.dry[k] == InsertionQueue::kDryFound
                                    : try_insert(m, q.waiting[k], e, q.attempts[k], veh, lanes, spot);
      ++q.attempts[k];
      if (found) {
        enter(m, ctx, q.waiting[k], dry_stands ? q.dry_spot[k] : spot, veh, lanes, platoons, stopping);
        q.entry[k] = -1;
        ++q.entered;
        if (dry) mark_touched(m, q, veh.lane.back());
        continue;
      }
    }
    if (k >= first_due_now && q.waiting[k].step == ctx.step) ++counters.delayed_insertions;
    blocked = 1;
  }
  for (const std::int32_t e : q.entry)
    if (e >= 0) q.blocked[static_cast<std::size_t>(e)] = 0;
  for (const std::int32_t e : q.touched_list) q.touched[static_cast<std::size_t>(e)] = 0;
  q.touched_list.clear();
  // those that entered leave the list once they are a quarter of it
  if (q.entered * 4 < q.waiting.size()) return;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < q.waiting.size(); ++k) {
    if (q.entry[k] < 0) continue;
    if (kept != k) {
      q.waiting[kept] = std::move(q.waiting[k]);
      q.entry[kept] = q.entry[k];
      q.attempts[kept] = q.attempts[k];
    }
    ++kept;
  }
  q.waiting.resize(kept);
  q.entry.resize(kept);
  q.attempts.resize(kept);
  q.entered = 0;
}

}  // namespace psim
