// The mutable simulation state on an immutable network and class table
// (MuJoCo's model/data split): vehicles, per-lane order, signal states, detector records.
// One step is the phase list in step.cpp.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"
#include "model/vehicle_class.hpp"
#include "net/network.hpp"
#include "sim/accel_batch.hpp"
#include "sim/vehicle_table.hpp"

namespace psim {

struct SimConfig {
  double dt = 0.05;          // s, step length
  double lookahead = 1000.0; // m, how far ahead leaders are searched across lanes
  std::uint64_t seed = 0;    // key of the random stream of stochastic models (Krauss dawdling)
};

// One front-bumper crossing of a point detector (SPEC section 3).
struct Crossing {
  DetectorId detector;
  VehicleId vehicle;
  ClassId cls;
  Step step;       // the step during which the front crossed: (t, t + dt]
  double t;        // s, interpolated crossing time
  double headway;  // s, since the previous crossing at this detector (NaN for the first)
  double gap;      // m, gap to the leader at the start of the crossing step (inf: none)
  double speed;    // m/s, at the crossing
  double accel;    // m/s^2, applied during the crossing step
};

// A vehicle that waits to enter the network at its departure step.
struct Departure {
  Step step;
  ClassId cls;
  LaneId lane;
  double x;  // m
  double v;  // m/s
};

class World {
 public:
  World(const Network& net, const ClassTable& classes, SimConfig cfg);

  // Place a vehicle now (initial conditions). Throws InputError if it overlaps.
  VehicleId add_vehicle(ClassId cls, LaneId lane, double x, double v);
  // Insert a vehicle at its departure step, or later if its entry point is occupied.
  void schedule(const Departure& d);

  void step();            // one step of the phase list (step.cpp)
  void run(Step n);       // n steps, then the invariant check on the final state

  const Network& network() const { return net_; }
  const ClassTable& classes() const { return classes_; }
  const VehicleTable& vehicles() const { return veh_; }
  const StepContext& context() const { return ctx_; }
  double time() const { return ctx_.t(); }
  const std::vector<Crossing>& crossings() const { return crossings_; }
  const std::vector<VehicleId>& lane_order(LaneId l) const { return lane_order_[l.index()]; }

  std::int64_t vehicle_updates() const { return vehicle_updates_; }
  std::int64_t delayed_insertions() const { return delayed_insertions_; }
  std::size_t waiting() const { return pending_.size(); }

  // The leader table for the current state; also checks "no collision".
  void find_leaders();

 private:
  // The nearest thing ahead of the k-th vehicle (front first) of lane l, from the state at t.
  struct Ahead {
    VehicleId leader;       // invalid: an obstacle, a holding stop line, or nothing
    double gap = kNoGap;    // m; kNoGap: free road within the look-ahead
  };
  static constexpr double kNoGap = std::numeric_limits<double>::infinity();
  Ahead nearest_ahead(std::size_t l, std::size_t k) const;
  // Records the leader columns; a negative gap is a collision (InvariantViolation).
  void store_leader(VehicleId i, Ahead a) {
    constexpr double kTolerance = 1e-9;  // m, rounding allowance of the no-collision check
    veh_.leader[i.index()] = a.leader;
    veh_.gap[i.index()] = a.gap;
    if (a.gap < -kTolerance) collision(i, a.leader, a.gap);
  }

  // Phases (step.cpp).
  void insert_departures();
  void update_signals();
  void leaders_and_accelerations();
  void integrate_and_move();
  // Detectors on `lane` crossed while the front moved over [from, to) in lane coordinates.
  void detect(VehicleId i, LaneId lane, double from, double to, double v0, double a);

  // Helpers (leaders.cpp).
  bool stop_line_blocks(const Lane& lane, VehicleId i, double dist_to_line) const;
  double obstacle_gap(std::size_t lane, double x) const;
  Ahead leader_beyond(LaneId lane, VehicleId i, double dist_to_end) const;
  void insert_sorted(LaneId lane, VehicleId i);
  [[noreturn]] void collision(VehicleId i, VehicleId j, double gap) const;

  const Network& net_;
  const ClassTable& classes_;
  SimConfig cfg_;
  StepContext ctx_;
  VehicleTable veh_;
  std::vector<std::vector<VehicleId>> lane_order_;      // per lane, front first (x descending)
  std::vector<std::vector<std::size_t>> lane_obstacles_;  // per lane, obstacle indices, pos descending
  std::vector<std::vector<DetectorId>> lane_detectors_;
  std::vector<std::string> signal_state_;                // per signal, state string at t
  std::vector<double> last_crossing_t_;                  // per detector
  std::vector<Crossing> crossings_;
  std::vector<Departure> pending_;                       // sorted by step
  std::vector<SituationBatch> batches_;                  // per class: the vehicles using its model
  std::vector<std::uint8_t> speed_model_;                // per class: 1 if its model is speed-based
  std::int64_t vehicle_updates_ = 0;
  std::int64_t delayed_insertions_ = 0;
};

// Inline: the common case (a vehicle ahead on the same lane, no obstacle) is a subtraction.
inline World::Ahead World::nearest_ahead(std::size_t l, std::size_t k) const {
  const auto& order = lane_order_[l];
  const double x = veh_.x[order[k].index()];
  Ahead a;
  if (!lane_obstacles_[l].empty()) a.gap = obstacle_gap(l, x);
  if (k > 0) {
    const VehicleId j = order[k - 1];
    const double g = veh_.x[j.index()] - veh_.length[j.index()] - x;
    if (g <= a.gap) a = {j, g};
  } else if (a.gap == kNoGap) {
    a = leader_beyond(LaneId(static_cast<int>(l)), order[k], net_.lanes[l].length - x);
  }
  return a;
}

}  // namespace psim
