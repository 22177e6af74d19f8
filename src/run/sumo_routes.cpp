#include "run/sumo_routes.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "core/diag.hpp"
#include "core/strings.hpp"
#include "core/workers.hpp"

namespace psim {

namespace {

// The link named `name` that a connection leads to from `prev` (invalid: none).
LinkId next_named(const Network& net, const Router& router, LinkId prev, std::string_view name) {
  for (const std::int32_t l : router.next_links(prev))
    if (net.links[static_cast<std::size_t>(l)].id == name) return LinkId(l);
  return LinkId();
}

// Request k into routes[k] and plans[k], or a problem.
void prepare(const SumoNetwork& net, const Router& router, const RoutePlanner& planner, const RouteRequest& q,
             std::size_t k, Route& route, RoutePlan& plan, std::vector<RouteProblem>& problems) {
  route.id = q.id;
  route.vclass = q.vclass;
  if (q.links) {
    route.links = *q.links;
  } else {
    // each edge among the last one's successors first, else by the network's index (a route
    // with a gap, which the planner then reports)
    std::size_t words = 0;
    for_each_word(q.text, [&](std::string_view) { ++words; });
    route.links.reserve(words);
    std::string_view missing;
    for_each_word(q.text, [&](std::string_view e) {
      if (!missing.empty()) return;
      if (!route.links.empty())
        if (const LinkId l = next_named(net.net, router, route.links.back(), e); l.valid()) {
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

std::vector<RouteProblem> prepare_routes(const SumoNetwork& net, const Router& router, const RoutePlanner& planner,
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
  Workers team(static_cast<int>(size));
  std::atomic<std::size_t> next{0};
  team.run([&](int part) {
    for (std::size_t b; (b = next.fetch_add(1)) < blocks;)
      for (std::size_t k = b * kBlock; k < std::min(requests.size(), (b + 1) * kBlock); ++k)
        prepare(net, router, planner, requests[k], k, routes[k], plans[k], found[static_cast<std::size_t>(part)]);
  });
  std::vector<RouteProblem> problems;
  for (auto& f : found) problems.insert(problems.end(), std::make_move_iterator(f.begin()), std::make_move_iterator(f.end()));
  std::sort(problems.begin(), problems.end(),
            [](const RouteProblem& a, const RouteProblem& b) { return a.request < b.request; });
  return problems;
}

}  // namespace psim
