// What a car-following kernel sees: the vehicle's own speed and its leader (docs/engine.md).
// Kernels never see a vehicle, a lane or the world; the engine fills this in.
#pragma once
#include <limits>

namespace psim {

struct Situation {
  double v = 0.0;        // m/s, own speed
  double v_l = 0.0;      // m/s, leader speed (0 for a standing obstacle or a red stop line)
  double g = 0.0;        // m, gap g = x_l - x - l_l (front of this vehicle to the leader's tail)
  double a_l = 0.0;      // m/s^2, leader's effective acceleration over the last step (as SUMO reports it)
  double v_limit = std::numeric_limits<double>::infinity();  // m/s, speed limit of the lane
  double dt = 0.05;      // s, step length (only speed-based models use it)
  double xi = 0.0;       // uniform draw in [0,1) (only stochastic models use it)
  bool has_leader = false;  // false: free road, g/v_l/a_l are ignored
};

// How the integrator applies a kernel's result (MovSim's model category).
enum class ModelKind {
  kAcceleration,  // result is a(t); ballistic update with stop-inside-the-step (paper eqs. 1-2)
  kNextSpeed,     // result is (v(t+dt) - v(t)) / dt of a native speed update (Krauss, as SUMO)
};

}  // namespace psim
