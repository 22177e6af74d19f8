// Routes as link sequences, and the lane plan a vehicle follows along one: on each link of
// the route, from each lane, which connection stays on the route and how far the vehicle
// can drive from the lane start without changing lanes (SUMO's "best lanes"). The plan
// drives mandatory lane changes (sim/lane_change.cpp) and the choice at every lane end.
#pragma once
#include <string>
#include <cstdint>
#include <span>
#include <vector>

#include "core/ids.hpp"
#include "net/network.hpp"

namespace psim {

struct Route {
  std::string id;
  std::vector<LinkId> links;  // non-internal links, origin first
  VClassMask vclass = kAllVClasses;  // the class of the vehicles on it: only lanes allowing it are planned
};

struct LanePlan {
  ConnectionId conn;  // invalid: the lane does not continue on the route (last link, or a lane change is due)
  double run = 0.0;   // m from the lane start to where this lane (and its continuation) leaves the route
};

// One flat table per route: the lanes of every route position, position after position, so that
// the per-step look-ups (next_connection, lane changes) read one array, not a vector per link.
struct RoutePlan {
  std::vector<LanePlan> lanes;       // position p's lanes at [first[p], first[p + 1]), by lane index
  std::vector<std::uint32_t> first;  // per route position, and one past the last
  std::vector<double> best_run;      // per route position: the largest run of its lanes
  double length = 0.0;               // m along the route's best lanes, junction lanes included

  std::size_t size() const { return first.empty() ? 0 : first.size() - 1; }
  // The lanes of route position p, by lane index within the link.
  std::span<const LanePlan> at(std::size_t p) const { return {lanes.data() + first[p], first[p + 1] - first[p]}; }
};

// Throws InputError naming the route and the two links if consecutive links are not connected.
RoutePlan plan_route(const Network& net, const Route& route);

}  // namespace psim
