// Shortest routes over the link graph by free-flow travel time (length / speed limit,
// junction lanes included): OD demand becomes routes (docs/scenarios.md).
#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "net/network.hpp"
#include "net/route.hpp"

namespace psim {

class Router {
 public:
  explicit Router(const Network& net);
  // The fastest route from the start of `from` to the end of `to`; no links if unreachable.
  // Dijkstra's search; of two routes of equal cost, the one through the lower link index.
  Route shortest(LinkId from, LinkId to) const;
  // The routes of many (from, to) trips, in their order, the same as shortest() gives each:
  // one search per origin settles all of its destinations, and the origins are searched on
  // `threads` threads.
  std::vector<Route> shortest(std::span<const std::pair<LinkId, LinkId>> trips, int threads) const;
  // The links a connection leads to from `from` (neither inside a junction), each once.
  std::span<const std::int32_t> next_links(LinkId from) const {
    return {arc_to_.data() + arc_begin_[from.index()], arc_to_.data() + arc_begin_[from.index() + 1]};
  }

 private:
  struct Search;  // one search's buffers, reused
  // From `from` until every link of `targets` (destination, slot in `routes`; sorted by
  // destination) is settled; each one's route goes to its slots.
  void search(LinkId from, std::span<const std::pair<LinkId, std::size_t>> targets, Search& s,
              std::vector<Route>& routes) const;

  // Arcs per link, in compressed rows: one per pair of non-internal links joined by a
  // connection, costing the junction lane and the target link at their speed limits (s).
  std::vector<std::int32_t> arc_begin_;  // links + 1
  std::vector<std::int32_t> arc_to_;
  std::vector<double> arc_cost_;
  std::vector<double> own_cost_;  // per link, s
};

}  // namespace psim
