// Phase 6, the one integrator (paper eqs. 1-2; docs/engine.md, step 6), a pass over every
// vehicle on the lanes: the ballistic update with stop inside the step for acceleration
// models, SUMO's Euler update for speed-based models (integrate.hpp), the odometer and the
// trip clock (trip_clock.hpp), in one pass so that each vehicle's columns are read once.
#include "sim/integrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/diag.hpp"
#include "sim/lane_parts.hpp"
#include "sim/phases.hpp"
#include "sim/trip_clock.hpp"

namespace psim {

double time_to_cover(double v, double a, double d, double dt, bool speed_model) {
  if (d <= 0.0) return 0.0;
  double tau;
  if (speed_model) {
    const double v1 = std::max(0.0, v + a * dt);
    tau = v1 > 0.0 ? d / v1 : dt;
  } else if (std::abs(a) < 1e-12) {
    tau = v > 0.0 ? d / v : dt;
  } else {
    // v tau + a tau^2 / 2 = d, the root on the forward branch
    const double disc = std::max(0.0, v * v + 2.0 * a * d);
    tau = (std::sqrt(disc) - v) / a;
  }
  return std::clamp(tau, 0.0, dt);
}

void integrate(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh,
               std::size_t in_network, Counters& counters, TeleportData& teleports, Scratch& scratch,
               Workers& workers) {
  const double dt = ctx.dt;
  const TripClock clock(m, ctx);
  const int parts = scratch.lane_parts.count;
  // Vehicles [first, end) of a part (by id), or of lanes [first, end) on one thread.
  auto part = [&]<bool kByLane>(int p, std::size_t first, std::size_t end) {
    std::int64_t& updates = scratch.parts[static_cast<std::size_t>(p)].vehicle_updates;
    std::vector<VehicleId>& stood = scratch.parts[static_cast<std::size_t>(p)].stood;
    updates = 0;
    stood.clear();
    // the columns as raw pointers, read once (no vehicle is added or removed in this phase)
    const TripColumns trip(veh);
    double* x = veh.x.data();
    double* x_prev = veh.x_prev.data();
    double* v = veh.v.data();
    double* v_prev = veh.v_prev.data();
    double* distance = veh.distance.data();
    const double* acc = veh.a.data();
    const double* hold = veh.hold.data();
    const double* speed_factor = veh.speed_factor.data();
    const Update* update = veh.update.data();
    const ClassId* cls = veh.cls.data();
    const ClassProfile* profile = m.profile.data();
    // kHeld: it may be held by a line, as a lane's front vehicle (the leaders phase gives every
    // other vehicle no line, so this only skips a comparison that cannot hold)
    auto move = [&]<bool kHeld>(std::size_t n, double v_limit) {
      const double v0 = v[n];
      const double a = acc[n];
      Motion mo = update[n] == Update::kSpeed ? euler_speed_step(v0, a, dt) : ballistic_step(v0, a, dt);
      // a negative speed or a non-finite position stops the run with the vehicle
      if (!(mo.v1 >= 0.0) || !std::isfinite(mo.dx))
        throw InvariantViolation(fmt::format(
            "invalid motion at step {} (t = {:.2f} s): vehicle {} with v = {}, a = {} gives v' = {}, dx = {}", ctx.step,
            ctx.t(), veh.key[n], v0, a, mo.v1, mo.dx));
      const double x0 = x[n];
      // a lane's front vehicle does not pass a line that holds it (red, yield, wait point) in
      // this step: the kernel stops at it, and what the discrete step overshoots ends at the line
      if constexpr (kHeld)
        if (x0 + mo.dx > hold[n]) mo = {0.0, std::max(0.0, hold[n] - x0)};
      x_prev[n] = x0;
      v_prev[n] = v0;
      v[n] = mo.v1;
      x[n] = x0 + mo.dx;
      distance[n] += mo.dx;
      const double v_allowed = std::min(v_limit * speed_factor[n], profile[cls[n].index()].v_max);
      if (clock.tick(trip, n, v0, mo.v1, v_allowed)) stood.push_back(VehicleId(static_cast<std::int32_t>(n)));
    };
    if constexpr (kByLane) {
      for (const std::size_t l : occupied_in(lanes, first, end)) {
        const auto& order = lanes.order[l];
        const double v_limit = m.lane_speed_limit[l];
        const VehicleId* ord = order.data();
        const std::size_t count = order.size();
        move.template operator()<true>(ord[0].index(), v_limit);
        for (std::size_t k = 1; k < count; ++k) move.template operator()<false>(ord[k].index(), v_limit);
        updates += static_cast<std::int64_t>(count);
      }
    } else {
      const LaneId* lane = veh.lane.data();
      const std::uint8_t* active = veh.active.data();
      const double* speed_limit = m.lane_speed_limit.data();
      for (std::size_t n = first; n < end; ++n) {
        if (!active[n]) continue;  // (every vehicle on a lane is active, and no other)
        move.template operator()<true>(n, speed_limit[lane[n].index()]);
        ++updates;
      }
    }
  };
  // One part goes lane by lane where the lanes and their vehicles are fewer than the slots
  // (most slots are of vehicles that left) or where the lanes with vehicles hold many each (a
  // queue, a ring: the vehicles in lane order, only the front one held by a line), else over
  // the slots, which reads each column in sequence (docs/engine.md, "Threads": the 50k grid's
  // phase 0.057 s so, 0.082 s by lane).
  constexpr std::size_t kManyPerLane = 8;
  const bool by_lane = parts == 1 && (lanes.order.size() + in_network < veh.size() ||
                                      in_network >= kManyPerLane * lanes.occupied.size());
  if (by_lane) {
    part.template operator()<true>(0, 0, lanes.order.size());
  } else if (parts == 1) {
    part.template operator()<false>(0, 0, veh.size());
  } else {
    // Each vehicle moves on its own, so the parts are ranges of vehicle ids, cut at whole
    // cache lines: a thread writes no line of a column that another writes (parts of lanes
    // would share nearly every line, their vehicles' ids being mixed).
    const std::size_t size = veh.size();
    constexpr std::size_t kLine = 64;  // vehicles: a cache line of the narrowest column written
    auto bound = [&](int p) {
      const std::size_t b = (size * static_cast<std::size_t>(p) / static_cast<std::size_t>(parts) + kLine - 1) / kLine * kLine;
      return std::min(b, size);
    };
    workers.run([&](int p) {
      if (p < parts) part.template operator()<false>(p, bound(p), bound(p + 1));
    });
  }
  // in lane order (as the lanes are, in their order of vehicles): the gridlock watch (it
  // stops the run, or the vehicles are due to teleport)
  std::vector<VehicleId>& stood = scratch.parts[0].stood;
  for (int p = 0; p < parts; ++p) {
    PartBuffers& own = scratch.parts[static_cast<std::size_t>(p)];
    counters.vehicle_updates += own.vehicle_updates;
    if (p > 0) stood.insert(stood.end(), own.stood.begin(), own.stood.end());
  }
  if (!by_lane && stood.size() > 1) {
    auto place = [&](VehicleId i) {
      const auto& order = lanes.order[veh.lane[i.index()].index()];
      return std::pair(veh.lane[i.index()].value, std::find(order.begin(), order.end(), i) - order.begin());
    };
    std::sort(stood.begin(), stood.end(), [&](VehicleId a, VehicleId b) { return place(a) < place(b); });
  }
  for (VehicleId i : stood) stood_too_long(m, ctx, lanes, veh, teleports, i);
}

}  // namespace psim
