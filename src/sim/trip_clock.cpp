// Phase 8, trip statistics as SUMO's tripinfo defines them (time loss against the allowed
// speed, waiting time and stops below 0.1 m/s; time at a scheduled stop is stopTime, not
// waiting or lost), and the gridlock watch: a vehicle standing for gridlock_time stops the
// run as gridlock, or, under SimConfig::teleport, is due to be teleported (teleport.cpp).
#include <algorithm>
#include <fmt/format.h>

#include "sim/engine.hpp"
#include "sim/phases.hpp"

namespace psim {

namespace {

[[noreturn]] void gridlock(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const VehicleTable& veh,
                           VehicleId i) {
  const std::size_t n = i.index();
  const Lane& lane = m.net.lane(veh.lane[n]);
  const Link& link = m.net.link(lane.link);
  const std::string node = link.to.valid() ? m.net.nodes[link.to.index()].id : std::string("(none)");
  throw Gridlock(fmt::format(
      "gridlock at t = {:.2f} s: vehicle {} (class {}, trip {}) has stood for {:.0f} s on lane '{}' at x = {:.2f} of "
      "{:.2f} m, before node '{}', {} vehicles queued on the lane",
      ctx.t(), i.value, m.classes[veh.cls[n]].name, veh.trip[n], m.cfg.gridlock_time, lane.id, veh.x[n], lane.length,
      node, lanes.order[veh.lane[n].index()].size()));
}

}  // namespace

void account_trips(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh,
                   TeleportData& teleports) {
  const double dt = ctx.dt;
  constexpr double kStopped = 0.1;  // m/s, SUMO's "waiting" speed
  const auto gridlock_steps = static_cast<std::int32_t>(std::min(m.cfg.gridlock_time / dt, 2e9));
  for (std::size_t l = 0; l < lanes.order.size(); ++l) {
    const double v_limit = m.net.lanes[l].speed_limit;
    for (const VehicleId i : lanes.order[l]) {
      const std::size_t n = i.index();
      if (veh.stop_until[n] >= 0) {
        veh.stop_time[n] += dt;
        continue;
      }
      const double v1 = veh.v[n];
      const double v_allowed = std::min(v_limit * veh.speed_factor[n], m.profile[veh.cls[n].index()].v_max);
      veh.time_loss[n] += dt * std::max(0.0, 1.0 - v1 / v_allowed);
      if (v1 < kStopped) {
        veh.waiting[n] += dt;
        if (veh.v_prev[n] >= kStopped) ++veh.stops[n];
        if (++veh.standing[n] > gridlock_steps) {
          if (!m.cfg.teleport) gridlock(m, ctx, lanes, veh, i);
          veh.standing[n] = 0;
          teleports.due.push_back(i);
        }
      } else {
        veh.standing[n] = 0;
      }
    }
  }
}

}  // namespace psim
