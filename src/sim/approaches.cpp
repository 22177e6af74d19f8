// Phase 2b, approaches (docs/engine.md): for every junction lane that merges into a lane with
// other feeders and has no vehicle on it, the nearest vehicle on its way there. Each lane's
// front vehicle follows its route over empty lanes, as far as it may drive in this step plus
// its braking distance, until a stop line or a wait point inside a junction holds it. A
// vehicle on a junction lane that merges looks these up (Road::merge_leader): with long steps
// a vehicle crosses several short lanes in one step, and one that is still two lanes before
// the merge may reach it first.
#include <algorithm>

#include "sim/lane_parts.hpp"
#include "sim/phases.hpp"
#include "sim/road.hpp"

namespace psim {

void register_approaches(const SimModel& m, const StepContext& ctx, const SignalState& signals,
                         const VehicleTable& veh, LaneState& lanes, Scratch& scratch, Workers& workers) {
  for (const LaneId l : lanes.approached) lanes.approach[l.index()] = {};
  lanes.approached.clear();
  const Road road{m, ctx, veh, lanes, signals};
  const int parts = scratch.lane_parts.count;
  // Each part finds its lanes' front vehicles' ways (reading only), in lane order.
  auto part = [&](int p, std::size_t first, std::size_t end) {
    std::vector<ApproachFound>& found = scratch.parts[static_cast<std::size_t>(p)].approaches;
    found.clear();
    for (const std::size_t l : occupied_in(lanes, first, end)) {
      const VehicleId j = lanes.order[l].front();
      const LaneId from(static_cast<int>(l));
      LaneId lane = from;
      std::int32_t pos = veh.route_pos[j.index()];
      double offset = m.net.lanes[l].length - veh.x[j.index()];  // from j's front to the end of `lane`
      double rest = 0.0;                                           // from the end of `from` to that of `lane`
      // as far as it may get in this step, plus what it needs to stop at its b: farther on, it
      // can still yield, and the vehicles merging see it when it is nearer
      const ClassProfile& pr = m.profile[veh.cls[j.index()].index()];
      const double reach =
          std::min(m.sight, (veh.v[j.index()] + pr.a_max * ctx.dt) * ctx.dt + road.brake_distance(j));
      if (offset + m.to_merging[l] > reach) continue;  // no merge within its reach on any way
      for (int hops = 0; hops < 64 && offset <= reach; ++hops) {
        bool leaves = false;
        const ConnectionId cid = road.next_connection(j, lane, pos, &leaves);
        if (!cid.valid()) break;
        const Connection& c = m.net.connection(cid);
        // it waits at a wait point inside the junction first, or a stop line holds it
        if (c.wait >= 0.0 || road.stop_line_blocks(c, j, offset)) break;
        const LaneId next = c.next();
        if (!lanes.order[next.index()].empty()) break;  // the vehicles there come first
        if (!m.junction_lane[next.index()]) ++pos;
        const double length = m.lane_length[next.index()];
        offset += length;
        rest += length;
        if (m.merging[next.index()]) found.push_back({next, {j, from, rest}, offset});
        lane = next;
      }
    }
  };
  for_lane_parts(workers, scratch.lane_parts, part);
  // In lane order, the nearest of those on their way keeps the entry (the first found of equals).
  for (int p = 0; p < parts; ++p)
    for (const ApproachFound& f : scratch.parts[static_cast<std::size_t>(p)].approaches) {
      Approach& a = lanes.approach[f.lane.index()];
      if (!a.vehicle.valid()) {
        lanes.approached.push_back(f.lane);
        a = f.approach;
      } else if (m.net.lane(a.from).length - veh.x[a.vehicle.index()] + a.rest > f.offset) {
        a = f.approach;
      }
    }
}

}  // namespace psim
