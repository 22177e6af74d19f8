// Vehicle state as structure of arrays (CONVENTIONS "sim"); the index is the VehicleId.
// Slots are never reused: a vehicle that leaves stays in the table, inactive.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"

namespace psim {

struct VehicleTable {
  // Hot state, read and written every step.
  std::vector<double> x;       // m, front bumper, lane-local position
  std::vector<double> x_prev;  // m, x one step earlier, in the coordinates of the lane it was on
  std::vector<double> v;       // m/s, speed
  std::vector<double> a;       // m/s^2, acceleration from the state at t, applied from t to t + dt
                               // (computed for all vehicles before any moves: synchronous update;
                               // no kernel reads another vehicle's a, the CAH uses v - v_prev)
  std::vector<double> v_prev;  // m/s, speed one step earlier (leader acceleration for the CAH)
  std::vector<double> length;  // m
  std::vector<LaneId> lane;
  std::vector<ClassId> cls;
  std::vector<std::uint8_t> speed_model;  // 1: the model used this step is speed-based (Krauss)

  // The nearest thing ahead, found at the start of each step from the state at t. The
  // leader's speed and acceleration are read from its own columns (0 for obstacles).
  std::vector<VehicleId> leader;  // leading vehicle; invalid for an obstacle, a stop line or none
  std::vector<double> gap;        // m, to the leader's tail (obstacle, virtual stop vehicle); inf: none

  // Cold bookkeeping.
  std::vector<std::uint8_t> active;  // 0 once the vehicle has left the network
  std::vector<Step> depart_step;
  std::vector<Step> arrive_step;     // -1 while in the network

  std::size_t size() const { return x.size(); }

  VehicleId push(ClassId c, LaneId l, double pos, double speed, double len, Step now) {
    const VehicleId id(static_cast<std::int32_t>(x.size()));
    x.push_back(pos);
    x_prev.push_back(pos);
    v.push_back(speed);
    a.push_back(0.0);
    v_prev.push_back(speed);
    length.push_back(len);
    lane.push_back(l);
    cls.push_back(c);
    speed_model.push_back(0);
    leader.push_back(VehicleId());
    gap.push_back(std::numeric_limits<double>::infinity());
    active.push_back(1);
    depart_step.push_back(now);
    arrive_step.push_back(-1);
    return id;
  }
};

}  // namespace psim
