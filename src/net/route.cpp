#include "net/route.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

RoutePlan plan_route(const Network& net, const Route& route) {
  if (route.links.empty()) throw InputError(fmt::format("route '{}' has no links", route.id));
  const std::size_t n = route.links.size();
  RoutePlan plan;
  std::vector<std::vector<LanePlan>> at(n);  // at[route position][lane index], built backwards
  // Backwards from the destination: a lane's run is its own length plus the best run it
  // can reach through one of its connections onto the next link of the route.
  // a lane the route's class may not use never continues (its run is hugely negative)
  constexpr double kClosed = -1e18;
  auto allowed = [&](LaneId l) { return (net.lane(l).allow & route.vclass) != 0; };
  const Link& last = net.link(route.links[n - 1]);
  for (LaneId l : last.lanes) at[n - 1].push_back({ConnectionId(), allowed(l) ? net.lane(l).length : kClosed});
  for (std::size_t p = n - 1; p-- > 0;) {
    const Link& link = net.link(route.links[p]);
    const Link& next_link = net.link(route.links[p + 1]);
    // A lane of the next link that does not continue on the route is entered only if it is
    // long enough for the lane changes it then needs (kPerChange m each); else the vehicle
    // changes lanes on this link, and waits at its end if it must (as SUMO).
    constexpr double kPerChange = 20.0;  // m
    auto changes_needed = [&](const Lane& t) {
      int best_d = 1 << 20;
      for (LaneId q : next_link.lanes) {
        const Lane& ql = net.lane(q);
        if (at[p + 1][static_cast<std::size_t>(ql.index)].run > ql.length + 1e-9)
          best_d = std::min(best_d, std::abs(ql.index - t.index));
      }
      return best_d == (1 << 20) ? 0 : best_d;  // 0: no lane goes on (the route ends there)
    };
    bool any = false, any_fit = false;
    std::vector<LanePlan> fit, all;
    for (LaneId l : link.lanes) {
      const Lane& lane = net.lane(l);
      LanePlan best{ConnectionId(), allowed(l) ? lane.length : kClosed}, best_fit = best;
      for (ConnectionId cid : lane.out) {
        const Connection& c = net.connection(cid);
        if (!allowed(l) || !allowed(c.to) || net.lane(c.to).link != route.links[p + 1]) continue;
        const Lane& t = net.lane(c.to);
        const double via = c.via.valid() ? net.lane(c.via).length : 0.0;
        const double run = lane.length + via + at[p + 1][static_cast<std::size_t>(t.index)].run;
        if (!best.conn.valid() || run > best.run) best = {cid, run};
        if (t.length >= kPerChange * changes_needed(t) && (!best_fit.conn.valid() || run > best_fit.run))
          best_fit = {cid, run};
      }
      any = any || best.conn.valid();
      any_fit = any_fit || best_fit.conn.valid();
      all.push_back(best);
      fit.push_back(best_fit);
    }
    if (!any)
      throw InputError(fmt::format("route '{}': link '{}' has no connection to the next link '{}'", route.id,
                                   link.id, next_link.id));
    at[p] = any_fit ? fit : all;
  }
  for (const auto& lanes : at) {
    double best = -std::numeric_limits<double>::infinity();
    for (const LanePlan& lp : lanes) best = std::max(best, lp.run);
    plan.best_run.push_back(best);
    plan.first.push_back(static_cast<std::uint32_t>(plan.lanes.size()));
    plan.lanes.insert(plan.lanes.end(), lanes.begin(), lanes.end());
  }
  plan.first.push_back(static_cast<std::uint32_t>(plan.lanes.size()));
  plan.length = std::max(0.0, plan.best_run.front());
  return plan;
}

}  // namespace psim
