#include "net/routing.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

#include "core/workers.hpp"

namespace psim {

namespace {

// A monotone priority queue on travel times (a radix heap): a time pushed is never less than
// the last one popped, as in Dijkstra's search, so each entry sits in the bucket of the highest
// bit in which its key differs from the last popped, and moves to lower buckets only when its
// bucket is the lowest left. Keys are the times' bit patterns, which order non-negative doubles
// as their values. Entries of equal time come out in no particular order, which changes no route
// (every arc costs more than nothing: a link's predecessors are all settled before it is).
class TimeQueue {
 public:
  bool empty() const { return size_ == 0; }
  void push(double t, int link) {
    const std::uint64_t k = std::bit_cast<std::uint64_t>(t);
    buckets_[bucket(k)].push_back({k, link});
    ++size_;
  }
  std::pair<double, int> pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty()) ++b;
      auto& from = buckets_[b];
      last_ =
          std::min_element(from.begin(), from.end(), [](const Entry& x, const Entry& y) { return x.key < y.key; })->key;
      for (const Entry& e : from) buckets_[bucket(e.key)].push_back(e);
      from.clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<double>(e.key), e.link};
  }
  void clear() {
    for (auto& b : buckets_) b.clear();
    size_ = 0;
    last_ = 0;
  }

 private:
  struct Entry {
    std::uint64_t key;
    int link;
  };
  std::size_t bucket(std::uint64_t k) const {
    return k == last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(k ^ last_));
  }
  std::array<std::vector<Entry>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace

// The buffers of one search: per link its distance, predecessor and unsettled trips, side by
// side so that a relaxation reads one cache line (reset after each search on the links it
// reached only), the queue, and the links reached.
struct Router::Search {
  struct Node {
    double dist = std::numeric_limits<double>::infinity();
    std::int32_t prev = -1;
    std::int32_t target = 0;  // how many of this search's trips end there, unsettled
  };
  explicit Search(std::size_t links) : node(links) {}
  std::vector<Node> node;
  std::vector<int> touched;
  TimeQueue queue;
};

Router::Router(const Network& net) : own_cost_(net.links.size(), 0.0) {
  const std::size_t n = net.links.size();
  for (std::size_t k = 0; k < n; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (LaneId l : net.links[k].lanes) best = std::min(best, net.lane(l).length / net.lane(l).speed_limit);
    own_cost_[k] = best;
  }
  // The cheapest connection between each pair of links, in the order the connections first
  // join them (the order of the search's relaxations).
  struct Arc {
    int to;
    double cost;
  };
  std::vector<std::vector<Arc>> arcs(n);
  for (const Connection& c : net.connections) {
    const Lane& from = net.lane(c.from);
    const Lane& to = net.lane(c.to);
    if (net.link(from.link).internal || net.link(to.link).internal) continue;
    const double via = c.via.valid() ? net.lane(c.via).length / net.lane(c.via).speed_limit : 0.0;
    const double cost = via + own_cost_[to.link.index()];
    auto& list = arcs[from.link.index()];
    auto it = std::find_if(list.begin(), list.end(), [&](const Arc& a) { return a.to == to.link.value; });
    if (it == list.end())
      list.push_back({to.link.value, cost});
    else
      it->cost = std::min(it->cost, cost);
  }
  arc_begin_.reserve(n + 1);
  arc_begin_.push_back(0);
  for (const auto& list : arcs) {
    for (const Arc& a : list) {
      arc_to_.push_back(a.to);
      arc_cost_.push_back(a.cost);
    }
    arc_begin_.push_back(static_cast<std::int32_t>(arc_to_.size()));
  }
}

void Router::search(LinkId from, std::span<const std::pair<LinkId, std::size_t>> targets, Search& s,
                    std::vector<Route>& routes) const {
  // (raw pointers, read once: the queue's pushes would otherwise reload them)
  Search::Node* node = s.node.data();
  const std::int32_t* arc_begin = arc_begin_.data();
  const std::int32_t* arc_to = arc_to_.data();
  const double* arc_cost = arc_cost_.data();
  std::size_t left = 0;
  for (const auto& [to, _] : targets)
    if (node[to.index()].target++ == 0) ++left;
  s.touched.push_back(from.value);
  node[from.index()].dist = own_cost_[from.index()];
  s.queue.push(node[from.index()].dist, from.value);
  // Dijkstra's search; a target's route is taken when it is settled, when a search for it
  // alone would stop, so that it is the route shortest(from, to) finds.
  while (!s.queue.empty() && left > 0) {
    const auto [d, u] = s.queue.pop();
    const auto uu = static_cast<std::size_t>(u);
    if (d > node[uu].dist) continue;
    if (node[uu].target > 0) {
      node[uu].target = 0;
      --left;
      Route r;
      for (int k = u; k != -1; k = (k == from.value) ? -1 : node[static_cast<std::size_t>(k)].prev)
        r.links.push_back(LinkId(k));
      std::reverse(r.links.begin(), r.links.end());
      // (targets are sorted by link)
      auto [b, e] = std::equal_range(targets.begin(), targets.end(), std::pair{LinkId(u), std::size_t{0}},
                                     [](const auto& x, const auto& y) { return x.first.value < y.first.value; });
      for (auto it = b; it != e; ++it) routes[it->second] = r;
      if (left == 0) break;
    }
    for (std::int32_t a = arc_begin[uu]; a < arc_begin[uu + 1]; ++a) {
      Search::Node& v = node[static_cast<std::size_t>(arc_to[a])];
      const double nd = d + arc_cost[a];
      // ties broken by the lower link index: the same route on every machine
      if (nd < v.dist || (nd == v.dist && u < v.prev)) {
        if (std::isinf(v.dist)) s.touched.push_back(arc_to[a]);
        v.dist = nd;
        v.prev = u;
        s.queue.push(nd, arc_to[a]);
      }
    }
  }
  // unreachable targets keep no links; the buffers are left as they were found
  for (const auto& [to, _] : targets) node[to.index()].target = 0;
  for (int u : s.touched) node[static_cast<std::size_t>(u)] = Search::Node{};
  s.touched.clear();
  s.queue.clear();
}

Route Router::shortest(LinkId from, LinkId to) const {
  Search s(own_cost_.size());
  std::vector<Route> routes(1);
  const std::pair<LinkId, std::size_t> target{to, 0};
  search(from, {&target, 1}, s, routes);
  return std::move(routes[0]);
}

std::vector<Route> Router::shortest(std::span<const std::pair<LinkId, LinkId>> trips, int threads) const {
  std::vector<Route> routes(trips.size());
  // the trips' slots in `routes` grouped by origin, and by destination within a group
  std::vector<std::size_t> order(trips.size());
  for (std::size_t k = 0; k < trips.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tuple(trips[a].first.value, trips[a].second.value, a) <
           std::tuple(trips[b].first.value, trips[b].second.value, b);
  });
  std::vector<std::pair<LinkId, std::size_t>> targets(trips.size());
  std::vector<std::size_t> group_begin;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || trips[order[k]].first != trips[order[k - 1]].first) group_begin.push_back(k);
    targets[k] = {trips[order[k]].second, order[k]};
  }
  group_begin.push_back(order.size());
  // Origins handed out one at a time to whichever thread is free: each writes its own trips'
  // routes only, so the thread count changes nothing but the time.
  const std::size_t groups = group_begin.size() - 1;
  const std::size_t size = std::min(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(1, groups));
  Workers team(static_cast<int>(size));
  std::atomic<std::size_t> next{0};
  team.run([&](int) {
    Search s(own_cost_.size());
    for (std::size_t g; (g = next.fetch_add(1)) < groups;) {
      const std::size_t b = group_begin[g], e = group_begin[g + 1];
      search(trips[order[b]].first, std::span(targets).subspan(b, e - b), s, routes);
    }
  });
  return routes;
}

}  // namespace psim
