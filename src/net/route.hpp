// Routes as link sequences, and the lane plan a vehicle follows along one: on each link of
// the route, from each lane, which connection stays on the route and how far the vehicle
// can drive from the lane start without changing lanes (SUMO's "best lanes"). The plan
// drives mandatory lane changes (sim/lane_change.cpp) and the choice at every lane end.
#pragma once
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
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
  ConnectionId conn;       // invalid: the lane does not continue on the route (last link, or a lane change is due)
  std::int32_t cross = 0;  // lanes to cross where the run ends, to the nearest lane that goes on farther (0: the route ends there)
  double run = 0.0;        // m from the lane start to where this lane (and its continuation) leaves the route
};
static_assert(sizeof(LanePlan) == 16, "a lane plan is two words");

// One flat table per route: the lanes of every route position, position after position, so that
// the per-step look-ups (next_connection, lane changes) read one array, not a vector per link.
// Where every link of the route has the same number of lanes (a grid of one lane a direction),
// position p's lanes start at p times that number and no index is kept: 4 bytes a position, a
// quarter of a city's plans.
struct RoutePlan {
  std::vector<LanePlan> lanes;       // the positions' lanes, position after position, by lane index
  std::vector<std::uint32_t> first;  // per route position, and one past the last: where its lanes
                                     // start (empty where `width` is not 0)
  std::uint32_t positions = 0;       // route positions
  std::uint32_t width = 0;           // lanes of every position where that is one number, else 0
  double length = 0.0;               // m along the route's best lanes, junction lanes included

  std::size_t size() const { return positions; }
  // The lanes of route position p, by lane index within the link.
  std::span<const LanePlan> at(std::size_t p) const {
    if (width != 0) return {lanes.data() + p * width, width};
    return {lanes.data() + first[p], first[p + 1] - first[p]};
  }
  // The largest run of route position p's lanes (a few lanes: not kept, 8 bytes a position
  // on a city's routes).
  double best_run(std::size_t p) const {
    double best = -std::numeric_limits<double>::infinity();
    for (const LanePlan& lp : at(p)) best = std::max(best, lp.run);
    return best;
  }
};

// Plans routes on one network. It reads the lanes and connections from compact tables made
// once, so that planning each of many routes (a city's demand) touches a few cache lines per
// link rather than the network's full records. The network must outlive it.
class RoutePlanner {
 public:
  explicit RoutePlanner(const Network& net);
  // Throws InputError naming the route and the two links if consecutive links are not connected.
  RoutePlan plan(const Route& route) const;

 private:
  struct LaneRow {
    double length;
    VClassMask allow;
    LinkId link;
    int index;
    std::uint32_t out_first, out_end;  // its connections in out_
  };
  struct OutRow {
    ConnectionId id;
    LaneId to;
    double via_length;  // m, of its junction lane (0: none)
  };
  const Network& net_;
  std::vector<LaneRow> lanes_;
  std::vector<OutRow> out_;
};

// The routes vehicles follow, with their plans: first those of a table the owner does not copy
// (a scenario's, which must outlive it: every run of a scenario shares its routes), then those
// added to it one by one.
class RouteTable {
 public:
  // Routes 0 .. routes.size() - 1 are these; only before any add().
  void share(const std::vector<Route>& routes, const std::vector<RoutePlan>& plans) {
    shared_routes_ = &routes;
    shared_plans_ = &plans;
  }
  RouteId add(Route route, RoutePlan plan) {
    routes_.push_back(std::move(route));
    plans_.push_back(std::move(plan));
    return RouteId(static_cast<int>(size() - 1));
  }
  std::size_t size() const { return shared() + routes_.size(); }
  const Route& operator[](std::size_t r) const { return r < shared() ? (*shared_routes_)[r] : routes_[r - shared()]; }
  const Route& route(RouteId r) const { return (*this)[r.index()]; }
  const RoutePlan& plan(RouteId r) const {
    const std::size_t k = r.index();
    return k < shared() ? (*shared_plans_)[k] : plans_[k - shared()];
  }

 private:
  std::size_t shared() const { return shared_routes_ ? shared_routes_->size() : 0; }
  const std::vector<Route>* shared_routes_ = nullptr;
  const std::vector<RoutePlan>* shared_plans_ = nullptr;
  std::vector<Route> routes_;
  std::vector<RoutePlan> plans_;
};

// One route (a planner made for it): for a few routes; many share one RoutePlanner.
RoutePlan plan_route(const Network& net, const Route& route);

}  // namespace psim
