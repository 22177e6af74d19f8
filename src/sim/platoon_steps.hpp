// The parts of platoon management (sim/platoons.cpp) that run inside other phases: the state
// machine's step on the leader just found (phase 4), the invariant check after that phase,
// the record of a vehicle crossing a stop line (phase 8), and a teleported vehicle leaving its
// platoon (phase 10).
#pragma once
#include "sim/road.hpp"

namespace psim {

void platoon_step(const Road& road, VehicleTable& veh, PlatoonData& platoons, VehicleId i, const Road::Ahead& ahead);
// A platoon is a contiguous run of CACC vehicles of one id, its members behind the leader
// are followers, and it has at most max_size members; else InvariantViolation.
void check_platoons(const SimModel& m, const VehicleTable& veh, const PlatoonData& platoons);
// Vehicle i leaves its platoon (a teleport): the vehicles behind it form a platoon of their
// own, and i is in none, standalone, until it re-enters (lead_own_platoon).
void leave_platoon(const StepContext& ctx, VehicleTable& veh, PlatoonData& platoons, VehicleId i, const char* cause);
// Vehicle i, in the network, leaves its platoon on request (a command): the vehicles ahead go
// on as they are, those behind form a platoon of their own, and i is alone, "leaving", in a
// platoon of one.
void split_off(const StepContext& ctx, VehicleTable& veh, PlatoonData& platoons, VehicleId i, const char* cause);
void platoon_crossing(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, PlatoonData& platoons,
                      VehicleId i, const Connection& c);

}  // namespace psim
