#include "net/route.hpp"

#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

RoutePlan plan_route(const Network& net, const Route& route) {
  if (route.links.empty()) throw InputError(fmt::format("route '{}' has no links", route.id));
  const std::size_t n = route.links.size();
  RoutePlan plan;
  plan.at.resize(n);
  // Backwards from the destination: a lane's run is its own length plus the best run it
  // can reach through one of its connections onto the next link of the route.
  // a lane the route's class may not use never continues (its run is hugely negative)
  constexpr double kClosed = -1e18;
  auto allowed = [&](LaneId l) { return (net.lane(l).allow & route.vclass) != 0; };
  const Link& last = net.link(route.links[n - 1]);
  for (LaneId l : last.lanes) plan.at[n - 1].push_back({ConnectionId(), allowed(l) ? net.lane(l).length : kClosed});
  for (std::size_t p = n - 1; p-- > 0;) {
    const Link& link = net.link(route.links[p]);
    bool any = false;
    for (LaneId l : link.lanes) {
      const Lane& lane = net.lane(l);
      LanePlan best{ConnectionId(), allowed(l) ? lane.length : kClosed};
      for (ConnectionId cid : lane.out) {
        const Connection& c = net.connection(cid);
        if (!allowed(l) || !allowed(c.to) || net.lane(c.to).link != route.links[p + 1]) continue;
        const double via = c.via.valid() ? net.lane(c.via).length : 0.0;
        const double run = lane.length + via + plan.at[p + 1][static_cast<std::size_t>(net.lane(c.to).index)].run;
        if (!best.conn.valid() || run > best.run) best = {cid, run};
      }
      any = any || best.conn.valid();
      plan.at[p].push_back(best);
    }
    if (!any)
      throw InputError(fmt::format("route '{}': link '{}' has no connection to the next link '{}'", route.id,
                                   link.id, net.link(route.links[p + 1]).id));
  }
  for (const LanePlan& lp : plan.at[0]) plan.length = std::max(plan.length, lp.run);
  return plan;
}

}  // namespace psim
