// Trip statistics as SUMO's tripinfo defines them, accumulated per vehicle in the integrator's
// pass (phase 6, integrate.cpp): time loss against the allowed speed, waiting time and stops
// below 0.1 m/s (time at a scheduled stop is stopTime, not waiting or lost), and the gridlock
// watch (trip_clock.cpp).
#pragma once
#include <algorithm>
#include <cstdint>

#include "sim/data.hpp"
#include "sim/model.hpp"

namespace psim {

// The columns the clock writes, as raw pointers read once per pass (a store through one
// column would otherwise make the compiler read every column's address again per vehicle).
struct TripColumns {
  const Step* stop_until;
  double* stop_time;
  double* time_loss;
  double* waiting;
  std::int32_t* stops;
  std::int32_t* standing;
  explicit TripColumns(VehicleTable& veh)
      : stop_until(veh.stop_until.data()), stop_time(veh.stop_time.data()), time_loss(veh.time_loss.data()),
        waiting(veh.waiting.data()), stops(veh.stops.data()), standing(veh.standing.data()) {}
};

struct TripClock {
  double dt = 0.0;                  // s
  std::int32_t gridlock_steps = 0;  // standing longer than this is gridlock

  TripClock(const SimModel& m, const StepContext& ctx);

  // Vehicle n has just moved from speed v0 to v1, where it may drive at v_allowed; true when
  // it has now stood for longer than the gridlock time.
  bool tick(const TripColumns& c, std::size_t n, double v0, double v1, double v_allowed) const {
    constexpr double kStopped = 0.1;  // m/s, SUMO's "waiting" speed
    if (c.stop_until[n] >= 0) {
      c.stop_time[n] += dt;
      return false;
    }
    c.time_loss[n] += dt * std::max(0.0, 1.0 - v1 / v_allowed);
    if (!(v1 < kStopped)) {
      c.standing[n] = 0;
      return false;
    }
    c.waiting[n] += dt;
    if (v0 >= kStopped) ++c.stops[n];
    return ++c.standing[n] > gridlock_steps;
  }
};

// A vehicle that stood too long: the run stops as gridlock, or, under SimConfig::teleport, the
// vehicle is due to be teleported (teleport.cpp).
void stood_too_long(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh,
                    TeleportData& teleports, VehicleId i);

}  // namespace psim
