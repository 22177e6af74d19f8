// Phase 7, point detectors (the paper's stop-bar detector): a crossing is recorded when a
// vehicle's front moves from x0 <= p to x1 > p within a step, with the time interpolated
// inside the step on the same motion law the integrator used.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/integrate.hpp"
#include "sim/phases.hpp"

namespace psim {

void record_crossings(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, VehicleId i, LaneId lane,
                      double from, double to, double v0, double a, double v1, DetectorLog& log) {
  const std::size_t n = i.index();
  const bool speed_model = veh.update[n] == Update::kSpeed;
  for (const DetectorId d : m.detectors[lane.index()]) {
    const double p = m.net.detectors[d.index()].pos;
    if (!(from <= p && p < to)) continue;
    const double tau = time_to_cover(v0, a, p - from, ctx.dt, speed_model);
    const double t = ctx.t() + tau;
    const double speed = speed_model ? v1 : v0 + a * tau;
    double& last = log.last_crossing_t[d.index()];
    const double headway = std::isnan(last) ? std::numeric_limits<double>::quiet_NaN() : t - last;
    last = t;
    // the tail passes one length later at the crossing speed (standing on it: sim/signals.cpp)
    constexpr double kCreep = 0.1;  // m/s
    log.last_clear_t[d.index()] = t + veh.length[n] / std::max(speed, kCreep);
    if (m.net.detectors[d.index()].signal.valid()) continue;
    log.crossings.push_back({d, i, veh.cls[n], ctx.step, t, headway, veh.gap[n], std::max(0.0, speed), a});
  }
}

void detect(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const VehicleTable& veh,
            DetectorLog& log) {
  for (const LaneId lane : m.detector_lanes) {
    // a vehicle whose front is not beyond the lane's first detector crossed none
    double first = std::numeric_limits<double>::infinity();
    for (const DetectorId d : m.detectors[lane.index()]) first = std::min(first, m.net.detectors[d.index()].pos);
    for (const VehicleId i : lanes.order[lane.index()]) {
      const std::size_t n = i.index();
      if (veh.x[n] > first)
        record_crossings(m, ctx, veh, i, lane, veh.x_prev[n], veh.x[n], veh.v_prev[n], veh.a[n], veh.v[n], log);
    }
  }
}

}  // namespace psim
