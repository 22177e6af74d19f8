// The parts of platoon management (sim/platoons.cpp) that run inside other phases: the state
// machine's step on the leader just found (phase 4), the invariant check after that phase,
// and the record of a vehicle crossing a stop line (phase 8).
#pragma once
#include "sim/road.hpp"

namespace psim {

void platoon_step(const Road& road, VehicleTable& veh, PlatoonData& platoons, VehicleId i, const Road::Ahead& ahead);
// A platoon is a contiguous run of CACC vehicles of one id, its members behind the leader
// are followers, and it has at most max_size members; else InvariantViolation.
void check_platoons(const SimModel& m, const VehicleTable& veh, const PlatoonData& platoons);
void platoon_crossing(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, PlatoonData& platoons,
                      VehicleId i, const Connection& c);

}  // namespace psim
