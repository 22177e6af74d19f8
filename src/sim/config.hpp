// Everything that configures one run of the engine (docs/engine.md): the step length, the
// look-ahead, the random key, lane changing, platoon management, and what the engine does on
// gridlock and collisions. Readers fill it in; the engine only reads it.
#pragma once
#include <cstdint>
#include <string>

#include "core/time.hpp"
#include "model/lane_change/mobil.hpp"

namespace psim {

// Lane changing (sim/lane_change.cpp): MOBIL for discretionary changes, and mandatory
// changes towards the lanes that continue on the route.
struct LaneChangeConfig {
  bool enabled = true;
  MobilParams mobil;
  double interval = 0.5;                // s, each vehicle considers a change this often (staggered)
  double discretionary_interval = 0.0;  // s, and a discretionary one this often (0: at every consideration)
  double cooldown = 3.0;                // s, no discretionary change this soon after the last one
  double mandatory_distance = 250.0;    // m, a lane that leaves the route within this is left
  bool distance_per_lane = false;       // and within that times the lanes to cross at its end (SUMO)
  double b_safe_mandatory = 8.0;        // m/s^2, MOBIL's b_safe for mandatory changes (drivers accept
                                        // shorter gaps when they must leave the lane)
  double force_after = 10.0;            // s standing at the lane end, after which any gap the new
                                        // follower can stop behind is taken
  // A moving vehicle whose mandatory change a moving vehicle beside it on the target lane
  // blocks slows down to fall in behind that one, spread over half the time its own lane still
  // lasts at its speed, at most at its comfortable deceleration (SUMO's LC2013 adapts its speed
  // so; false: it waits for a gap to pass by). sim/lane_change.cpp
  bool fall_behind_blocker = false;
  // The vehicle behind on the target lane of an urgent mandatory change that it blocks slows
  // down, no harder than its comfortable deceleration, to let the changer in: following the
  // changer as if it were ahead already, when one second of braking at that deceleration opens
  // the gap the follower needs behind it, or braking at it when the time the changer has left
  // would (SUMO's LC2013 asks the follower so; false: only the changer adapts). Urgent: the
  // changer's lane leaves its route within its look-ahead speed times 10 s (a change to the
  // right) or 20 s (to the left) plus twice its length and minimal gap, per lane to cross, as
  // LC2013's strategic urgency. sim/lane_change.cpp
  bool followers_help = false;
  // A discretionary change away from the lanes that go on farthest on the route is made only
  // where the target lane still goes on, less the vehicles ahead on it or on the own lane
  // (their lengths and minimal gaps), at least the urgent distance above times the lanes to
  // the nearest of those lanes plus 2 (LC2013's rule against changes it could not undo in
  // time; false: any lane that is kept will do). sim/lane_change.cpp
  bool stay_near_best = false;
  // A lane that leaves the route within mandatory_distance (per lane to cross) is still kept
  // while it goes on, less the vehicles on the nearest lane the route needs and on the lanes
  // that lane leads on to (their lengths and minimal gaps), at least the urgent distance above
  // per lane to cross (LC2013's strategic look-ahead: a slow vehicle changes late, a long queue
  // on the lane it must reach makes it change early; false: it is left within
  // mandatory_distance). sim/lane_change.cpp
  bool strategic_lookahead = false;
};

// Platoon management (sim/platoons.hpp, docs/platoons.md).
struct PlatoonConfig {
  bool enabled = false;
  double join_distance = 80.0;    // m, largest gap to a CACC vehicle ahead that can be joined
  double join_time_gap = 4.0;     // s, and largest gap / own speed
  int max_size = 8;               // vehicles per platoon
  double split_distance = 100.0;  // m, a follower whose gap grows beyond this leaves
  double info_delay = 0.0;        // s, age of the leader information followers receive
  double leaving_time = 2.0;      // s in "leaving" before a vehicle may join again
};

struct SimConfig {
  double dt = kDefaultDt;     // s, step length
  double lookahead = 1000.0;  // m, how far ahead leaders are searched across lanes (at least each
                              // class's stopping distance: SimModel::sight)
  std::uint64_t seed = 0;     // key of the per-step draws of stochastic models (Krauss dawdling)
  LaneChangeConfig lane_change;
  PlatoonConfig platoons;
  double gridlock_time = 300.0;  // s, a vehicle standing this long stops the run as gridlock
  // What a collision (a negative gap to the leader) does: stop the run as an invariant
  // violation (the paper's experiments), or, as SUMO's --collision.action warn, count it
  // and go on with the follower held behind the leader (SUMO files).
  enum class OnCollision { kStop, kCount };
  OnCollision on_collision = OnCollision::kStop;
  // After gridlock_time standing: false stops the run (Gridlock); true teleports the vehicle
  // along its route as SUMO's --time-to-teleport does (sim/teleport.cpp).
  bool teleport = false;
  // A vehicle that can stop does not enter a junction lane while the lane after it has no
  // room for it (SUMO's junction blocking rule).
  bool keep_clear = true;
  // How that rule counts the room on the lane after: to the rearmost vehicle's tail when it is
  // slow (false), or as SUMO counts it (true; docs/engine.md, "Junctions").
  bool keep_clear_sumo = false;
  // Junction lanes that leave one lane side by side share the junction's first metres, as long
  // as their centre lines are within a lane width (SUMO's distance to divergence): a vehicle
  // whose tail is still there is in the way of one taking the other (true for SUMO files;
  // false: only while its tail reaches back over the lane's end).
  bool shared_junction_start = false;
  // m/s^2: at yellow and red a vehicle stops if it can at max(min(this, b_max), b), else it
  // goes on (SUMO's --tls.yellow.min-decel, default 3).
  double yellow_min_decel = 3.0;
  // When a fixed-time signal shows its next phase: from the first step at or after the switch
  // time (false), or as SUMO: from the step before the last step at or before it, so that the
  // motion SUMO records at that time is under the new phase (true; a switch at 8.7 s shows in
  // the step from 7 to 8 s with 1 s steps; sim/phases.hpp).
  bool signals_switch_early = false;
  // Minor movements as SUMO drives them (true for SUMO files; docs/engine.md, "Junctions"): a
  // vehicle that can stop approaches the line of a minor movement, and its wait point inside
  // the junction, at a speed from which it can still stop there (Road::speed_ahead); its foes
  // count once it is within the connection's visibility distance or at its last chance to stop
  // (Road::foes_in_sight), and it then stops for them at up to b_max; it counts its time to
  // clear the junction as SUMO's leave time, from the speed it will have after one step of
  // acceleration to the mean of its speeds entering and leaving (false: the time to cover the
  // way at full acceleration from now); and a foe's arrival time as SUMO's, up to the foe's
  // own desired speed, with SUMO's rule against unsafe merge speeds.
  bool minor_visibility = false;

  static SimConfig with_dt(double dt) {
    SimConfig c;
    c.dt = dt;
    return c;
  }
};

// "" if the configuration is valid, else what is wrong (the scenario reader adds the place).
std::string check_config(const LaneChangeConfig& lc);
std::string check_config(const PlatoonConfig& pc);

}  // namespace psim
