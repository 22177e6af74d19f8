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

struct TripClock {
  double dt = 0.0;                  // s
  std::int32_t gridlock_steps = 0;  // standing longer than this is gridlock

  TripClock(const SimModel& m, const StepContext& ctx);

  // Vehicle n has just moved from speed v0 to v1, where it may drive at v_allowed; true when
  // it has now stood for longer than the gridlock time.
  bool tick(VehicleTable& veh, std::size_t n, double v0, double v1, double v_allowed) const {
    constexpr double kStopped = 0.1;  // m/s, SUMO's "waiting" speed
    if (veh.stop_until[n] >= 0) {
      veh.stop_time[n] += dt;
      return false;
    }
    veh.time_loss[n] += dt * std::max(0.0, 1.0 - v1 / v_allowed);
    if (!(v1 < kStopped)) {
      veh.standing[n] = 0;
      return false;
    }
    veh.waiting[n] += dt;
    if (v0 >= kStopped) ++veh.stops[n];
    return ++veh.standing[n] > gridlock_steps;
  }
};

// A vehicle that stood too long: the run stops as gridlock, or, under SimConfig::teleport, the
// vehicle is due to be teleported (teleport.cpp).
void stood_too_long(const SimModel& m, const StepContext& ctx, const LaneState& lanes, VehicleTable& veh,
                    TeleportData& teleports, VehicleId i);

}  // namespace psim
