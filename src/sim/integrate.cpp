// Phase 6, the one integrator (paper eqs. 1-2; docs/engine.md, step 6), a pass over every
// vehicle on the lanes: the ballistic update with stop inside the step for acceleration
// models, SUMO's Euler update for speed-based models (integrate.hpp), the odometer and the
// trip clock (trip_clock.hpp), in one pass so that each vehicle's columns are read once.
#include "sim/integrate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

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
               Counters& counters, TeleportData& teleports, Scratch& scratch, Workers& workers) {
  const double dt = ctx.dt;
  const TripClock clock(m, ctx);
  const int parts = scratch.lane_parts.count;
  auto part = [&](int p, std::size_t first, std::size_t end) {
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
    for (std::size_t l = first; l < end; ++l) {
      const auto& order = lanes.order[l];
      if (order.empty()) continue;
      const double v_limit = m.net.lanes[l].speed_limit;
      auto move = [&]<bool kFront>(VehicleId i) {
        const std::size_t n = i.index();
        const double v0 = v[n];
        const double a = acc[n];
        Motion mo = update[n] == Update::kSpeed ? euler_speed_step(v0, a, dt) : ballistic_step(v0, a, dt);
        // a negative speed or a non-finite position stops the run with the vehicle
        if (!(mo.v1 >= 0.0) || !std::isfinite(mo.dx))
          throw InvariantViolation(fmt::format(
              "invalid motion at step {} (t = {:.2f} s): vehicle {} with v = {}, a = {} gives v' = {}, dx = {}",
              ctx.step, ctx.t(), i.value, v0, a, mo.v1, mo.dx));
        const double x0 = x[n];
        // the lane's front vehicle does not pass a line that holds it (red, yield, wait point)
        // in this step: the kernel stops at it, and what the discrete step overshoots ends at
        // the line (the others have a vehicle ahead on the lane)
        if constexpr (kFront)
          if (x0 + mo.dx > hold[n]) mo = {0.0, std::max(0.0, hold[n] - x0)};
        x_prev[n] = x0;
        v_prev[n] = v0;
        v[n] = mo.v1;
        x[n] = x0 + mo.dx;
        distance[n] += mo.dx;
        const double v_allowed = std::min(v_limit * speed_factor[n], profile[cls[n].index()].v_max);
        if (clock.tick(trip, n, v0, mo.v1, v_allowed)) stood.push_back(i);
      };
      const VehicleId* ord = order.data();
      const std::size_t count = order.size();
      move.template operator()<true>(ord[0]);
      for (std::size_t k = 1; k < count; ++k) move.template operator()<false>(ord[k]);
      updates += static_cast<std::int64_t>(count);
    }
  };
  for_lane_parts(workers, scratch.lane_parts, part);
  // in lane order: the gridlock watch (it stops the run, or the vehicles are due to teleport)
  for (int p = 0; p < parts; ++p) {
    PartBuffers& own = scratch.parts[static_cast<std::size_t>(p)];
    counters.vehicle_updates += own.vehicle_updates;
    for (VehicleId i : own.stood) stood_too_long(m, ctx, lanes, veh, teleports, i);
  }
}

}  // namespace psim
