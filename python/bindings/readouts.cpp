#include "readouts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "net/geometry.hpp"

namespace psim::python {

OccupancyReading read_lanes(const Engine& e, const std::vector<LaneId>& lanes) {
  OccupancyReading r;
  const VehicleTable& veh = e.vehicles();
  double speed = 0.0, covered = 0.0, length = 0.0, limit = 0.0;
  for (const LaneId l : lanes) {
    const Lane& lane = e.network().lane(l);
    length += lane.length;
    limit = std::max(limit, lane.speed_limit);
    for (const VehicleId i : e.lane_order(l)) {
      const std::size_t n = i.index();
      ++r.vehicles;
      speed += veh.v[n];
      if (veh.v[n] < 0.1) ++r.halting;
      // the body on this lane (a tail still on the lane behind counts where it is)
      covered += std::min(veh.length[n], veh.x[n]);
      r.slots.push_back(i.value);
    }
  }
  r.mean_speed = r.vehicles > 0 ? speed / static_cast<double>(r.vehicles) : limit;
  r.occupancy = length > 0.0 ? 100.0 * std::min(1.0, covered / length) : 0.0;
  return r;
}

DetectorReading read_detector(const Engine& e, DetectorId d) {
  DetectorReading r;
  const Detector& det = e.network().detectors[d.index()];
  const VehicleTable& veh = e.vehicles();
  const double dt = e.context().dt;
  const Step last = e.context().step - 1;
  double speed = 0.0, covered = 0.0;
  auto add = [&](VehicleId i, double time_on) {
    if (std::find(r.slots.begin(), r.slots.end(), i.value) != r.slots.end()) return;
    r.slots.push_back(i.value);
    speed += veh.v[i.index()];
    covered += time_on;
  };
  // on the lane now: over the detector at some time in the step (constant speed within it)
  for (const VehicleId i : e.lane_order(det.lane)) {
    const std::size_t n = i.index();
    const double x1 = veh.x[n], len = veh.length[n];
    if (x1 < det.pos) break;  // front first: the rest are behind it
    const bool same_lane = veh.x_prev[n] <= x1;  // else it came onto this lane during the step
    const double x0 = same_lane ? veh.x_prev[n] : -std::numeric_limits<double>::infinity();
    if (x0 - len > det.pos) continue;  // its tail was past the detector before the step
    const double dx = x1 - x0;
    // the part of the step from the front reaching pos to the tail leaving it
    const double on = dx > 0.0 && std::isfinite(dx) ? std::clamp((det.pos - x0) / dx, 0.0, 1.0) : 0.0;
    const double off = dx > 0.0 && std::isfinite(dx) ? std::clamp((det.pos + len - x0) / dx, 0.0, 1.0) : 1.0;
    add(i, (off - on) * dt);
  }
  // fronts that crossed it in the last step and are elsewhere now
  const std::vector<Crossing>& cr = e.crossings();
  for (auto it = cr.rbegin(); it != cr.rend() && it->step >= last; ++it)
    if (it->detector == d && it->step == last) {
      ++r.crossed;
      add(it->vehicle, std::max(0.0, static_cast<double>(last + 1) * dt - it->t));
    }
  const std::size_t k = r.slots.size();
  if (k > 0) r.mean_speed = speed / static_cast<double>(k);
  r.occupancy = 100.0 * std::min(1.0, covered / dt);
  return r;
}

void vehicle_poses(const Engine& e, double* xya) {
  const VehicleTable& veh = e.vehicles();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t n = 0; n < veh.size(); ++n) {
    double* p = xya + 3 * n;
    const Lane& lane = e.network().lane(veh.lane[n]);
    if (!veh.active[n] || lane.shape.size() < 2) {
      p[0] = p[1] = p[2] = kNaN;
      continue;
    }
    const MapPose pose = pose_on(lane, veh.x[n]);
    p[0] = pose.x;
    p[1] = pose.y;
    p[2] = pose.angle;
  }
}

}  // namespace psim::python
