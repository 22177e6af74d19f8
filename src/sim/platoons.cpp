// Platoon management (issue 5; the state machine of sim/platoons.hpp). After lane changes the
// platoons whose members left the network are split and every platoon leader's information is
// recorded for its followers (manage_platoons); in the leaders phase every CACC vehicle's state
// is then updated from the nearest thing ahead of it in the state at t (platoon_step), just
// before its model is chosen; and after that phase the invariants are checked: a platoon is a contiguous run of CACC vehicles, each member
// directly behind its predecessor (so on one lane, or one lane after another at junctions),
// no larger than max_size.
#include <algorithm>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "sim/world.hpp"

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

void World::manage_platoons() {
  // members that left the network end their platoon there ("arrival")
  // only the platoons that still have members are visited (in the order they were made)
  live_platoons_.erase(std::remove_if(live_platoons_.begin(), live_platoons_.end(),
                                      [&](std::int32_t p) { return platoons_[static_cast<std::size_t>(p)].members.empty(); }),
                       live_platoons_.end());
  for (std::size_t q = 0, n_live = live_platoons_.size(); q < n_live; ++q) {
    const std::size_t p = static_cast<std::size_t>(live_platoons_[q]);
    const auto& m = platoons_[p].members;
    for (std::size_t k = 0; k < m.size(); ++k) {
      if (veh_.active[m[k].index()]) continue;
      if (k + 1 < m.size()) split_platoon(m[k + 1], "arrival");  // may reallocate platoons_
      platoons_[p].members.pop_back();  // the split left the inactive vehicle last
      break;
    }
  }
  record_leader_info();
  // The transitions themselves run in the leaders phase (step.cpp), on each CACC vehicle's
  // nearest thing ahead as it is found, just before its model is chosen; check_platoons follows.
}

void World::platoon_step(VehicleId i, const Ahead& ahead) {
  const std::size_t n = i.index();
  const PlatoonConfig& pc = cfg_.platoons;
  const VehicleId j = ahead.leader;
  Platoon& mine = platoons_[static_cast<std::size_t>(plat_id_[n])];
  auto set_state = [&](PlatoonState s) {
    plat_state_[n] = s;
    plat_since_[n] = ctx_.step;
  };
  auto event = [&](const char* what, const char* cause, std::int32_t platoon, std::int32_t ahead_n,
                   std::int32_t behind_n) {
    plat_events_.push_back({ctx_.step, ctx_.t(), what, cause, i, platoon, ahead_n, behind_n});
  };
  // Can i's platoon join the one of j (the vehicle directly ahead)?
  auto joinable = [&]() -> const char* {
    if (!j.valid() || plat_id_[j.index()] < 0) return "leader";
    if (plat_id_[j.index()] == plat_id_[n]) return "leader";
    if (ahead.gap > pc.join_distance || ahead.gap > pc.join_time_gap * std::max(veh_.v[n], 1.0)) return "range";
    const Platoon& theirs = platoons_[static_cast<std::size_t>(plat_id_[j.index()])];
    if (theirs.members.back() != j) return "leader";  // j is not its platoon's last vehicle
    if (theirs.members.size() + mine.members.size() > static_cast<std::size_t>(pc.max_size)) return "size";
    return nullptr;
  };

  switch (plat_state_[n]) {
    case PlatoonState::kLeaving:
      if (static_cast<double>(ctx_.step - plat_since_[n]) * ctx_.dt < pc.leaving_time) break;
      set_state(PlatoonState::kStandalone);
      [[fallthrough]];
    case PlatoonState::kStandalone:
      if (mine.members.front() == i && joinable() == nullptr) {
        set_state(PlatoonState::kJoining);
        plat_target_[n] = j;
      }
      break;
    case PlatoonState::kJoining: {
      const char* why = j != plat_target_[n] ? "leader" : joinable();
      if (why) {
        event("abort", why, plat_id_[n], static_cast<std::int32_t>(mine.members.size()), 0);
        set_state(PlatoonState::kStandalone);
        break;
      }
      // closed in: the CACC equilibrium gap, 20 % and 2 m of slack
      const double eq = class_g_min_[veh_.cls[n].index()] + kinematics(classes_[veh_.cls[n]].model).tau * veh_.v[n];
      if (ahead.gap > 1.2 * eq + 2.0) break;
      const std::int32_t target = plat_id_[j.index()];
      Platoon& theirs = platoons_[static_cast<std::size_t>(target)];
      const std::int32_t old = plat_id_[n];
      for (VehicleId m : mine.members) {
        theirs.members.push_back(m);
        plat_id_[m.index()] = target;
      }
      platoons_[static_cast<std::size_t>(old)].members.clear();
      set_state(PlatoonState::kFollower);
      event("join", "", target, static_cast<std::int32_t>(theirs.members.size()), 0);
      break;
    }
    case PlatoonState::kFollower: {
      const auto& m = mine.members;
      const auto it = std::find(m.begin(), m.end(), i);
      PSIM_ASSERT(it != m.begin() && it != m.end(), "a follower must be behind its platoon's leader");
      const VehicleId pred = *(it - 1);
      const char* cause = nullptr;
      if (veh_.last_lane_change[n] == ctx_.step || veh_.last_lane_change[pred.index()] == ctx_.step)
        cause = "lane_change";
      else if (!j.valid())
        cause = held_by_signal(i) ? "signal" : "turn";
      else if (j != pred)
        cause = plat_id_[j.index()] == plat_id_[n] || veh_.route[j.index()] == veh_.route[pred.index()] ? "cut_in" : "turn";
      else if (ahead.gap > pc.split_distance)
        cause = "gap";
      if (cause) split_platoon(i, cause);
      break;
    }
  }
}

// Whether a stop line that holds vehicle i is the nearest thing ahead of it on its way.
bool World::held_by_signal(VehicleId i) const {
  const std::size_t n = i.index();
  const LaneId lane = veh_.lane[n];
  bool leaves = false;
  const ConnectionId c = next_connection(i, lane, veh_.route_pos[n], &leaves);
  return c.valid() && stop_line_blocks(net_.connection(c), i, net_.lane(lane).length - veh_.x[n]);
}

// The platoon of i splits ahead of i: i and the members behind it form a new platoon led by
// i, which is "leaving" (its own parameters back) for leaving_time.
void World::split_platoon(VehicleId i, const char* cause) {
  const std::int32_t p = plat_id_[i.index()];
  auto& m = platoons_[static_cast<std::size_t>(p)].members;
  const auto it = std::find(m.begin(), m.end(), i);
  PSIM_ASSERT(it != m.end() && it != m.begin(), "split at a vehicle that is not a follower");
  Platoon rest;
  rest.members.assign(it, m.end());
  m.erase(it, m.end());
  const std::int32_t q = static_cast<std::int32_t>(platoons_.size());
  for (VehicleId v : rest.members) plat_id_[v.index()] = q;
  const std::size_t n = i.index();
  plat_state_[n] = veh_.active[n] ? PlatoonState::kLeaving : PlatoonState::kStandalone;
  plat_since_[n] = ctx_.step;
  plat_events_.push_back({ctx_.step, ctx_.t(), "split", cause, i, p, static_cast<std::int32_t>(m.size()),
                          static_cast<std::int32_t>(rest.members.size())});
  platoons_.push_back(std::move(rest));  // after the last use of m (the vector may move)
  live_platoons_.push_back(q);
}

// Each platoon leader's effective acceleration over the last step and its intent, into the
// ring its followers read info_delay later.
void World::record_leader_info() {
  const std::size_t ring = static_cast<std::size_t>(info_steps_ + 1);
  const std::size_t slot = static_cast<std::size_t>(ctx_.step % (info_steps_ + 1));
  const double inv_dt = 1.0 / ctx_.dt;
  for (const std::int32_t id : live_platoons_) {
    const Platoon& p = platoons_[static_cast<std::size_t>(id)];
    if (p.members.empty()) continue;  // every leader, also of one: a vehicle may join it this step
    const std::size_t n = p.members.front().index();
    const double a = (veh_.v[n] - veh_.v_prev[n]) * inv_dt;
    constexpr double kGo = 0.2;  // m/s^2
    const Intent intent = a > kGo ? Intent::kGo : a < -class_b_[veh_.cls[n].index()] ? Intent::kBrake : Intent::kCruise;
    info_a_[n * ring + slot] = a;
    info_intent_[n * ring + slot] = intent;
  }
}

void World::leader_info(std::size_t n, double* a, Intent* intent) const {
  const Platoon& p = platoons_[static_cast<std::size_t>(plat_id_[n])];
  const std::size_t leader = p.members.front().index();
  const std::size_t ring = static_cast<std::size_t>(info_steps_ + 1);
  // the value recorded info_steps_ steps ago: slot (step - D) mod (D + 1) = (step + 1) mod (D + 1)
  const std::size_t at = static_cast<std::size_t>((ctx_.step + 1) % (info_steps_ + 1));
  *a = info_a_[leader * ring + at];
  *intent = info_intent_[leader * ring + at];
}

void World::check_platoons() const {
  for (const std::int32_t id : live_platoons_) {
    const std::size_t p = static_cast<std::size_t>(id);
    const auto& m = platoons_[p].members;
    if (m.size() > static_cast<std::size_t>(cfg_.platoons.max_size))
      throw InvariantViolation(fmt::format("platoon {} has {} members, more than max_size {}", p, m.size(),
                                           cfg_.platoons.max_size));
    for (std::size_t k = 0; k < m.size(); ++k) {
      const std::size_t n = m[k].index();
      if (!classes_[veh_.cls[n]].cooperative || plat_id_[n] != static_cast<std::int32_t>(p))
        throw InvariantViolation(fmt::format("platoon {}: member {} is not a CACC vehicle of it", p, n));
      if (k == 0) continue;
      if (plat_state_[n] != PlatoonState::kFollower)
        throw InvariantViolation(fmt::format("platoon {}: member {} behind the leader is {}", p, n,
                                             to_string(plat_state_[n])));
    }
  }
}

void World::platoon_crossing(VehicleId i, const Connection& c) {
  const std::size_t n = i.index();
  const Link& link = net_.link(net_.lane(c.from).link);
  std::int32_t size = 1;
  bool in_platoon = false;
  if (plat_id_[n] >= 0) {
    size = static_cast<std::int32_t>(platoons_[static_cast<std::size_t>(plat_id_[n])].members.size());
    in_platoon = size > 1;
  }
  plat_crossings_.push_back({ctx_.t(), link.to.value, i, in_platoon, size});
}

}  // namespace psim
