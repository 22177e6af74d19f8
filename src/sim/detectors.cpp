// Point detectors (SPEC section 3): a crossing is recorded when a vehicle's front moves
// from x0 <= p to x1 > p within a step, with the time interpolated inside the step on the
// same motion law the integrator used.
#include <cmath>
#include <limits>

#include "sim/integrate.hpp"
#include "sim/world.hpp"

namespace psim {

void World::detect(VehicleId i, LaneId lane, double from, double to, double v0, double a) {
  const std::size_t n = i.index();
  const bool speed_model = veh_.speed_model[n] != 0;
  for (const DetectorId d : lane_detectors_[lane.index()]) {
    const double p = net_.detectors[d.index()].pos;
    if (!(from <= p && p < to)) continue;
    const double tau = time_to_cover(v0, a, p - from, ctx_.dt, speed_model);
    const double t = ctx_.t() + tau;
    const double speed = speed_model ? veh_.v[n] : v0 + a * tau;
    double& last = last_crossing_t_[d.index()];
    const double headway = std::isnan(last) ? std::numeric_limits<double>::quiet_NaN() : t - last;
    last = t;
    crossings_.push_back({d, i, veh_.cls[n], ctx_.step, t, headway,
                          veh_.gap[n],
                          std::max(0.0, speed), a});
  }
}

}  // namespace psim
