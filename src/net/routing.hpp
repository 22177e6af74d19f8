// Shortest routes over the link graph by free-flow travel time (length / speed limit,
// junction lanes included): OD demand becomes routes (docs/scenarios.md).
#pragma once
#include <vector>

#include "net/network.hpp"
#include "net/route.hpp"

namespace psim {

class Router {
 public:
  explicit Router(const Network& net);
  // The fastest route from the start of `from` to the end of `to`; no links if unreachable.
  Route shortest(LinkId from, LinkId to) const;

 private:
  struct Arc {
    int to;
    double cost;  // s, the junction lane and the target link at their speed limits
  };
  const Network& net_;
  std::vector<std::vector<Arc>> arcs_;  // per link
  std::vector<double> own_cost_;        // per link, s
};

}  // namespace psim
