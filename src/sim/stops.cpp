// Stops on a vehicle's route (SUMO's <stop>, issue 6: the buses at their bus stops). The next
// stop of a vehicle is an obstacle for it alone, like a red stop line: its front comes to
// stand at the stop's position, in whatever lane it is. Standing there (within 1 m, below
// 0.1 m/s) starts the dwell; after `duration` it drives on to the next stop. A stop it drives
// past (more than 1 m) or whose link it leaves is missed and skipped.
#include <algorithm>
#include <cmath>

#include "sim/world.hpp"

namespace psim {

namespace {
constexpr double kAtStop = 1.0;  // m, how far from the stop's position counts as there
}

void World::stop_ahead(VehicleId i, LaneId lane, std::int32_t pos, double offset, Ahead& a) const {
  const std::size_t n = i.index();
  const VehicleStop& st = stops_[n][static_cast<std::size_t>(veh_.next_stop[n])];
  if (st.route_pos != pos || net_.link(net_.lane(lane).link).internal) return;
  const double to_stop = offset + std::min(st.pos, net_.lane(lane).length);
  if (to_stop < -kAtStop) return;  // driven past: update_stops skips it
  // a virtual standing vehicle whose tail is g_min beyond the stop point (as a stop line)
  const double g = std::max(0.0, to_stop + class_g_min_[veh_.cls[n].index()]);
  if (g < a.gap) a = {VehicleId(), g};
}

void World::update_stops() {
  std::size_t kept = 0;
  for (const VehicleId i : stopping_) {
    const std::size_t n = i.index();
    if (!veh_.active[n]) {
      if (veh_.arrive_step[n] >= 0) continue;  // left the network (a teleport may bring it back)
      stopping_[kept++] = i;
      continue;
    }
    const auto& stops = stops_[n];
    auto next = [&] {
      veh_.stop_until[n] = -1;
      if (static_cast<std::size_t>(++veh_.next_stop[n]) >= stops.size()) veh_.next_stop[n] = -1;
    };
    if (veh_.stop_until[n] >= 0) {
      if (ctx_.step + 1 >= veh_.stop_until[n]) next();
    } else {
      const VehicleStop& st = stops[static_cast<std::size_t>(veh_.next_stop[n])];
      const bool internal = net_.link(net_.lane(veh_.lane[n]).link).internal;
      const double d = std::min(st.pos, net_.lane(veh_.lane[n]).length) - veh_.x[n];
      if (veh_.route_pos[n] > st.route_pos || (veh_.route_pos[n] == st.route_pos && internal) ||
          (veh_.route_pos[n] == st.route_pos && d < -kAtStop)) {
        next();  // missed
      } else if (veh_.route_pos[n] == st.route_pos && std::abs(d) <= kAtStop && veh_.v[n] < 0.1) {
        veh_.stop_until[n] = ctx_.step + 1 + st.duration;
        if (st.duration == 0) next();
      }
    }
    if (veh_.next_stop[n] >= 0) stopping_[kept++] = i;
  }
  stopping_.resize(kept);
}

}  // namespace psim
