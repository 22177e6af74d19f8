// Platoon management (the state machine of sim/platoons.hpp). After lane changes the platoons
// whose members left the network are split and every platoon leader's information is
// recorded for its followers (manage_platoons); in the leaders phase every CACC vehicle's
// state is then updated from the nearest thing ahead of it in the state at t (platoon_step),
// just before its model is chosen; and after that phase the invariants are checked: a platoon
// is a contiguous run of CACC vehicles, each member directly behind its predecessor (so on one
// lane, or one lane after another at junctions), no larger than max_size.
#include <algorithm>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "sim/phases.hpp"
#include "sim/platoon_steps.hpp"

namespace psim {

const char* to_string(PlatoonState s) {
  switch (s) {
    case PlatoonState::kStandalone: return "standalone";
    case PlatoonState::kJoining: return "joining";
    case PlatoonState::kFollower: return "follower";
    case PlatoonState::kLeaving: return "leaving";
  }
  return "?";
}

const char* to_string(Intent i) {
  switch (i) {
    case Intent::kCruise: return "cruise";
    case Intent::kGo: return "go";
    case Intent::kBrake: return "brake";
  }
  return "?";
}

namespace {

// The platoon of i splits ahead of i: i and the members behind it form a new platoon led by
// i, which is "leaving" (its own parameters back) for leaving_time.
void split_platoon(const StepContext& ctx, VehicleTable& veh, PlatoonData& pd, VehicleId i, const char* cause) {
  const std::int32_t p = veh.plat_id[i.index()];
  auto& m = pd.platoons[static_cast<std::size_t>(p)].members;
  const auto it = std::find(m.begin(), m.end(), i);
  PSIM_ASSERT(it != m.end() && it != m.begin(), "split at a vehicle that is not a follower");
  Platoon rest;
  rest.members.assign(it, m.end());
  m.erase(it, m.end());
  const std::int32_t q = static_cast<std::int32_t>(pd.platoons.size());
  for (VehicleId v : rest.members) veh.plat_id[v.index()] = q;
  const std::size_t n = i.index();
  veh.plat_state[n] = veh.active[n] ? PlatoonState::kLeaving : PlatoonState::kStandalone;
  veh.plat_since[n] = ctx.step;
  pd.events.push_back({ctx.step, ctx.t(), "split", cause, i, p, static_cast<std::int32_t>(m.size()),
                       static_cast<std::int32_t>(rest.members.size())});
  pd.platoons.push_back(std::move(rest));  // after the last use of m (the vector may move)
  pd.live.push_back(q);
}

// Each platoon leader's effective acceleration over the last step and its intent, into the
// ring its followers read info_delay later.
void record_leader_info(const SimModel& m, const StepContext& ctx, VehicleTable& veh, const PlatoonData& pd) {
  const std::size_t ring = veh.info_ring;
  const std::size_t slot = static_cast<std::size_t>(ctx.step % (m.info_steps + 1));
  const double inv_dt = 1.0 / ctx.dt;
  for (const std::int32_t id : pd.live) {
    const Platoon& p = pd.platoons[static_cast<std::size_t>(id)];
    if (p.members.empty()) continue;  // every leader, also of one: a vehicle may join it this step
    const std::size_t n = p.members.front().index();
    const double a = (veh.v[n] - veh.v_prev[n]) * inv_dt;
    constexpr double kGo = 0.2;  // m/s^2
    const Intent intent = a > kGo ? Intent::kGo : a < -m.profile[veh.cls[n].index()].b ? Intent::kBrake : Intent::kCruise;
    veh.info_a[n * ring + slot] = a;
    veh.info_intent[n * ring + slot] = intent;
  }
}

}  // namespace

void split_off(const StepContext& ctx, VehicleTable& veh, PlatoonData& pd, VehicleId i, const char* cause) {
  const std::size_t n = i.index();
  if (veh.plat_id[n] < 0) return;
  if (pd.platoons[static_cast<std::size_t>(veh.plat_id[n])].members.front() != i)
    split_platoon(ctx, veh, pd, i, cause);  // i now heads the vehicles behind it
  const auto& members = pd.platoons[static_cast<std::size_t>(veh.plat_id[n])].members;
  if (members.size() > 1) split_platoon(ctx, veh, pd, members[1], cause);  // they go on without it
  veh.plat_state[n] = PlatoonState::kLeaving;
  veh.plat_since[n] = ctx.step;
}

void leave_platoon(const StepContext& ctx, VehicleTable& veh, PlatoonData& pd, VehicleId i, const char* cause) {
  const std::size_t n = i.index();
  if (veh.plat_id[n] < 0) return;
  split_off(ctx, veh, pd, i, cause);
  pd.platoons[static_cast<std::size_t>(veh.plat_id[n])].members.clear();  // and it is in none
  veh.plat_id[n] = -1;
  veh.plat_state[n] = PlatoonState::kStandalone;
  veh.plat_since[n] = ctx.step;
}

void manage_platoons(const SimModel& m, const StepContext& ctx, VehicleTable& veh, PlatoonData& pd) {
  // members that left the network end their platoon there ("arrival")
  // only the platoons that still have members are visited (in the order they were made)
  pd.live.erase(std::remove_if(pd.live.begin(), pd.live.end(),
                               [&](std::int32_t p) { return pd.platoons[static_cast<std::size_t>(p)].members.empty(); }),
                pd.live.end());
  for (std::size_t q = 0, n_live = pd.live.size(); q < n_live; ++q) {
    const std::size_t p = static_cast<std::size_t>(pd.live[q]);
    const auto& members = pd.platoons[p].members;
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (veh.active[members[k].index()]) continue;
      if (k + 1 < members.size()) split_platoon(ctx, veh, pd, members[k + 1], "arrival");  // may reallocate
      pd.platoons[p].members.pop_back();  // the split left the inactive vehicle last
      break;
    }
  }
  record_leader_info(m, ctx, veh, pd);
  // The transitions themselves run in the leaders phase (leaders.cpp), on each CACC vehicle's
  // nearest thing ahead as it is found, just before its model is chosen; check_platoons follows.
}

void platoon_step(const Road& road, VehicleTable& veh, PlatoonData& pd, VehicleId i, const Road::Ahead& ahead) {
  const SimModel& m = road.m;
  const StepContext& ctx = road.ctx;
  const std::size_t n = i.index();
  const PlatoonConfig& pc = m.cfg.platoons;
  const VehicleId j = ahead.leader;
  Platoon& mine = pd.platoons[static_cast<std::size_t>(veh.plat_id[n])];
  auto set_state = [&](PlatoonState s) {
    veh.plat_state[n] = s;
    veh.plat_since[n] = ctx.step;
  };
  auto event = [&](const char* what, const char* cause, std::int32_t platoon, std::int32_t ahead_n,
                   std::int32_t behind_n) {
    pd.events.push_back({ctx.step, ctx.t(), what, cause, i, platoon, ahead_n, behind_n});
  };
  // Can i's platoon join the one of j (the vehicle directly ahead)?
  auto joinable = [&]() -> const char* {
    if (!j.valid() || veh.plat_id[j.index()] < 0) return "leader";
    if (veh.plat_id[j.index()] == veh.plat_id[n]) return "leader";
    if (ahead.gap > pc.join_distance || ahead.gap > pc.join_time_gap * std::max(veh.v[n], 1.0)) return "range";
    const Platoon& theirs = pd.platoons[static_cast<std::size_t>(veh.plat_id[j.index()])];
    if (theirs.members.back() != j) return "leader";  // j is not its platoon's last vehicle
    if (theirs.members.size() + mine.members.size() > static_cast<std::size_t>(pc.max_size)) return "size";
    return nullptr;
  };

  switch (veh.plat_state[n]) {
    case PlatoonState::kLeaving:
      if (static_cast<double>(ctx.step - veh.plat_since[n]) * ctx.dt < pc.leaving_time) break;
      set_state(PlatoonState::kStandalone);
      [[fallthrough]];
    case PlatoonState::kStandalone:
      if (mine.members.front() == i && veh.plat_hold[n] <= ctx.step && joinable() == nullptr) {
        set_state(PlatoonState::kJoining);
        veh.plat_target[n] = j;
      }
      break;
    case PlatoonState::kJoining: {
      const char* why = j != veh.plat_target[n] ? "leader" : joinable();
      if (why) {
        event("abort", why, veh.plat_id[n], static_cast<std::int32_t>(mine.members.size()), 0);
        set_state(PlatoonState::kStandalone);
        break;
      }
      // closed in: the CACC equilibrium gap, 20 % and 2 m of slack
      const ClassProfile& p = m.profile[veh.cls[n].index()];
      const double eq = p.g_min + p.tau * veh.v[n];
      if (ahead.gap > 1.2 * eq + 2.0) break;
      const std::int32_t target = veh.plat_id[j.index()];
      Platoon& theirs = pd.platoons[static_cast<std::size_t>(target)];
      const std::int32_t old = veh.plat_id[n];
      for (VehicleId member : mine.members) {
        theirs.members.push_back(member);
        veh.plat_id[member.index()] = target;
      }
      pd.platoons[static_cast<std::size_t>(old)].members.clear();
      set_state(PlatoonState::kFollower);
      event("join", "", target, static_cast<std::int32_t>(theirs.members.size()), 0);
      break;
    }
    case PlatoonState::kFollower: {
      const auto& members = mine.members;
      const auto it = std::find(members.begin(), members.end(), i);
      PSIM_ASSERT(it != members.begin() && it != members.end(), "a follower must be behind its platoon's leader");
      const VehicleId pred = *(it - 1);
      const char* cause = nullptr;
      if (veh.last_lane_change[n] == ctx.step || veh.last_lane_change[pred.index()] == ctx.step)
        cause = "lane_change";
      else if (!j.valid())
        cause = road.held_by_signal(i) ? "signal" : "turn";
      else if (j != pred)
        cause = veh.plat_id[j.index()] == veh.plat_id[n] || veh.route[j.index()] == veh.route[pred.index()] ? "cut_in"
                                                                                                             : "turn";
      else if (ahead.gap > pc.split_distance)
        cause = "gap";
      if (cause) split_platoon(ctx, veh, pd, i, cause);
      break;
    }
  }
}

void check_platoons(const SimModel& m, const VehicleTable& veh, const PlatoonData& pd) {
  for (const std::int32_t id : pd.live) {
    const std::size_t p = static_cast<std::size_t>(id);
    const auto& members = pd.platoons[p].members;
    if (members.size() > static_cast<std::size_t>(m.cfg.platoons.max_size))
      throw InvariantViolation(fmt::format("platoon {} has {} members, more than max_size {}", p, members.size(),
                                           m.cfg.platoons.max_size));
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t n = members[k].index();
      if (!m.classes[veh.cls[n]].cooperative || veh.plat_id[n] != static_cast<std::int32_t>(p))
        throw InvariantViolation(fmt::format("platoon {}: member {} is not a CACC vehicle of it", p, n));
      if (k == 0) continue;
      if (veh.plat_state[n] != PlatoonState::kFollower)
        throw InvariantViolation(fmt::format("platoon {}: member {} behind the leader is {}", p, n,
                                             to_string(veh.plat_state[n])));
    }
  }
}

void platoon_crossing(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, PlatoonData& pd,
                      VehicleId i, const Connection& c) {
  const std::size_t n = i.index();
  const Link& link = m.net.link(m.net.lane(c.from).link);
  std::int32_t size = 1;
  bool in_platoon = false;
  if (veh.plat_id[n] >= 0) {
    size = static_cast<std::int32_t>(pd.platoons[static_cast<std::size_t>(veh.plat_id[n])].members.size());
    in_platoon = size > 1;
  }
  pd.crossings.push_back({ctx.t(), link.to.value, i, in_platoon, size});
}

}  // namespace psim
