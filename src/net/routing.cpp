#include "net/routing.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace psim {

Router::Router(const Network& net) : net_(net), arcs_(net.links.size()), own_cost_(net.links.size(), 0.0) {
  for (std::size_t k = 0; k < net.links.size(); ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (LaneId l : net.links[k].lanes) best = std::min(best, net.lane(l).length / net.lane(l).speed_limit);
    own_cost_[k] = best;
  }
  // One arc per pair of non-internal links joined by a connection: the cheapest one.
  for (const Connection& c : net.connections) {
    const Lane& from = net.lane(c.from);
    const Lane& to = net.lane(c.to);
    if (net.link(from.link).internal || net.link(to.link).internal) continue;
    const double via = c.via.valid() ? net.lane(c.via).length / net.lane(c.via).speed_limit : 0.0;
    const double cost = via + own_cost_[to.link.index()];
    auto& list = arcs_[from.link.index()];
    auto it = std::find_if(list.begin(), list.end(), [&](const Arc& a) { return a.to == to.link.value; });
    if (it == list.end())
      list.push_back({to.link.value, cost});
    else
      it->cost = std::min(it->cost, cost);
  }
}

Route Router::shortest(LinkId from, LinkId to) const {
  const std::size_t n = net_.links.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[from.index()] = own_cost_[from.index()];
  open.push({dist[from.index()], from.value});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    if (u == to.value) break;
    for (const Arc& a : arcs_[static_cast<std::size_t>(u)]) {
      const double nd = d + a.cost;
      // ties broken by the lower link index: the same route on every machine
      if (nd < dist[static_cast<std::size_t>(a.to)] ||
          (nd == dist[static_cast<std::size_t>(a.to)] && u < prev[static_cast<std::size_t>(a.to)])) {
        dist[static_cast<std::size_t>(a.to)] = nd;
        prev[static_cast<std::size_t>(a.to)] = u;
        open.push({nd, a.to});
      }
    }
  }
  Route r;
  if (!std::isfinite(dist[to.index()])) return r;
  for (int k = to.value; k != -1; k = (k == from.value) ? -1 : prev[static_cast<std::size_t>(k)])
    r.links.push_back(LinkId(k));
  std::reverse(r.links.begin(), r.links.end());
  return r;
}

}  // namespace psim
