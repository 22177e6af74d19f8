// The trip clock's gridlock watch (trip_clock.hpp): a vehicle standing for gridlock_time stops
// the run as gridlock, or, under SimConfig::teleport, is due to be teleported (teleport.cpp).
#include <algorithm>
#include <fmt/format.h>

#include "sim/engine.hpp"
#include "sim/trip_clock.hpp"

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
      ctx.t(), veh.key[n], m.classes[veh.cls[n]].name, veh.trip[n], m.cfg.gridlock_time, lane.id, veh.x[n], lane.length,
      node, lanes.order[veh.lane[n].index()].size()));
}

}  // namespace

TripClock::TripClock(const SimModel& m, const StepContext& ctx)
    : dt(ctx.dt), gridlock_steps(static_cast<std::int32_t>(std::min(m.cfg.gridlock_time / ctx.dt, 2e9))) {}

void stood_too_long(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh,
                    TeleportData& teleports, VehicleId i) {
  if (!m.cfg.teleport) gridlock(m, ctx, lanes, veh, i);
  veh.standing[i.index()] = 0;
  teleports.due.push_back(i);
}

}  // namespace psim
