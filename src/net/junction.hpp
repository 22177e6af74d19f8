// Right of way at the junctions of a network built from a scenario file (docs/scenarios.md,
// "Junctions"), derived as netconvert derives it: which connections of a node conflict (their
// paths cross inside the junction, or they merge into one lane), and for each conflicting pair
// who yields, by the node's type:
//   priority          movements from the minor roads yield to those from the major roads (the
//                     incoming links of the highest priority, lanes and speed, or the node's
//                     `major` links); between two of the same rank, a left turn yields to the
//                     opposing traffic, and otherwise the one with the other on its right yields
//   right_before_left every movement yields to traffic from its right, left turns to opposing traffic
//   allway_stop       every vehicle stops at the line, then the first to have stopped goes
//   unregulated       nobody yields
//   traffic_light     the signal decides: a 'G' movement never yields, a 'g' (permissive) one
//                     yields to the conflicting movements that have green, and to a conflicting
//                     'g' one by the priority rules above
// Minor left turns at signals and major-road left turns at priority junctions wait inside the
// junction, halfway along their junction lane (SUMO's internal junction).
#pragma once
#include <vector>

#include "net/network.hpp"

namespace psim {

// Whether the paths of two connections into the same node cross inside it or merge into one
// lane (a right-hand-traffic chord model on the node's approach angles).
bool connections_conflict(const Network& net, ConnectionId a, ConnectionId b);

// Fills state, foes, foe_always and wait of the connections of node n (those whose from-lane
// ends at n), by n's kind; `major` are incoming links of a priority node given as major roads
// (empty: from link priorities, lanes and speeds); `priority` per link.
void derive_right_of_way(Network& net, NodeId n, const std::vector<LinkId>& major, const std::vector<int>& priority);

}  // namespace psim
