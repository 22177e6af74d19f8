// MOBIL, "minimizing overall braking induced by lane changes" (Kesting, Treiber and Helbing
// 2007; Treiber and Kesting, Traffic Flow Dynamics, ch. 14), as a pure kernel on the
// accelerations the car-following model gives before and after a prospective change.
// The engine (sim/lane_change.cpp) finds the vehicles and evaluates the model.
//
//   safety:    a~_n >= -b_safe                 (the new follower need not brake harder)
//              a~_c >= -b_safe                 (nor the changer itself: no cut-in behind a stopped car)
//   incentive: a~_c - a_c + p (a~_n - a_n + a~_o - a_o) > a_th - bias
// c: the changer, n: the new follower, o: the old follower; "~": after the change. `bias`
// is a push towards a lane (mandatory changes use the safety rule alone).
#pragma once

namespace psim {

struct MobilParams {
  double politeness = 0.2;  // p
  double threshold = 0.1;   // a_th, m/s^2
  double b_safe = 4.0;      // m/s^2
};

struct LaneChangeAccels {
  double self_now = 0.0, self_after = 0.0;                  // the changer, m/s^2
  double new_follower_now = 0.0, new_follower_after = 0.0;  // 0 and 0 when there is none
  double old_follower_now = 0.0, old_follower_after = 0.0;  // 0 and 0 when there is none
};

inline bool mobil_safe(const MobilParams& p, const LaneChangeAccels& a) {
  return a.new_follower_after >= -p.b_safe && a.self_after >= -p.b_safe;
}

// The advantage of changing, m/s^2: change when it is > 0 (and the change is safe).
inline double mobil_advantage(const MobilParams& p, const LaneChangeAccels& a, double bias = 0.0) {
  return a.self_after - a.self_now +
         p.politeness * (a.new_follower_after - a.new_follower_now + a.old_follower_after - a.old_follower_now) -
         p.threshold + bias;
}

}  // namespace psim
