// Stops on a vehicle's route (SUMO's <stop>: the buses at their bus stops). The next stop of
// a vehicle is an obstacle for it alone, like a red stop line: its front comes to stand at
// the stop's position, in the stop's lane if it got there (lane changes lead it there, sim/
// lane_change.cpp), else in the lane it is in. Standing there (within 1 m, below 0.1 m/s)
// starts the dwell; after `duration` it drives on to the next stop. A stop it drives past
// (more than 1 m) or whose link it leaves is missed and skipped.
#include <algorithm>
#include <cmath>

#include "sim/phases.hpp"
#include "sim/road.hpp"

namespace psim {

namespace {
constexpr double kAtStop = 1.0;  // m, how far from the stop's position counts as there
}

void Road::stop_ahead(VehicleId i, LaneId lane, std::int32_t pos, double offset, Ahead& a) const {
  const std::size_t n = i.index();
  const VehicleStop& st = veh.stop_list[n][static_cast<std::size_t>(veh.next_stop[n])];
  if (st.route_pos != pos || m.junction_lane[lane.index()]) return;
  const double to_stop = offset + std::min(st.pos, m.net.lane(lane).length);
  if (to_stop < -kAtStop) return;  // driven past: update_stops skips it
  // a virtual standing vehicle whose tail is g_min beyond the stop point (as a stop line)
  const double g = std::max(0.0, to_stop + m.profile[veh.cls[n].index()].g_min);
  if (g < room(i, a.leader, a.gap)) a = {VehicleId(), g, a.line};
}

void update_stops(const SimModel& m, const StepContext& ctx, VehicleTable& veh, std::vector<VehicleId>& stopping) {
  std::size_t kept = 0;
  for (const VehicleId i : stopping) {
    const std::size_t n = i.index();
    if (!veh.active[n]) {
      if (veh.arrive_step[n] >= 0) continue;  // left the network (a teleport may bring it back)
      stopping[kept++] = i;
      continue;
    }
    const auto& stops = veh.stop_list[n];
    auto next = [&] {
      veh.stop_until[n] = -1;
      if (static_cast<std::size_t>(++veh.next_stop[n]) >= stops.size()) veh.next_stop[n] = -1;
    };
    if (veh.stop_until[n] >= 0) {
      if (ctx.step + 1 >= veh.stop_until[n]) next();
    } else {
      const VehicleStop& st = stops[static_cast<std::size_t>(veh.next_stop[n])];
      const bool internal = m.junction_lane[veh.lane[n].index()] != 0;
      const double d = std::min(st.pos, m.net.lane(veh.lane[n]).length) - veh.x[n];
      if (veh.route_pos[n] > st.route_pos || (veh.route_pos[n] == st.route_pos && internal) ||
          (veh.route_pos[n] == st.route_pos && d < -kAtStop)) {
        next();  // missed
      } else if (veh.route_pos[n] == st.route_pos && std::abs(d) <= kAtStop && veh.v[n] < 0.1) {
        veh.stop_until[n] = ctx.step + 1 + st.duration;
        if (st.duration == 0) next();
      }
    }
    if (veh.next_stop[n] >= 0) stopping[kept++] = i;
  }
  stopping.resize(kept);
}

}  // namespace psim
