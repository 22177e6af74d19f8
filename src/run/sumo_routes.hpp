// The distinct routes a SUMO demand asks for, each read from its edges' text (or taken from a
// trip's search) and planned (net/route.hpp), on threads: a city's 50 000 vehicles each have
// their own route. Every route is the same whatever the thread count.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/sumo/net_reader.hpp"
#include "net/route.hpp"
#include "net/routing.hpp"

namespace psim {

// A route vehicles ask for: the links of a trip's search, or else the edge ids of a text.
struct RouteRequest {
  std::string id;
  const std::vector<LinkId>* links = nullptr;
  std::string_view text;  // edge ids, by white space (read when links is null)
  VClassMask vclass = kAllVClasses;
};

// Why a request cannot run: the first edge of its text that the network lacks, or else the
// planner's message.
struct RouteProblem {
  std::size_t request = 0;
  std::string missing_edge;
  std::string plan_error;
};

// routes[k] for request k; the problems in the requests' order (their routes stay empty). A
// route's edges are looked up among the router's links after the last one first (by name),
// then in the network's edge index. The requests' texts are not read afterwards.
std::vector<RouteProblem> read_routes(const SumoNetwork& net, const Router& router,
                                      std::span<const RouteRequest> requests, int threads, std::vector<Route>& routes);

// plans[k] for each route k that read_routes gave no problem, with the planner's problems
// added to `problems` in the requests' order.
void plan_routes(const RoutePlanner& planner, const std::vector<Route>& routes, int threads,
                 std::vector<RoutePlan>& plans, std::vector<RouteProblem>& problems);

}  // namespace psim
