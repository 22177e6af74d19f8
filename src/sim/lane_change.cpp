// Phase 3, lane changes (docs/scenarios.md, "Lane changes"): each vehicle on a multi-lane
// link considers a change every lc_every steps, staggered by its id (its first check is id
// mod lc_every steps after it enters) so that a share of them does so at each step.
//   mandatory     its lane leaves the route within min(best, mandatory_distance) of where it
//                 is (with distance_per_lane: within that times the lanes it would still have
//                 to cross there), where `best` is the farthest any lane of the link continues
//                 on the route (net/route.hpp): it moves one lane towards a lane that is kept as
//                 soon as that is safe
//                 (MOBIL's safety rule with the larger b_safe_mandatory; no incentive needed);
//   discretionary otherwise, to a neighbour lane that also continues far enough, when MOBIL's
//                 safety and incentive rules hold (model/lane_change/mobil.hpp), and not within
//                 `cooldown` of its last change. A platoon member that changes lanes splits
//                 its platoon (sim/platoons.hpp).
// A mandatory change that a moving vehicle beside it on the target lane blocks (its would-be
// leader or follower overlaps it, or leaves it no safe gap) may slow the changer down to fall
// in behind that vehicle (LaneChangeConfig::fall_behind_blocker; 5c in sim/phases.hpp), or,
// when it is urgent, the would-be follower down to let it in (LaneChangeConfig::followers_help).
// Changes are instantaneous and applied one at a time in lane order, so each decision sees
// the ones before it and no two vehicles take the same gap. A vehicle may change as soon as
// its front is on the lane, its tail still on the lane behind (as SUMO's; a lane may be
// shorter than a vehicle). A change needs room: the gaps to the new leader and to the new
// follower must be positive, and the follower may also be on a lane before the target lane
// (LaneChanger::follower_upstream).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

#include "core/diag.hpp"
#include "sim/phases.hpp"
#include "sim/situation.hpp"

namespace psim {

namespace {

// Whether lane changes count the room the vehicles take on the lanes ahead (taken_at_start)
bool counts_taken(const LaneChangeConfig& lc) { return lc.stay_near_best || lc.strategic_lookahead; }

constexpr int kMaxLanes = 20;  // per link: 16 lanes and 4 pocket lanes (net/build.cpp)

// How far each lane of the vehicle's link continues on its route from where it is.
struct LaneNeed {
  std::array<double, kMaxLanes> rem;  // per lane of the link: m it continues on the route from here
  int lanes = 0;
  std::array<bool, kMaxLanes> ok;   // per lane: it continues far enough to be kept (by the
                                    // strategic look-ahead: for the lanes lane_need looked at)
  int mandatory_target = -1;        // lane index to move to now, -1: no mandatory change
  int to_cross = 0;                 // lanes to cross to the nearest lane that is kept
};

// The lanes of a link that go on farthest along a vehicle's route (SUMO's best lanes; beyond
// 3000 m all do, as SUMO looks no farther), and how many lanes a lane is from the nearest of
// them (signed: + to the left; 0: it is one).
struct BestLanes {
  std::array<bool, kMaxLanes> is{};
  int lanes = 0;
  explicit BestLanes(const LaneNeed& need) : lanes(need.lanes) {
    constexpr double kFar = 3000.0, kSame = 1.0;  // m
    double best = -std::numeric_limits<double>::infinity();
    for (int q = 0; q < lanes; ++q) best = std::max(best, std::min(need.rem[static_cast<std::size_t>(q)], kFar));
    for (int q = 0; q < lanes; ++q)
      is[static_cast<std::size_t>(q)] = std::min(need.rem[static_cast<std::size_t>(q)], kFar) >= best - kSame;
  }
  int offset(int from) const {
    for (int d = 0; d < lanes; ++d) {
      if (from - d >= 0 && is[static_cast<std::size_t>(from - d)]) return -d;
      if (from + d < lanes && is[static_cast<std::size_t>(from + d)]) return d;
    }
    return 0;
  }
};

// The lane changes of one step: the road, and what a change writes.
class LaneChanger {
 public:
  LaneChanger(const SimModel& m, const StepContext& ctx, const SignalState& signals, const PlatoonData& platoons,
              VehicleTable& veh, LaneState& lanes, Counters& counters, Scratch& scratch)
      : m_(m),
        ctx_(ctx),
        platoons_(platoons),
        veh_(veh),
        lanes_(lanes),
        counters_(counters),
        scratch_(scratch),
        road_{m, ctx, veh, lanes, signals},
        round_(ctx.step / m.lc_every),
        discretionary_mask_(std::has_single_bit(static_cast<std::uint64_t>(m.lc_discretionary_every))
                                ? m.lc_discretionary_every - 1
                                : -1),
        lookahead_keep_(std::max(0.0, 1.0 - 0.1 * m.cfg.lane_change.interval)) {}

  // `k_hint`: i's place in its lane's order, if it has not moved since (checked)
  void consider(VehicleId i, std::size_t k_hint);

 private:
  // (`beside`: also whether the two lanes beside its own are kept, for a discretionary change)
  LaneNeed lane_need(VehicleId i, bool beside) const;
  // The would-be follower of a changer whose tail would be `behind` m past the start of lane l
  // when none is behind it on l: the nearest vehicle on a lane before l whose way leads onto
  // l (or any, on a lane the changer's tail reaches back onto), from the front of each lane
  // that feeds l and, where that holds none, of the lanes before it (a junction lane may be a
  // few decimetres long), up to 150 m back or 4 lanes deep.
  struct Upstream {
    VehicleId who;
    LaneId lane;
    std::size_t k = 0;  // its place in that lane's order
    double gap = Road::kNoGap;
  };
  void follower_upstream(LaneId l, double behind, VehicleId i, int depth, Upstream& best) const;
  // Whether a discretionary change from lane `from` to `target` keeps
  // it near the lanes that go on farthest (LaneChangeConfig::stay_near_best)
  bool near_best(VehicleId i, const LaneNeed& need, int from, int target) const;
  // m of lane order `order` taken, from its front down to position x, by vehicles and their
  // minimal gaps (counted until the sum is over `limit`)
  double taken_ahead(const std::vector<VehicleId>& order, double x, double limit) const;
  // m taken so, at the start of the phase, on the lanes that lane `q` of i's link leads on to
  // along i's route, up to where that run leaves the route or 3000 m on (SUMO's occupation of
  // the best lanes' continuation)
  double taken_beyond(VehicleId i, int q, double limit) const;
  // What lane l's vehicles take as the phase started: summed when first asked for, or before
  // a change of this phase moves a vehicle onto or off it (note_change)
  double taken_at_start(LaneId l) const;
  void note_change(LaneId a, LaneId b) const {
    if (counts_taken(m_.cfg.lane_change)) taken_at_start(a), taken_at_start(b);
  }
  // Within this distance per lane to cross of where its lane leaves the route a change is
  // urgent, to the left or to the right (LC2013's look-ahead distance)
  double urgent_distance(VehicleId i, bool left) const {
    constexpr double kRight = 10.0, kLeft = 20.0;  // s of the look-ahead speed
    const std::size_t n = i.index();
    return veh_.lc_lookahead[n] * (left ? kLeft : kRight) +
           2.0 * (veh_.length[n] + m_.profile[veh_.cls[n].index()].g_min);
  }
  // `left`: m the vehicle's lane still continues on its route (for a mandatory change), with
  // `to_cross` lanes to cross from it
  // `need` (i's LaneNeed, for a discretionary change): it must also stay near the lanes its
  // route needs (near_best, asked last: it is the dearer test)
  bool try_change(VehicleId i, std::size_t k, int target, bool mandatory, double left, int to_cross = 1,
                  const LaneNeed* need = nullptr);
  // i, whose mandatory change j blocks, falls behind j: by `short_by` m (what the gap behind j
  // lacks), spread over half the time i's lane still lasts (`left` m at its speed)
  void fall_behind(VehicleId i, VehicleId j, double short_by, double left);
  // f, the vehicle behind on the target lane (to the left or not) of i's mandatory change
  // (`gap` m from its front to i's tail there, `v_limit` its lane's speed limit), slows down
  // to let i in if the change is urgent and that can open the gap f needs in time; false: it
  // does not, i falls behind it instead
  bool help_in(VehicleId i, VehicleId f, double gap, double v_limit, double left, int to_cross, bool to_left);
  // what the gap lacks for i to be g_min behind its would-be leader j (gap: from i's front at its
  // place on the target lane to j's tail) with room to brake to j's speed at b
  double short_behind_leader(VehicleId i, VehicleId j, double gap) const {
    const ClassProfile& p = m_.profile[veh_.cls[i.index()].index()];
    const double v = veh_.v[i.index()], v_j = veh_.v[j.index()];
    if (v_j > v + 1.0) return 0.0;  // it pulls away: the gap opens by itself
    return p.g_min + std::max(0.0, (v * v - v_j * v_j) / (2.0 * p.b)) - gap;
  }
  // what i must fall back to be g_min behind its would-be follower j on the target lane (i's
  // front at x_t there)
  double short_behind_follower(VehicleId i, VehicleId j, double x_t) const {
    if (veh_.v[j.index()] < veh_.v[i.index()] - 1.0) return 0.0;  // i outruns it: the gap opens by itself
    const ClassProfile& p = m_.profile[veh_.cls[i.index()].index()];
    return x_t + p.g_min - (veh_.x[j.index()] - veh_.length[j.index()]);
  }
  bool try_swap(VehicleId i, VehicleId j);
  // i's route plan on its lane at its route position, as far as a consideration without a
  // discretionary turn reads it: kept in the vehicle table until i's route, lane or position
  // changes
  const LanePlanHere& plan_here(VehicleId i);
  // Courtesy: a vehicle that has waited `force_after` at the end of its lane asks the target
  // lane to make room; vehicles there behind its tail that can stop comfortably stop behind
  // it until it has moved in (or the request lapses; Road::yield_to_merger).
  void request_room(LaneId to, double tail) {
    lanes_.yield_pos[to.index()] = tail;
    lanes_.yield_until[to.index()] = ctx_.step + m_.lc_every + 1;  // renewed at the next consideration
  }
  void update_wall(VehicleId i) { settle_on_lane(m_, veh_, i); }
  // The vehicle's next stop if it is ahead on its current link and in a given lane.
  const VehicleStop* stop_on_link(VehicleId i) const {
    const std::size_t n = i.index();
    if (veh_.next_stop[n] < 0 || veh_.stop_until[n] >= 0) return nullptr;
    const VehicleStop& st = veh_.stop_list[n][static_cast<std::size_t>(veh_.next_stop[n])];
    return st.route_pos == veh_.route_pos[n] && st.lane >= 0 && st.pos >= veh_.x[n] ? &st : nullptr;
  }
  bool wrong_lane_for_stop(VehicleId i) const {
    const VehicleStop* st = stop_on_link(i);
    return st && st->lane != m_.net.lane(veh_.lane[i.index()]).index;
  }
  double accel_behind(VehicleId i, const Road::Ahead& a, double v_limit) const {
    return psim::accel_behind(road_, platoons_, i, a, v_limit);
  }

  const SimModel& m_;
  const StepContext& ctx_;
  const PlatoonData& platoons_;
  VehicleTable& veh_;
  LaneState& lanes_;
  Counters& counters_;
  Scratch& scratch_;  // the lanes' sums of taken length (taken_beyond)
  const Road road_;
  const Step round_;  // this step's round of considerations (step / lc_every)
  // lc_discretionary_every - 1 where that is a power of two (a mask for the stagger), else -1
  const Step discretionary_mask_;
  const double lookahead_keep_;  // what the look-ahead speed keeps of itself at a consideration
};

LaneNeed LaneChanger::lane_need(VehicleId i, bool beside) const {
  const std::size_t n = i.index();
  const Lane& lane = m_.net.lane(veh_.lane[n]);
  const Link& link = m_.net.link(lane.link);
  // How far each lane of the link continues on the route from here (infinite: no route).
  const int lanes = static_cast<int>(link.lanes.size());
  LaneNeed need;
  PSIM_ASSERT(lanes <= kMaxLanes, "too many lanes on a link");
  need.lanes = lanes;
  const bool routed = veh_.route[n].valid();
  const std::span<const LanePlan> at =
      routed ? m_.routes.plan(veh_.route[n]).at(static_cast<std::size_t>(veh_.route_pos[n]))
             : std::span<const LanePlan>();
  const double x = veh_.x[n];
  // How far each lane of the link continues on the route from here (infinite: no route), at
  // the same relative position on lane q (lanes of a link mostly have one length); a stop
  // ahead on this link ends the other lanes, for this vehicle, at the stop.
  const VehicleStop* st = stop_on_link(i);
  const int stop_lane = st && st->lane < lanes ? st->lane : -1;
  // A lane is kept if it continues min(best, mandatory_distance) on the route; with
  // distance_per_lane (SUMO's LC2013), if it continues that much per lane it leaves to cross
  // where it ends (route plan's `cross`), or as much per lane as the best lane of the link.
  const bool per_lane = routed && m_.cfg.lane_change.distance_per_lane;
  double score[kMaxLanes];
  double best_score = -std::numeric_limits<double>::infinity();
  for (int q = 0; q < lanes; ++q) {
    const std::size_t u = static_cast<std::size_t>(q);
    double rem = std::numeric_limits<double>::infinity();
    if (routed) {
      const double len_q = m_.lane_length[link.lanes[u].index()];
      rem = at[u].run - (len_q == lane.length ? x : x * len_q / lane.length);
    }
    if (stop_lane >= 0 && q != stop_lane) rem = std::min(rem, st->pos - x);
    need.rem[u] = rem;
    const int cross = per_lane ? at[u].cross : 1;
    score[u] = cross > 1 ? rem / cross : rem;
    best_score = std::max(best_score, score[u]);
  }
  const double keep_from = std::min(best_score, m_.cfg.lane_change.mandatory_distance);
  for (int q = 0; q < lanes; ++q)
    need.ok[static_cast<std::size_t>(q)] = score[static_cast<std::size_t>(q)] >= keep_from;
  // LC2013's strategic look-ahead (LaneChangeConfig::strategic_lookahead) keeps a lane the
  // rule above leaves while the queue on the nearest lane the route needs leaves it the urgent
  // distance per lane to cross. It is worked out only for the lanes the decision reads (this
  // vehicle's lane, then the lanes towards the nearest lane kept, and with `beside` its two
  // neighbours): each costs the queues on the way.
  const bool lookahead = per_lane && m_.cfg.lane_change.strategic_lookahead;
  std::optional<BestLanes> best;
  std::array<bool, kMaxLanes> looked{};
  auto kept = [&](int q) {
    const std::size_t u = static_cast<std::size_t>(q);
    if (need.ok[u] || !lookahead || looked[u]) return need.ok[u];
    looked[u] = true;
    if (!best) best.emplace(need);
    const int off = best->offset(q);
    if (off == 0) return false;
    const int cross = std::max(at[u].cross, 1);
    const double room = need.rem[u] - urgent_distance(i, off > 0) * cross;
    if (room <= 0.0) return false;
    const double here = taken_at_start(link.lanes[static_cast<std::size_t>(q + off)]);
    need.ok[u] = here <= room && here + taken_beyond(i, q + off, room - here) <= room;
    return need.ok[u];
  };
  if (kept(lane.index)) {
    if (beside && lane.index + 1 < lanes) kept(lane.index + 1);
    if (beside && lane.index > 0) kept(lane.index - 1);
    return need;
  }
  // mandatory: one lane towards the nearest lane that is kept
  for (int d = 1; d < lanes && need.mandatory_target < 0; ++d) {
    if (lane.index + d < lanes && kept(lane.index + d))
      need.mandatory_target = lane.index + 1, need.to_cross = d;
    else if (lane.index - d >= 0 && kept(lane.index - d))
      need.mandatory_target = lane.index - 1, need.to_cross = d;
  }
  return need;
}

void LaneChanger::consider(VehicleId i, std::size_t k_hint) {
  const std::size_t n = i.index();
  // the look-ahead speed: up at once, down by a tenth of the difference a second
  if (m_.cfg.lane_change.followers_help || counts_taken(m_.cfg.lane_change)) {
    double& la = veh_.lc_lookahead[n];
    la = veh_.v[n] > la ? veh_.v[n] : lookahead_keep_ * la + (1.0 - lookahead_keep_) * veh_.v[n];
  }
  if (veh_.stop_until[n] >= 0) return;  // standing at a stop
  const Lane& lane = m_.net.lane(veh_.lane[n]);
  // discretionary changes at every lc_discretionary_every-th consideration (staggered by id)
  const Step turn = round_ + static_cast<Step>(veh_.key[n]);
  const bool discretionary =
      discretionary_mask_ >= 0 ? (turn & discretionary_mask_) == 0 : turn % m_.lc_discretionary_every == 0;
  // without a discretionary turn, only a lane that leaves the route soon, while another lane
  // goes on farther, needs a look (lane_need's mandatory rule, on the plan's best run)
  const bool asked = veh_.lc_want[n] >= 0 && veh_.lc_want_until[n] > ctx_.step;  // a command (change_lane)
  if (!discretionary && !asked && veh_.route[n].valid() && !wrong_lane_for_stop(i)) {
    const LanePlanHere& here = plan_here(i);
    if (here.run - veh_.x[n] >= here.calm) return;
  }
  const auto& order = lanes_.order[veh_.lane[n].index()];
  std::size_t k = k_hint;
  if (!(k < order.size() && order[k] == i)) {  // moved since: earlier changes of this step
    const auto it = std::partition_point(order.begin(), order.end(),
                                         [&](VehicleId j) { return veh_.x[j.index()] > veh_.x[n]; });
    k = static_cast<std::size_t>(it - order.begin());
  }
  PSIM_ASSERT(k < order.size() && order[k] == i, "lane order out of sync");
  // a command: one lane towards the lane index asked for, as a mandatory change, and no other
  if (asked) {
    const int want = std::min(veh_.lc_want[n], static_cast<int>(m_.net.link(lane.link).lanes.size()) - 1);
    const int target = lane.index + (want > lane.index ? 1 : -1);
    const LaneId to = m_.net.link(lane.link).lanes[static_cast<std::size_t>(std::max(target, 0))];
    const bool allowed = !veh_.route[n].valid() || (m_.net.lane(to).allow & m_.routes.route(veh_.route[n]).vclass);
    if (want != lane.index && allowed) try_change(i, k, target, true, std::numeric_limits<double>::infinity());
    return;
  }
  const LaneNeed need = lane_need(i, discretionary);
  if (!need.ok[static_cast<std::size_t>(lane.index)]) {
    if (need.mandatory_target >= 0)
      try_change(i, k, need.mandatory_target, true, need.rem[static_cast<std::size_t>(lane.index)], need.to_cross);
    return;
  }
  const Step last = veh_.last_lane_change[n];
  if (last >= 0 && static_cast<double>(ctx_.step - last) * ctx_.dt < m_.cfg.lane_change.cooldown) return;
  if (!discretionary) return;
  const int lanes = need.lanes;
  for (int target : {lane.index + 1, lane.index - 1})
    if (target >= 0 && target < lanes && need.ok[static_cast<std::size_t>(target)] &&
        try_change(i, k, target, false, 0.0, 1, &need))
      return;
}

const LanePlanHere& LaneChanger::plan_here(VehicleId i) {
  const std::size_t n = i.index();
  LanePlanHere& kept = veh_.lc_plan_here[n];
  if (kept.route == veh_.route[n] && kept.lane == veh_.lane[n] && kept.pos == veh_.route_pos[n]) return kept;
  // its lane needs no look while it goes on mandatory_distance per lane the link's lanes have to
  // cross (at most), or if it goes on as far as any lane of the link
  const RoutePlan& plan = m_.routes.plan(veh_.route[n]);
  const std::size_t p = static_cast<std::size_t>(veh_.route_pos[n]);
  const auto here = plan.at(p);
  const double own = here[static_cast<std::size_t>(m_.net.lane(veh_.lane[n]).index)].run;
  std::int32_t cross = 1;
  if (m_.cfg.lane_change.distance_per_lane)
    for (const LanePlan& q : here) cross = std::max(cross, q.cross);
  const double calm = own >= plan.best_run(p) ? -std::numeric_limits<double>::infinity()
                                              : m_.cfg.lane_change.mandatory_distance * cross;
  kept = {veh_.route[n], veh_.lane[n], veh_.route_pos[n], own, calm};
  return kept;
}

double LaneChanger::taken_ahead(const std::vector<VehicleId>& order, double x, double limit) const {
  double taken = 0.0;
  for (VehicleId j : order) {
    const std::size_t o = j.index();
    if (veh_.x[o] <= x || taken > limit) break;
    taken += veh_.length[o] + m_.profile[veh_.cls[o].index()].g_min;
  }
  return taken;
}

double LaneChanger::taken_at_start(LaneId l) const {
  const std::size_t u = l.index();
  if (scratch_.lane_taken_at[u] != ctx_.step) {
    scratch_.lane_taken[u] =
        taken_ahead(lanes_.order[u], -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    scratch_.lane_taken_at[u] = ctx_.step;
  }
  return scratch_.lane_taken[u];
}

double LaneChanger::taken_beyond(VehicleId i, int q, double limit) const {
  constexpr double kLookAhead = 3000.0;  // m, as far as SUMO's best lanes look
  const std::size_t n = i.index();
  const RoutePlan& plan = m_.routes.plan(veh_.route[n]);
  double taken = 0.0, seen = 0.0;
  std::size_t p = static_cast<std::size_t>(veh_.route_pos[n]);
  ConnectionId c = plan.at(p)[static_cast<std::size_t>(q)].conn;
  while (c.valid() && ++p < plan.size() && taken <= limit && seen < kLookAhead) {
    const LaneId to = m_.net.connection(c).to;
    taken += taken_at_start(to);
    seen += m_.net.lane(to).length;
    c = plan.at(p)[static_cast<std::size_t>(m_.net.lane(to).index)].conn;
  }
  return taken;
}

bool LaneChanger::near_best(VehicleId i, const LaneNeed& need, int from, int target) const {
  if (!m_.cfg.lane_change.stay_near_best || !veh_.route[i.index()].valid()) return true;
  const BestLanes best(need);
  if (best.is[static_cast<std::size_t>(target)]) return true;
  const int offset = best.offset(from);
  if (offset != 0 && (offset > 0) == (target > from)) return true;  // towards them
  // SUMO's "jam": the vehicles ahead on the own or the target lane and on the lanes each leads
  // on to, whichever lane holds more, must leave that much of the target lane (each sum
  // stops once it is over)
  const double spare =
      need.rem[static_cast<std::size_t>(target)] - (std::abs(offset) + 2) * urgent_distance(i, target > from);
  if (spare < 0.0) return false;
  const auto& lanes = m_.net.link(m_.net.lane(veh_.lane[i.index()]).link).lanes;
  const double x = veh_.x[i.index()];
  double jam = taken_ahead(lanes_.order[veh_.lane[i.index()].index()], x, spare);
  if (jam + taken_beyond(i, from, spare - jam) > spare) return false;
  const LaneId to = lanes[static_cast<std::size_t>(target)];
  const double len = m_.net.lane(veh_.lane[i.index()]).length, len_t = m_.net.lane(to).length;
  jam = taken_ahead(lanes_.order[to.index()], len_t == len ? x : x * len_t / len, spare);  // (as lane_need)
  return jam + taken_beyond(i, target, spare - jam) <= spare;
}

// Two standing vehicles side by side that each must move into the other's lane trade
// places (SUMO's swap), or else neither could ever go.
bool LaneChanger::try_swap(VehicleId i, VehicleId j) {
  constexpr double kStanding = 0.5;  // m/s
  const std::size_t n = i.index(), o = j.index();
  if (veh_.v[n] > kStanding || veh_.v[o] > kStanding || veh_.x[o] < veh_.length[o]) return false;
  const LaneId li = veh_.lane[n], lj = veh_.lane[o];
  if (lane_need(j, false).mandatory_target != m_.net.lane(li).index) return false;
  note_change(li, lj);
  auto& oi = lanes_.order[li.index()];
  auto& oj = lanes_.order[lj.index()];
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
    const VehicleId v = lanes_.order[lane][k];
    const double speed = veh_.v[v.index()];
    return road_.nearest_ahead(lane, k).gap > speed * speed / (2.0 * m_.profile[veh_.cls[v.index()].index()].b_max) + 0.1;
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
  counters_.lane_changes += 2;
  return true;
}

void LaneChanger::fall_behind(VehicleId i, VehicleId j, double short_by, double left) {
  if (!m_.cfg.lane_change.fall_behind_blocker || !j.valid() || !std::isfinite(left) || !(short_by > 0.0)) return;
  const std::size_t n = i.index(), o = j.index();
  constexpr double kMoving = 1.0;  // m/s: a standing blocker is waited for, not followed
  const double v = veh_.v[n], v_j = veh_.v[o];
  if (v < kMoving || v_j < kMoving) return;
  const ClassProfile& p = m_.profile[veh_.cls[n].index()];
  const double half = 0.5 * std::max(left, 0.0) / v;
  const double slow = half > ctx_.dt ? 2.0 * short_by / (half * half) : p.b;
  lanes_.slow_downs.push_back({.vehicle = i, .by = std::min(slow, p.b), .until = ctx_.step + m_.lc_every, .changer = VehicleId()});
}

bool LaneChanger::help_in(VehicleId i, VehicleId f, double gap, double v_limit, double left, int to_cross,
                          bool to_left) {
  if (!m_.cfg.lane_change.followers_help || !f.valid() || !std::isfinite(left)) return false;
  if (left > urgent_distance(i, to_left) * std::max(to_cross, 1)) return false;
  const ClassProfile& pf = m_.profile[veh_.cls[f.index()].index()];
  if (!(pf.lc_help > 0.0)) return false;  // a class that never slows down for a changer
  const double v = veh_.v[i.index()], v_f = veh_.v[f.index()];
  // the gap after one second of braking at b, the changer keeping its speed, against the gap
  // the follower needs behind it then
  constexpr double kHelpTime = 1.0;  // s
  const double v_f1 = std::max(0.0, v_f - pf.b * kHelpTime);
  const double run_f = v_f1 > 0.0 ? 0.5 * (v_f + v_f1) * kHelpTime : v_f * v_f / (2.0 * pf.b);
  const double gap1 = gap + v * kHelpTime - run_f;
  const double need = pf.g_min + std::max(0.0, (v_f1 * v_f1 - v * v) / (2.0 * pf.b));
  double at_most = -pf.b;
  if (gap1 >= need) {
    // it follows the changer as if it were ahead already, braking no harder than b
    if (gap > 0.0) at_most = std::max(-pf.b, accel_behind(f, {i, gap}, v_limit));
  } else {
    // or it brakes at b if the gap opens within the time left: the changer should be over in
    // half the time its lane still lasts at its speed, per lane to cross (LC2013's urgency)
    constexpr double kUrgency = 2.0;
    constexpr double kCreeping = 0.1;  // m/s
    const double remaining = left / std::max(v, kCreeping) / std::max(to_cross, 1) / kUrgency;
    const double dv = v - v_f1;
    if (!(dv > 0.0) || !(dv * (remaining - kHelpTime) > need - gap1)) return false;
  }
  lanes_.slow_downs.push_back(
      {.vehicle = f, .at_most = at_most, .until = ctx_.step + m_.lc_every, .changer = i, .weight = pf.lc_help});
  return true;
}

void LaneChanger::follower_upstream(LaneId l, double behind, VehicleId i, int depth, Upstream& best) const {
  constexpr double kLookBack = 150.0;  // m: beyond what a follower at 120 km/h needs to stop at 4 m/s^2
  constexpr int kLevels = 4;
  for (const ConnectionId cid : m_.net.lane(l).in) {
    const LaneId up = m_.net.connection(cid).from;
    const double up_len = m_.net.lane(up).length;
    bool seen = false;
    const auto& order = lanes_.order[up.index()];
    for (std::size_t k = 0; k < order.size(); ++k) {
      const VehicleId u = order[k];
      const double g = up_len - veh_.x[u.index()] + behind;
      if (g > kLookBack) {
        seen = true;
        break;
      }
      if (u == i) continue;
      bool leaves = false;
      const ConnectionId takes = road_.next_connection(u, up, veh_.route_pos[u.index()], &leaves);
      // one whose way leaves `up` by another connection is no follower, unless the changer's
      // tail reaches back over the end of `up`: then it is in the way of everyone there
      if (behind >= 0.0 && takes.valid() && takes != cid) continue;
      if (g < best.gap) best = {u, up, k, g};
      seen = true;
      break;
    }
    if (!seen && depth + 1 < kLevels && behind + up_len < kLookBack)
      follower_upstream(up, behind + up_len, i, depth + 1, best);
  }
}

bool LaneChanger::try_change(VehicleId i, std::size_t k, int target, bool mandatory, double left, int to_cross,
                             const LaneNeed* need) {
  const std::size_t n = i.index();
  const LaneId cur = veh_.lane[n];
  const Lane& lane = m_.net.lane(cur);
  const LaneId to = m_.net.link(lane.link).lanes[static_cast<std::size_t>(target)];
  const Lane& tl = m_.net.lane(to);
  const double x = veh_.x[n];
  const double len = veh_.length[n];
  const double x_t = x * tl.length / lane.length;
  auto& order_t = lanes_.order[to.index()];
  const std::size_t ahead = static_cast<std::size_t>(
      std::partition_point(order_t.begin(), order_t.end(), [&](VehicleId j) { return veh_.x[j.index()] > x_t; }) -
      order_t.begin());
  // A discretionary change into a place where the changer would overlap a vehicle of the target
  // lane is refused before any look ahead (the gap checks below refuse it too; a refused
  // discretionary change does nothing else).
  if (!mandatory) {
    if (ahead > 0) {
      const std::size_t j = order_t[ahead - 1].index();
      if (!(veh_.x[j] - veh_.length[j] - x_t > 0.0)) return false;
    }
    if (ahead < order_t.size() && !(x_t - len - veh_.x[order_t[ahead].index()] > 0.0)) return false;
  }

  // room ahead and behind on the target lane
  const Road::Ahead lead_after = road_.ahead_at(to, x_t, i, ahead, road_.wall_on(i, to));
  const bool forced =
      mandatory && static_cast<double>(veh_.standing[n]) * ctx_.dt >= m_.cfg.lane_change.force_after;
  // a refused mandatory change: the changer falls behind its would-be leader
  auto behind_leader = [&] {
    if (mandatory && lead_after.leader.valid())
      fall_behind(i, lead_after.leader, short_behind_leader(i, lead_after.leader, lead_after.gap), left);
  };
  if (!(lead_after.gap > 0.0)) {
    if (forced) request_room(to, x_t - len);
    if (mandatory && lead_after.leader.valid() && try_swap(i, lead_after.leader)) return true;
    behind_leader();
    return false;
  }
  VehicleId follower;
  Upstream follower_up;  // the follower when it is on a lane before the target lane
  double follower_gap = Road::kNoGap;
  double follower_limit = tl.speed_limit;
  if (ahead < order_t.size()) {
    follower = order_t[ahead];
    follower_gap = x_t - len - veh_.x[follower.index()];
  } else {
    follower_upstream(to, x_t - len, i, 0, follower_up);
    if (follower_up.who.valid()) {
      follower = follower_up.who;
      follower_gap = follower_up.gap;
      follower_limit = m_.net.lane(follower_up.lane).speed_limit;
    }
  }
  // or behind its would-be follower on the target lane
  auto behind_follower = [&] {
    if (mandatory && ahead < order_t.size() && !help_in(i, follower, follower_gap, follower_limit, left, to_cross, target > lane.index))
      fall_behind(i, follower, short_behind_follower(i, follower, x_t), left);
  };
  if (follower.valid() && !(follower_gap > 0.0)) {
    if (forced) request_room(to, x_t - len);
    if (mandatory && ahead < order_t.size() && try_swap(i, follower)) return true;
    behind_follower();
    return false;
  }
  // Kinematic safety, whatever the models expect of each other (a CAH follower trusts its
  // leader to keep going): the changer can stop behind its new leader at its comfortable
  // deceleration b if that one brakes as hard (a changer that needed more would brake
  // harder than its new follower counts on: Krauss's safe speed assumes a leader braking at
  // most b), and its new follower can stop behind it at its emergency deceleration (a Krauss
  // follower at its b: its safe speed counts on no more, and one that had to brake at b_max
  // was rear-ended in turn on Bologna's pasubio). A speed model's follower (Krauss) must also
  // get through its first step behind the changer: it covers up to its speed times dt while
  // the changer, braking at its b, covers at least max(v - b dt, 0) dt (Krauss's safe speed
  // keeps the stopping points apart, not the positions after one step: an 11 m/s follower let
  // a changer in 1.6 m ahead, and ran into it when it braked at once).
  constexpr double kSafetyMargin = 0.5;  // m
  auto can_stop_behind = [&](VehicleId back, double v_front, double gap, double decel) {
    const double v = veh_.v[back.index()];
    return gap >= (v * v - v_front * v_front) / (2.0 * decel) + kSafetyMargin;
  };
  auto first_step_safe = [&](VehicleId back, double v_front, double b_front, double gap) {
    return gap >= (veh_.v[back.index()] - std::max(v_front - b_front * ctx_.dt, 0.0)) * ctx_.dt;
  };
  const ClassProfile& mine = m_.profile[veh_.cls[n].index()];
  const double v_lead = lead_after.leader.valid() ? veh_.v[lead_after.leader.index()] : 0.0;
  if (lead_after.gap != Road::kNoGap && !can_stop_behind(i, v_lead, lead_after.gap, mine.b)) {
    behind_leader();
    return false;
  }
  const ClassProfile& theirs = follower.valid() ? m_.profile[veh_.cls[follower.index()].index()] : mine;
  if (follower.valid() &&
      (!can_stop_behind(follower, veh_.v[n], follower_gap, theirs.update == Update::kSpeed ? theirs.b : theirs.b_max) ||
       (theirs.update == Update::kSpeed && !first_step_safe(follower, veh_.v[n], mine.b, follower_gap)))) {
    if (forced) request_room(to, x_t - len);
    behind_follower();
    return false;
  }

  // MOBIL (model/lane_change/mobil.hpp): first the accelerations as they are now
  LaneChangeAccels acc;
  const Road::Ahead lead_now = road_.nearest_ahead(cur.index(), k);
  acc.self_now = accel_behind(i, lead_now, lane.speed_limit);
  acc.self_after = accel_behind(i, lead_after, tl.speed_limit);
  // Nor may the changer have to brake behind its new leader harder than its new follower
  // counts on: a speed model (Krauss) its own b, within the step it reacts in (a bus that took
  // a 0.4 m gap behind a faster car braked at 6.6 m/s^2 on Bologna's pasubio and was
  // rear-ended), a ballistic model the changer's b_max (its safety bound, docs/engine.md). One
  // standing still brakes nothing.
  if (follower.valid() && veh_.v[n] > 0.0 &&
      acc.self_after < -(theirs.update == Update::kSpeed ? theirs.b : mine.b_max)) {
    if (forced) request_room(to, x_t - len);
    behind_leader();
    return false;
  }
  if (follower.valid()) {
    const std::size_t f = follower.index();
    const Road::Ahead follower_now = follower_up.who.valid()
                                         ? road_.nearest_ahead(follower_up.lane.index(), follower_up.k)
                                         : road_.ahead_at(to, veh_.x[f], follower, ahead, veh_.wall[f]);
    acc.new_follower_now = accel_behind(follower, follower_now, follower_limit);
  }
  const auto& order = lanes_.order[cur.index()];
  const VehicleId o = k + 1 < order.size() ? order[k + 1] : VehicleId();
  if (o.valid()) acc.old_follower_now = accel_behind(o, {i, x - len - veh_.x[o.index()]}, lane.speed_limit);
  const MobilParams& mp = m_.cfg.lane_change.mobil;
  if (!mandatory) {
    // A discretionary change whose incentive stays <= 0 even if both followers were to reach
    // the highest acceleration any model gives is rejected before the rest is evaluated.
    const double best_gain = (follower.valid() ? std::max(0.0, m_.max_a_max - acc.new_follower_now) : 0.0) +
                             (o.valid() ? std::max(0.0, m_.max_a_max - acc.old_follower_now) : 0.0);
    if (!(acc.self_after - acc.self_now + mp.politeness * best_gain - mp.threshold > 0.0)) return false;
  }
  if (follower.valid()) acc.new_follower_after = accel_behind(follower, {i, follower_gap}, follower_limit);
  if (o.valid()) {
    const double x_o = veh_.x[o.index()];
    const Road::Ahead o_after =
        lead_now.gap == Road::kNoGap ? Road::Ahead{} : Road::Ahead{lead_now.leader, lead_now.gap + x - x_o};
    acc.old_follower_after = accel_behind(o, o_after, lane.speed_limit);
  }
  MobilParams p = mp;
  if (mandatory) p.b_safe = m_.cfg.lane_change.b_safe_mandatory;
  // A vehicle that has stood at the end of its lane for `force_after` takes any gap the new
  // follower can still stop behind at its comfortable deceleration b (drivers let it in).
  bool follower_can_stop = true;
  if (follower.valid()) {
    const double v_f = veh_.v[follower.index()];
    constexpr double kMargin = 0.5;  // m
    follower_can_stop = follower_gap > v_f * v_f / (2.0 * m_.profile[veh_.cls[follower.index()].index()].b) + kMargin;
  }
  if (!(forced && follower_can_stop) && !mobil_safe(p, acc)) {
    if (forced) request_room(to, x_t - len);
    behind_follower();
    return false;
  }
  // The incentive: a follower on a lane before the target lane keeps what it has ahead on its
  // way (a stop line, a slower leader), the changer coming on top of that, so the change cannot
  // make it faster; the safety rule above asks only what the changer makes it brake.
  if (!mandatory) {
    LaneChangeAccels gain = acc;
    if (follower_up.who.valid()) gain.new_follower_after = std::min(acc.new_follower_after, acc.new_follower_now);
    if (!(mobil_advantage(p, gain) > 0.0)) return false;
  }
  if (need && !near_best(i, *need, lane.index, target)) return false;

  // apply: the vehicle moves sideways to the same relative position
  note_change(cur, to);
  auto& from_order = lanes_.order[cur.index()];
  from_order.erase(from_order.begin() + static_cast<std::ptrdiff_t>(k));
  order_t.insert(order_t.begin() + static_cast<std::ptrdiff_t>(ahead), i);
  veh_.x_prev[n] += x_t - x;
  veh_.x[n] = x_t;
  veh_.lane[n] = to;
  update_wall(i);
  veh_.last_lane_change[n] = ctx_.step;
  veh_.lc_lookahead[n] = 0.0;  // (LC2013 starts it anew: the speed at the next consideration)
  ++counters_.lane_changes;
  // whoever let it in follows it now as its leader
  std::erase_if(lanes_.slow_downs, [&](const SlowDown& s) { return s.changer == i; });
  return true;
}

}  // namespace

void change_lanes(const SimModel& m, const StepContext& ctx, const SignalState& signals, const PlatoonData& platoons,
                  VehicleTable& veh, LaneState& lanes, Counters& counters, Scratch& scratch) {
  if (!m.cfg.lane_change.enabled) return;
  auto& candidates = scratch.lc_candidates;
  candidates.clear();
  for (const LaneId lane : m.changing_lanes) {
    const auto& order = lanes.order[lane.index()];
    if (m.lc_every == 1) {  // every vehicle at every step (no check is ever due later)
      for (std::size_t k = 0; k < order.size(); ++k) candidates.emplace_back(order[k], k);
      continue;
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
      Step& next = veh.next_lane_change_check[order[k].index()];
      if (next > ctx.step) continue;
      next = ctx.step + m.lc_every;
      candidates.emplace_back(order[k], k);
    }
  }
  // a slow-down lasts until the vehicle's next consideration, which decides anew
  std::erase_if(lanes.slow_downs, [&](const SlowDown& s) { return s.until <= ctx.step; });
  if (counts_taken(m.cfg.lane_change) && scratch.lane_taken.size() != lanes.order.size()) {
    scratch.lane_taken.assign(lanes.order.size(), 0.0);
    scratch.lane_taken_at.assign(lanes.order.size(), -1);
  }
  LaneChanger changer(m, ctx, signals, platoons, veh, lanes, counters, scratch);
  for (const auto& [i, k] : candidates) changer.consider(i, k);
}

void slow_down_for_lane_changes(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh) {
  for (const SlowDown& s : lanes.slow_downs) {
    const std::size_t n = s.vehicle.index();
    if (!veh.active[n] || s.until <= ctx.step) continue;
    const double b = m.profile[veh.cls[n].index()].b;
    const double slowed = std::min({veh.a[n], std::max(veh.a[n] - s.by, -b), s.at_most});
    // a class that helps in part slows down that far towards it (SUMO blends the speeds so)
    veh.a[n] = s.weight == 1.0 ? slowed : veh.a[n] + s.weight * (slowed - veh.a[n]);
  }
}

}  // namespace psim
