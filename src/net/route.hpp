// Routes as link sequences, and the lane plan a vehicle follows along one: on each link of
// the route, from each lane, which connection stays on the route and how far the vehicle
// can drive from the lane start without changing lanes (SUMO's "best lanes"). The plan
// drives mandatory lane changes (sim/lane_change.cpp) and the choice at every lane end.
#pragma once
#include <string>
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

struct RoutePlan {
  std::vector<std::vector<LanePlan>> at;  // at[route position][lane index within the link]
  std::vector<double> best_run;           // per route position: the largest run of its lanes
  double length = 0.0;                    // m along the route's best lanes, junction lanes included
};

// Throws InputError naming the route and the two links if consecutive links are not connected.
RoutePlan plan_route(const Network& net, const Route& route);

}  // namespace psim
