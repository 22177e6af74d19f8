#include "net/route.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

RoutePlanner::RoutePlanner(const Network& net) : net_(net) {
  lanes_.reserve(net.lanes.size());
  for (const Lane& l : net.lanes) {
    const auto first = static_cast<std::uint32_t>(out_.size());
    for (ConnectionId cid : l.out) {
      const Connection& c = net.connection(cid);
      out_.push_back({cid, c.to, c.via.valid() ? net.lane(c.via).length : 0.0});
    }
    lanes_.push_back({l.length, l.allow, l.link, l.index, first, static_cast<std::uint32_t>(out_.size())});
  }
}

RoutePlan plan_route(const Network& net, const Route& route) { return RoutePlanner(net).plan(route); }

RoutePlan RoutePlanner::plan(const Route& route) const {
  const Network& net = net_;
  if (route.links.empty()) throw InputError(fmt::format("route '{}' has no links", route.id));
  const std::size_t n = route.links.size();
  // The flat table first (position p's lanes at [first[p], first[p + 1]), or at p times the
  // width where all links have as many lanes), then filled backwards from the destination: a
  // lane's run is its own length plus the best run it can reach through one of its
  // connections onto the next link of the route.
  RoutePlan plan;
  plan.positions = static_cast<std::uint32_t>(n);
  const std::size_t width = net.link(route.links[0]).lanes.size();
  const bool uniform = width > 0 && std::all_of(route.links.begin(), route.links.end(),
                                                [&](LinkId l) { return net.link(l).lanes.size() == width; });
  std::uint32_t total = 0;
  if (uniform) {
    plan.width = static_cast<std::uint32_t>(width);
    total = static_cast<std::uint32_t>(n * width);
  } else {
    plan.first.resize(n + 1);
    for (std::size_t p = 0; p < n; ++p) {
      plan.first[p] = total;
      total += static_cast<std::uint32_t>(net.link(route.links[p]).lanes.size());
    }
    plan.first[n] = total;
  }
  plan.lanes.resize(total);
  auto at = [&](std::size_t p) { return plan.lanes.data() + (uniform ? p * width : plan.first[p]); };
  // a lane the route's class may not use never continues (its run is hugely negative)
  constexpr double kClosed = -1e18;
  auto lane = [&](LaneId l) -> const LaneRow& { return lanes_[l.index()]; };
  auto allowed = [&](LaneId l) { return (lane(l).allow & route.vclass) != 0; };
  const Link& last = net.link(route.links[n - 1]);
  for (std::size_t k = 0; k < last.lanes.size(); ++k)
    at(n - 1)[k] = {ConnectionId(), 0, allowed(last.lanes[k]) ? lane(last.lanes[k]).length : kClosed};
  std::vector<int> changes;  // per lane of the next link: the lane changes it needs (reused)
  std::vector<LanePlan> fit;  // per lane of this link: its best connection onto a lane that fits (reused)
  for (std::size_t p = n - 1; p-- > 0;) {
    const Link& link = net.link(route.links[p]);
    const Link& next_link = net.link(route.links[p + 1]);
    const LanePlan* next = at(p + 1);
    // A lane of the next link that does not continue on the route is entered only if it is
    // long enough for the lane changes it then needs (kPerChange m each); else the vehicle
    // changes lanes on this link, and waits at its end if it must (as SUMO). The changes a
    // lane needs: to the nearest lane of its link that continues (0: none does, the route
    // ends there).
    constexpr double kPerChange = 20.0;  // m
    changes.assign(next_link.lanes.size(), 0);
    for (const LaneId t : next_link.lanes) {
      const LaneRow& tl = lane(t);
      int best_d = 1 << 20;
      for (LaneId q : next_link.lanes) {
        const LaneRow& ql = lane(q);
        if (next[static_cast<std::size_t>(ql.index)].run > ql.length + 1e-9)
          best_d = std::min(best_d, std::abs(ql.index - tl.index));
      }
      changes[static_cast<std::size_t>(tl.index)] = best_d == (1 << 20) ? 0 : best_d;
    }
    bool any = false, any_fit = false;
    LanePlan* all = at(p);
    fit.resize(link.lanes.size());
    for (std::size_t k = 0; k < link.lanes.size(); ++k) {
      const LaneId l = link.lanes[k];
      const LaneRow& from = lane(l);
      LanePlan best{ConnectionId(), 0, allowed(l) ? from.length : kClosed}, best_fit = best;
      for (std::uint32_t o = from.out_first; o < from.out_end; ++o) {
        const OutRow& c = out_[o];
        const LaneRow& t = lane(c.to);
        if (!allowed(l) || (t.allow & route.vclass) == 0 || t.link != route.links[p + 1]) continue;
        const double run = from.length + c.via_length + next[static_cast<std::size_t>(t.index)].run;
        const ConnectionId cid = c.id;
        const std::int32_t cross = next[static_cast<std::size_t>(t.index)].cross;
        if (!best.conn.valid() || run > best.run) best = {cid, cross, run};
        if (t.length >= kPerChange * changes[static_cast<std::size_t>(t.index)] &&
            (!best_fit.conn.valid() || run > best_fit.run))
          best_fit = {cid, cross, run};
      }
      any = any || best.conn.valid();
      any_fit = any_fit || best_fit.conn.valid();
      all[k] = best;
      fit[k] = best_fit;
    }
    if (!any)
      throw InputError(fmt::format("route '{}': link '{}' has no connection to the next link '{}'", route.id,
                                   link.id, next_link.id));
    if (any_fit) std::copy(fit.begin(), fit.end(), all);
    // a lane whose run ends here: the lanes to cross to the nearest one that goes on farther
    const int lanes = static_cast<int>(link.lanes.size());
    for (int k = 0; k < lanes; ++k) {
      if (all[k].conn.valid()) continue;
      int d = 1;
      for (; d < lanes; ++d)
        if ((k + d < lanes && all[k + d].run > all[k].run + 1e-9) || (k - d >= 0 && all[k - d].run > all[k].run + 1e-9))
          break;
      all[k].cross = d < lanes ? d : 0;
    }
  }
  plan.length = std::max(0.0, plan.best_run(0));
  return plan;
}

}  // namespace psim
