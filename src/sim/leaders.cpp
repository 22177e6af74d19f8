// Phase "find leaders": for every vehicle, the nearest thing ahead from the state at t:
// the vehicle ahead on its lane, a standing obstacle, a stop line that holds it, or,
// for the first vehicle of a lane, the same beyond the lane end along successor lanes
// up to the look-ahead distance. A red stop line is a standing virtual vehicle whose
// tail lies g_min beyond the line, so that each vehicle stops with its front at the line.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/diag.hpp"
#include "sim/world.hpp"

namespace psim {

bool World::stop_line_blocks(const Lane& lane, VehicleId i, double dist_to_line) const {
  if (!lane.stop) return false;
  const char s = signal_state_[lane.stop->signal.index()][static_cast<std::size_t>(lane.stop->link_index)];
  if (!is_stop_state(s)) return false;
  if (s != 'y') return true;
  // yellow: stop if the line can be reached at the comfortable deceleration b, else go
  const double v = veh_.v[i.index()];
  const double b = kinematics(classes_[veh_.cls[i.index()]].model).b;
  return v * v / (2.0 * b) <= dist_to_line;
}

double World::obstacle_gap(std::size_t lane, double x) const {
  double gap = kNoGap;
  for (std::size_t q : lane_obstacles_[lane]) {
    const Obstacle& o = net_.obstacles[q];
    if (o.pos >= x) gap = std::min(gap, o.pos - o.length - x);
  }
  return gap;
}

World::Ahead World::leader_beyond(LaneId lane_id, VehicleId i, double dist_to_end) const {
  const double g_min = kinematics(classes_[veh_.cls[i.index()]].model).g_min;
  const Lane* lane = &net_.lane(lane_id);
  double offset = dist_to_end;  // distance from the front of i to the end of `lane`
  for (int hops = 0; hops < 64; ++hops) {
    if (stop_line_blocks(*lane, i, offset)) {
      return {VehicleId(), offset + g_min};
    }
    if (!lane->next.valid() || offset > cfg_.lookahead) return {};
    const LaneId next_id = lane->next;
    const Lane& next = net_.lane(next_id);
    // the rearmost vehicle and the rearmost obstacle of the next lane
    double best = std::numeric_limits<double>::infinity();
    const auto& order = lane_order_[next_id.index()];
    VehicleId who;
    if (!order.empty() && order.back() != i) {
      who = order.back();
      best = offset + veh_.x[who.index()] - veh_.length[who.index()];
    }
    const auto& obs = lane_obstacles_[next_id.index()];
    if (!obs.empty()) {
      const Obstacle& o = net_.obstacles[obs.back()];
      const double g = offset + o.pos - o.length;
      if (g < best) {
        best = g;
        who = VehicleId();
      }
    }
    if (std::isfinite(best)) return {who, best};
    offset += next.length;
    lane = &next;
  }
  return {};
}

void World::collision(VehicleId i, VehicleId j, double gap) const {
  const auto& c = classes_[veh_.cls[i.index()]];
  std::string other = j.valid() ? fmt::format("vehicle {} (x = {:.6f} m, v = {:.6f} m/s)", j.value,
                                              veh_.x[j.index()], veh_.v[j.index()])
                                : std::string("an obstacle or stop line");
  throw InvariantViolation(fmt::format(
      "collision at step {} (t = {:.2f} s): vehicle {} (class {}, lane '{}', x = {:.6f} m, v = {:.6f} m/s, "
      "a = {:.6f} m/s^2) has gap {:.6f} m to {}",
      ctx_.step, ctx_.t(), i.value, c.name, net_.lane(veh_.lane[i.index()]).id, veh_.x[i.index()],
      veh_.v[i.index()], veh_.a[i.index()], gap, other));
}

void World::find_leaders() {
  for (std::size_t l = 0; l < lane_order_.size(); ++l)
    for (std::size_t k = 0; k < lane_order_[l].size(); ++k) store_leader(lane_order_[l][k], nearest_ahead(l, k));
}

}  // namespace psim
