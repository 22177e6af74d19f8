// Platoon management (docs/platoons.md; the paper's Section 5): an explicit state machine per
// CACC vehicle.
//
//   standalone  the leader of a platoon (of size 1 when alone); drives with ACC parameters
//   joining     closing in on the CACC vehicle ahead (the CACC law, no leader information)
//   follower    a member behind the leader: the CACC law with the platoon leader's
//               acceleration and intent as feed-forward (docs/platoons.md)
//   leaving     just split off: ACC parameters again, for `leaving_time`, then standalone
//
// Transitions (sim/platoons.cpp, in the leaders phase, on the nearest thing ahead):
//   standalone -> joining   the vehicle directly ahead is CACC, within join_distance and
//                           join_time_gap, in another platoon, and both platoons fit max_size
//   joining -> follower     the gap has closed to the CACC equilibrium gap (+ 20 %, + 2 m):
//                           the two platoons become one ("join")
//   joining -> standalone   the target is no longer directly ahead or within range ("abort")
//   follower -> leaving     the member changed lane or its predecessor did ("lane_change"), a
//                           stop line now holds it ("signal"), its predecessor went another way
//                           or left the network ("turn"), another vehicle is now between them
//                           ("cut_in"), or the gap grew beyond split_distance ("gap"): the
//                           vehicles ahead stay one platoon, it and those behind form another
//   leaving -> standalone   after leaving_time
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"

namespace psim {

enum class PlatoonState : std::uint8_t { kStandalone, kJoining, kFollower, kLeaving };
const char* to_string(PlatoonState s);

// What the platoon leader broadcasts (docs/platoons.md, "leader information").
enum class Intent : std::uint8_t { kCruise, kGo, kBrake };
const char* to_string(Intent i);

struct PlatoonEvent {
  Step step;
  double t;            // s
  std::string event;   // join, split, abort
  std::string cause;   // split: lane_change, signal, turn, cut_in, gap, arrival; abort: range, size, leader
  VehicleId vehicle;   // the vehicle that joined or where the platoon split
  std::int32_t platoon;       // the platoon it joined, or the one that split
  std::int32_t size_ahead;    // join: size after; split: vehicles ahead of the split
  std::int32_t size_behind;   // split: vehicles from the split vehicle back (0 for join)
};

struct Platoon {
  std::vector<VehicleId> members;  // front first; members[0] is the leader
};

// One vehicle crossing a signalized stop line: inside a platoon (a follower, or a leader with
// followers) or not.
struct PlatoonCrossing {
  double t;
  std::int32_t node;  // index of the node (junction) crossed
  VehicleId vehicle;
  bool in_platoon;
  std::int32_t size;  // of its platoon (1: alone)
};

}  // namespace psim
