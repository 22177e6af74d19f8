#include "sim/situation.hpp"

#include <algorithm>

namespace psim {

// The value recorded info_steps steps ago, in slot (step - D) mod (D + 1) = (step + 1) mod (D + 1).
void leader_info(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, const PlatoonData& platoons,
                 std::size_t n, double* a, Intent* intent) {
  const Platoon& p = platoons.platoons[static_cast<std::size_t>(veh.plat_id[n])];
  const std::size_t leader = p.members.front().index();
  const std::size_t at = static_cast<std::size_t>((ctx.step + 1) % (m.info_steps + 1));
  *a = veh.info_a[leader * veh.info_ring + at];
  *intent = veh.info_intent[leader * veh.info_ring + at];
}

double accel_behind(const Road& road, const PlatoonData& platoons, VehicleId i, const Road::Ahead& a, double v_limit) {
  ClassId owner;
  Situation s = situation_for(road.m, road.ctx, road.veh, platoons, i, a, v_limit, &owner);
  // A speed model (Krauss) gives the speed change of one step as an acceleration: a speed it
  // must shed within its reaction time tau would read as ten times the braking at 0.1 s steps
  // as at 1 s. Over max(dt, tau) it reads the same at every step length.
  const ClassProfile& p = road.m.profile[owner.index()];
  if (p.update == Update::kSpeed) s.dt = std::max(s.dt, p.tau);
  return accel(road.m.classes[owner].model, s);
}

}  // namespace psim
