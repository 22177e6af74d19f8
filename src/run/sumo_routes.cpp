#include "run/sumo_routes.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "core/diag.hpp"
#include "core/strings.hpp"
#include "core/workers.hpp"

namespace psim {

namespace {

// The normal links each link's lanes lead to (each once), as one table: link l's at
// [first[l], first[l + 1]). A route's next edge is nearly always among these few, found by
// comparing names, without the hash look-up of the network's edge index.
struct Successors {
  std::vector<std::uint32_t> first;
  std::vector<LinkId> next;

  explicit Successors(const Network& net) {
    first.reserve(net.links.size() + 1);
    for (const Link& link : net.links) {
      first.push_back(static_cast<std::uint32_t>(next.size()));
      const std::size_t begin = next.size();
      for (const LaneId l : link.lanes)
        for (const ConnectionId c : net.lane(l).out) {
          const LinkId to = net.lane(net.connection(c).to).link;
          if (!net.link(to).internal &&
              std::find(next.begin() + static_cast<std::ptrdiff_t>(begin), next.end(), to) == next.end())
            next.push_back(to);
        }
    }
    first.push_back(static_cast<std::uint32_t>(next.size()));
  }

  // The link named `name` that follows `prev` (invalid: none of its successors has that name).
  LinkId named(const Network& net, LinkId prev, std::string_view name) const {
    for (std::uint32_t k = first[prev.index()]; k < first[prev.index() + 1]; ++k)
      if (net.link(next[k]).id == name) return next[k];
    return LinkId();
  }
};

// Request k into routes[k] and plans[k], or a problem.
void prepare(const SumoNetwork& net, const Successors& successors, const RoutePlanner& planner, const RouteRequest& q,
             std::size_t k, Route& route, RoutePlan& plan, std::vector<RouteProblem>& problems) {
  route.id = q.id;
  route.vclass = q.vclass;
  if (q.links) {
    route.links = *q.links;
  } else {
    // each edge among the last one's successors first, else by the network's index (a route
    // with a gap, which the planner then reports)
    std::size_t words = 0;
    for_each_word(*q.text, [&](std::string_view) { ++words; });
    route.links.reserve(words);
    std::string_view missing;
    for_each_word(*q.text, [&](std::string_view e) {
      if (!missing.empty()) return;
      if (!route.links.empty())
        if (const LinkId l = successors.named(net.net, route.links.back(), e); l.valid()) {
          route.links.push_back(l);
          return;
        }
      if (const LinkId* l = net.edge(e))
        route.links.push_back(*l);
      else
        missing = e;
    });
    if (!missing.empty()) {
      problems.push_back({k, std::string(missing), ""});
      route.links.clear();
      return;
    }
  }
  try {
    plan = planner.plan(route);
  } catch (const InputError& e) {
    problems.push_back({k, "", e.diagnostics().front().message});
  }
}

}  // namespace

std::vector<RouteProblem> prepare_routes(const SumoNetwork& net, const RoutePlanner& planner,
                                         std::span<const RouteRequest> requests, int threads,
                                         std::vector<Route>& routes, std::vector<RoutePlan>& plans) {
  routes.assign(requests.size(), Route{});
  plans.assign(requests.size(), RoutePlan{});
  // blocks of requests handed out to whichever thread is free; each writes its own slots and
  // its own problems, which are put in the requests' order at the end
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (requests.size() + kBlock - 1) / kBlock;
  const std::size_t size = std::min(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(1, blocks));
  std::vector<std::vector<RouteProblem>> found(size);
  const Successors successors(net.net);
  Workers team(static_cast<int>(size));
  std::atomic<std::size_t> next{0};
  team.run([&](int part) {
    for (std::size_t b; (b = next.fetch_add(1)) < blocks;)
      for (std::size_t k = b * kBlock; k < std::min(requests.size(), (b + 1) * kBlock); ++k)
        prepare(net, successors, planner, requests[k], k, routes[k], plans[k], found[static_cast<std::size_t>(part)]);
  });
  std::vector<RouteProblem> problems;
  for (auto& f : found) problems.insert(problems.end(), std::make_move_iterator(f.begin()), std::make_move_iterator(f.end()));
  std::sort(problems.begin(), problems.end(),
            [](const RouteProblem& a, const RouteProblem& b) { return a.request < b.request; });
  return problems;
}

}  // namespace psim
