// The one integrator (paper eqs. 1-2; docs/engine.md): ballistic update for acceleration models with
// stop-inside-the-step, and SUMO's Euler position update for speed-based models.
#pragma once

namespace psim {

struct Motion {
  double v1;   // m/s, speed at t + dt
  double dx;   // m, distance travelled in the step
};

// v(t+dt) = v + a dt, x(t+dt) = x + v dt + a dt^2 / 2 (paper eqs. 1-2); if v + a dt < 0
// the vehicle stops inside the step: dx = -v^2 / (2a), v(t+dt) = 0.
inline Motion ballistic_step(double v, double a, double dt) {
  const double v1 = v + a * dt;
  if (v1 < 0.0) return {0.0, -v * v / (2.0 * a)};
  return {v1, v * dt + 0.5 * a * dt * dt};
}

// Speed-based models: v(t+dt) = max(0, v + a dt), x(t+dt) = x + v(t+dt) dt.
inline Motion euler_speed_step(double v, double a, double dt) {
  double v1 = v + a * dt;
  if (v1 < 0.0) v1 = 0.0;
  return {v1, v1 * dt};
}

// Time within the step at which the front has moved distance d (0 <= d <= dx).
double time_to_cover(double v, double a, double d, double dt, bool speed_model);

}  // namespace psim
