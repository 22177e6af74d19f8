// A vehicle that waits to enter the network, and how its entry lane, position and speed are
// chosen (SUMO's departLane / departPos / departSpeed; docs/sumo.md, "Departures", and
// docs/engine.md, "Insertion").
#pragma once
#include <cstdint>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"
#include "sim/vehicle_table.hpp"

namespace psim {

// When `lane` is not given (invalid):
enum class DepartLane : std::uint8_t {
  kBest,    // on the route's first link, the lane that continues farthest, then the most room at its start
  kFree,    // the least occupied lane of the first link that allows the class
  kRandom,  // a lane of the first link that allows the class, drawn at each attempt
};

enum class DepartPos : std::uint8_t {
  kBase,        // the tail at the lane start
  kGiven,       // the front at `x` (x < 0: counted back from the lane end)
  kRandom,      // the front uniform on the lane, drawn at each attempt
  kFree,        // the first gap from the lane start where the vehicle fits
  kRandomFree,  // up to 10 random positions, then as kFree
  kLast,        // behind the last vehicle of the lane (at the lane end when it is empty)
};

enum class DepartSpeed : std::uint8_t {
  kGiven,       // `v`, as given: the vehicle waits until it is safe
  kMax,         // the fastest safe speed up to the desired speed
  kDesired,     // the desired speed (speed limit x speed factor, at most v_max), as given
  kSpeedLimit,  // the lane's speed limit (at most v_max), as given
  kRandom,      // uniform below the desired speed, drawn at each attempt, then as kMax
};

struct Departure {
  Step step = 0;
  ClassId cls;
  LaneId lane;                // valid: this lane; invalid: chosen as `lane_choice` says
  double x = 0.0;             // m, front position, with DepartPos::kGiven
  double v = 0.0;             // m/s, with DepartSpeed::kGiven
  RouteId route = RouteId();  // invalid: no route (follow first connections)
  std::int32_t trip = -1;     // demand index, kept in the trip record
  double speed_factor = 1.0;  // desired speed = this times the speed limit (SUMO's speedFactor)
  std::vector<VehicleStop> stops;  // in route order
  DepartLane lane_choice = DepartLane::kBest;
  DepartPos pos = DepartPos::kBase;
  DepartSpeed speed = DepartSpeed::kMax;
  std::uint64_t draw_key = 0;  // the random lane, position and speed: one stream per attempt
                               // (insertion keeps the attempts and the entry point: sim/data.hpp)
};

}  // namespace psim
