// What the kernel of a vehicle sees (model/cf/situation.hpp) behind the nearest thing ahead,
// and the class whose model it uses there: a CACC vehicle uses its own model only behind a
// CACC vehicle, or, with platoon management, only while joining or following (the platoon
// follower's CAH then sees its leader's broadcast acceleration; docs/platoons.md).
#pragma once
#include <algorithm>

#include "sim/road.hpp"

namespace psim {

// A CACC vehicle uses its cooperative (CACC) model while joining or following.
inline bool cooperative_mode(PlatoonState s) { return s == PlatoonState::kJoining || s == PlatoonState::kFollower; }

// The platoon leader's acceleration and intent as follower n receives them (info_delay old).
void leader_info(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, const PlatoonData& platoons,
                 std::size_t n, double* a, Intent* intent);

// The situation of vehicle i behind `a` on a lane with speed limit v_limit, and in `owner`
// the class whose model it uses; without the random draw of a stochastic model (accelerate
// adds the step's draw, so that the lane-change decisions compare the accelerations drivers
// intend). Inline: it runs for every vehicle in every step.
inline Situation situation_for(const SimModel& m, const StepContext& ctx, const VehicleTable& veh,
                               const PlatoonData& platoons, VehicleId i, const Road::Ahead& ahead, double v_limit,
                               ClassId* owner) {
  const std::size_t n = i.index();
  const VehicleId lead = ahead.leader;
  const bool in_platoons = m.cfg.platoons.enabled && veh.plat_id[n] >= 0;
  *owner = in_platoons
               ? m.classes.model_class_in_mode(veh.cls[n], cooperative_mode(veh.plat_state[n]))
               : m.classes.model_class(veh.cls[n], lead.valid() ? veh.cls[lead.index()] : ClassId());
  Situation s;
  s.v = veh.v[n];
  if (lead.valid()) {
    s.v_l = veh.v[lead.index()];
    s.a_l = (s.v_l - veh.v_prev[lead.index()]) * (1.0 / ctx.dt);  // effective, over the last step
  }
  // a platoon follower's feed-forward: the CAH sees the platoon leader's acceleration (the
  // smaller of it and the predecessor's when the leader brakes), docs/platoons.md
  if (in_platoons && lead.valid() && veh.plat_state[n] == PlatoonState::kFollower) {
    double a_leader;
    Intent intent;
    leader_info(m, ctx, veh, platoons, n, &a_leader, &intent);
    s.a_l = intent == Intent::kBrake ? std::min(s.a_l, a_leader) : a_leader;
  }
  s.g = ahead.gap;
  s.v_limit = std::min(v_limit * veh.speed_factor[n], veh.max_speed[n]);
  s.dt = ctx.dt;
  s.has_leader = ahead.gap != Road::kNoGap;
  return s;
}

// The acceleration i's model gives behind `a`, without the random draw (a speed model's over
// max(dt, tau), sim/situation.cpp): what lane changes weigh.
double accel_behind(const Road& road, const PlatoonData& platoons, VehicleId i, const Road::Ahead& a, double v_limit);

}  // namespace psim
