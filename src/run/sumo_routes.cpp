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

// The links of request k into `route`, or a problem.
void read_links(const SumoNetwork& net, const Router& router, const RouteRequest& q, std::size_t k, Route& route,
                std::vector<RouteProblem>& problems) {
  route.id = q.id;
  route.vclass = q.vclass;
  if (q.links) {
    route.links = *q.links;
    return;
  }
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
  }
}

// task(k, problems of this thread) for k = 0 .. n - 1, in blocks handed out to whichever thread
// is free; the problems come back in the order of k.
template <typename Task>
std::vector<RouteProblem> for_each_route(std::size_t n, int threads, const Task& task) {
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  const std::size_t size = std::min(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(1, blocks));
  std::vector<std::vector<RouteProblem>> found(size);
  Workers team(static_cast<int>(size));
  std::atomic<std::size_t> next{0};
  team.run([&](int part) {
    for (std::size_t b; (b = next.fetch_add(1)) < blocks;)
      for (std::size_t k = b * kBlock; k < std::min(n, (b + 1) * kBlock); ++k)
        task(k, found[static_cast<std::size_t>(part)]);
  });
  std::vector<RouteProblem> problems;
  for (auto& f : found) problems.insert(problems.end(), std::make_move_iterator(f.begin()), std::make_move_iterator(f.end()));
  std::sort(problems.begin(), problems.end(),
            [](const RouteProblem& a, const RouteProblem& b) { return a.request < b.request; });
  return problems;
}

}  // namespace

std::vector<RouteProblem> read_routes(const SumoNetwork& net, const Router& router,
                                      std::span<const RouteRequest> requests, int threads, std::vector<Route>& routes) {
  routes.assign(requests.size(), Route{});
  return for_each_route(requests.size(), threads, [&](std::size_t k, std::vector<RouteProblem>& problems) {
    read_links(net, router, requests[k], k, routes[k], problems);
  });
}

void plan_routes(const RoutePlanner& planner, const std::vector<Route>& routes, int threads,
                 std::vector<RoutePlan>& plans, std::vector<RouteProblem>& problems) {
  plans.assign(routes.size(), RoutePlan{});
  std::vector<char> missing_edge(routes.size(), 0);  // read_routes' problems: their routes are empty
  for (const RouteProblem& p : problems) missing_edge[p.request] = 1;
  std::vector<RouteProblem> more =
      for_each_route(routes.size(), threads, [&](std::size_t k, std::vector<RouteProblem>& found) {
        if (missing_edge[k]) return;
        try {
          plans[k] = planner.plan(routes[k]);
        } catch (const InputError& e) {
          found.push_back({k, "", e.diagnostics().front().message});
        }
      });
  const auto middle =
      problems.insert(problems.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  std::inplace_merge(problems.begin(), middle, problems.end(),
                     [](const RouteProblem& a, const RouteProblem& b) { return a.request < b.request; });
}

}  // namespace psim
