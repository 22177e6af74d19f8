// What the Python package reads of a running simulation beyond the vehicle columns
// (docs/python.md): a lane's or link's vehicles in the last step, a point detector's, and
// every vehicle's place on the map. Functions of the engine's state only.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/engine.hpp"

namespace psim::python {

// SUMO's lane / edge "last step" values: vehicles on it now, their mean speed (m/s; the
// lane's speed limit, the largest of the link's, when there is none), those below 0.1 m/s,
// and the share of the length their bodies cover, in %.
struct OccupancyReading {
  std::int64_t vehicles = 0;
  double mean_speed = 0.0;
  std::int64_t halting = 0;
  double occupancy = 0.0;  // %
  std::vector<std::int32_t> slots;
};
OccupancyReading read_lanes(const Engine& e, const std::vector<LaneId>& lanes);

// SUMO's induction-loop "last step" values of point detector d: the vehicles that were on it
// at some time during the last step (fronts that crossed, bodies over it, tails that left),
// their mean speed (-1: none), and the share of the step it was covered, in %, with each
// vehicle moving at constant speed within the step.
struct DetectorReading {
  std::vector<std::int32_t> slots;
  std::int64_t crossed = 0;  // fronts that crossed it in the last step (detectors.csv's rows)
  double mean_speed = -1.0;
  double occupancy = 0.0;  // %
};
DetectorReading read_detector(const Engine& e, DetectorId d);

// x, y (m) and SUMO's angle (degrees clockwise from north) of every slot, NaN for vehicles
// not in the network and on lanes without a shape.
void vehicle_poses(const Engine& e, double* xya);

}  // namespace psim::python
