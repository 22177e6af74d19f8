// The queue-discharge experiment (the paper's Section 3; docs/reproduce.md) on the engine:
// a queue stands behind a stop bar at x = 0 that turns green at t = 0; downstream is
// either free road or a red light at `distance`, modelled as the paper's standing
// blocking vehicle at x_b = distance + g_min + l (ordinary g_min and l).
// Positions reported by this experiment are relative to the stop bar.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {

enum class Downstream { kFree, kRed };
const char* to_string(Downstream d);

struct DischargeConfig {
  Downstream downstream = Downstream::kFree;
  double distance = 300.0;           // m, stop bar to the downstream red light
  std::string equipped = "acc";      // class mixed in at `penetration`
  double penetration = 0.0;          // percent of equipped vehicles, each drawn independently
  std::vector<std::string> pattern;  // explicit queue order (class names or letters), repeated
  double duration = 60.0;            // s, counting window (0, duration]
  double dt = 0.05;                  // s
  int vehicles = 60;                 // queue length
  std::string experiment = "discharge";  // random stream key: (experiment, seed)
  std::uint64_t seed = 1;
  bool record = false;               // keep trajectories (detector records are always kept)
  bool platoons = false;             // platoon management on (docs/platoons.md)
};

// Checks ranges and names; `flag` spelling follows the command line (--amax, ...).
void validate(const DischargeConfig& cfg, const ClassTable& classes);

struct TrajectorySample {
  double t;       // s
  int vehicle;    // queue position, 0 = first at the stop bar
  double x;       // m, front bumper relative to the stop bar
  double v;       // m/s
  double a;       // m/s^2, applied in the step that ended at t (0 at t = 0)
};

struct DischargeResult {
  int count = 0;                    // fronts that crossed the stop bar in (0, duration]
  std::vector<ClassId> queue;       // queue order, front first
  std::vector<Crossing> crossings;  // at the stop bar, in time order
  std::vector<TrajectorySample> trajectories;
  Step steps = 0;
  std::int64_t vehicle_updates = 0;
};

// The queue order, front first: the pattern repeated, or each vehicle equipped with
// probability penetration/100 from the stream (experiment, seed).
std::vector<ClassId> build_queue(const DischargeConfig& cfg, const ClassTable& classes);

// Front positions of a standing queue relative to its first front (0, then negative): each
// vehicle at the g_min of the model it uses behind its leader, so every initial acceleration
// is exactly 0 (the paper's Section 3).
std::vector<double> queue_positions(const std::vector<ClassId>& queue, const ClassTable& classes);

DischargeResult run_discharge(const DischargeConfig& cfg, const ClassTable& classes);

}  // namespace psim
